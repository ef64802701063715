#include "desktop/ommgps_plugin.hpp"

#include <qgsmessagelog.h>

#include "plugin_metadata.hpp"
#include "processing/provider_registration.hpp"

namespace ommgps::plugin {

OmmgpsPlugin::OmmgpsPlugin(QgisInterface* iface)
    : QgisPlugin(metadata::kName, metadata::kDescription, metadata::kCategory, metadata::kVersion,
                 QgisPlugin::UI),
      iface_(iface) {}

void OmmgpsPlugin::initGui() {
  registered_ = registerProvider();
  if (!registered_) {
    QgsMessageLog::logMessage(QObject::tr("the OMMGPS Processing provider could not be added"),
                              QString::fromUtf8(metadata::kName), Qgis::MessageLevel::Critical);
  }
}

void OmmgpsPlugin::unload() {
  if (registered_) unregisterProvider();
  registered_ = false;
}

}  // namespace ommgps::plugin
