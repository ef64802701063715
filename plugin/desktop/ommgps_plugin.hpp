#pragma once
// The C++ plugin object QGIS creates through classFactory(): while the plugin is loaded it
// registers the Processing provider and offers the OMMGPS panel (a toolbar button and a
// Plugins menu entry that show or hide the dock).

#include <qgisplugin.h>

#include <QPointer>

class QAction;
class QgisInterface;

namespace ommgps::plugin {

class OmmgpsDock;

class OmmgpsPlugin : public QgisPlugin {
 public:
  explicit OmmgpsPlugin(QgisInterface* iface);

  void initGui() override;
  void unload() override;

 private:
  void addPanel();
  void removePanel();

  QgisInterface* iface_;
  bool registered_ = false;
  QPointer<QAction> action_;
  QPointer<OmmgpsDock> dock_;
};

}  // namespace ommgps::plugin
