#pragma once
// The "ommgps" Processing provider: the algorithms of the plugin, in the toolbox, batch
// processing, the graphical modeler and qgis_process.

#include <qgsprocessingprovider.h>

namespace ommgps::plugin {

class Provider : public QgsProcessingProvider {
 public:
  Provider();

  QString id() const override;
  QString name() const override;
  QString longName() const override;
  QString versionInfo() const override;
  QIcon icon() const override;
  QString svgIconPath() const override;

 protected:
  void loadAlgorithms() override;
};

}  // namespace ommgps::plugin
