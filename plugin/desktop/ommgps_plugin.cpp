// libommgps first (through the panel): Qt's `signals` macro would rewrite a gnss member.
#include "panel/ommgps_dock.hpp"

#include "desktop/ommgps_plugin.hpp"

#include <qgisinterface.h>
#include <qgsmessagelog.h>
#include <qgsproject.h>

#include <QAction>
#include <QMainWindow>
#include <stdexcept>

#include "plugin_metadata.hpp"
#include "processing/exception_boundary.hpp"
#include "processing/provider_registration.hpp"

namespace ommgps::plugin {

namespace {
const QString kMenu = QStringLiteral("&OMMGPS");
}

OmmgpsPlugin::OmmgpsPlugin(QgisInterface* iface)
    : QgisPlugin(metadata::kName, metadata::kDescription, metadata::kCategory, metadata::kVersion,
                 QgisPlugin::UI),
      iface_(iface) {}

void OmmgpsPlugin::initGui() {
  loggingFailures(QObject::tr("adding the OMMGPS Processing provider"), [&] {
    registered_ = registerProvider();
    if (!registered_) throw std::runtime_error("QGIS refused the provider");
  });
  if (iface_) loggingFailures(QObject::tr("adding the OMMGPS panel"), [&] { addPanel(); });
}

void OmmgpsPlugin::unload() {
  loggingFailures(QObject::tr("removing the OMMGPS panel"), [&] { removePanel(); });
  if (registered_)
    loggingFailures(QObject::tr("removing the OMMGPS provider"), [] { unregisterProvider(); });
  registered_ = false;
}

// The dock starts hidden; the checkable action (toolbar and menu) shows and hides it.
void OmmgpsPlugin::addPanel() {
  dock_ = new OmmgpsDock(QgsProject::instance(), iface_->mapCanvas(), iface_->mainWindow());
  iface_->addDockWidget(Qt::RightDockWidgetArea, dock_);
  dock_->hide();
  action_ = new QAction(QIcon(QString::fromUtf8(metadata::kIconResource)),
                        QObject::tr("OMMGPS panel"), iface_->mainWindow());
  action_->setObjectName(QStringLiteral("OmmgpsPanelAction"));
  action_->setToolTip(QObject::tr("Position a bus on its route from GPS and odometer (OMMGPS)"));
  dock_->setToggleVisibilityAction(action_);
  iface_->addToolBarIcon(action_);
  iface_->addPluginToMenu(kMenu, action_);
}

void OmmgpsPlugin::removePanel() {
  if (action_ && iface_) {
    iface_->removeToolBarIcon(action_);
    iface_->removePluginMenu(kMenu, action_);
  }
  if (dock_ && iface_) iface_->removeDockWidget(dock_);
  delete dock_;
  delete action_;
}

}  // namespace ommgps::plugin
