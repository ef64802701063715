#pragma once
// The C++ plugin object QGIS creates through classFactory(): it registers the Processing
// provider while the plugin is loaded.

#include <qgisplugin.h>

class QgisInterface;

namespace ommgps::plugin {

class OmmgpsPlugin : public QgisPlugin {
 public:
  explicit OmmgpsPlugin(QgisInterface* iface);

  void initGui() override;
  void unload() override;

 private:
  QgisInterface* iface_;
  bool registered_ = false;
};

}  // namespace ommgps::plugin
