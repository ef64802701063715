#include "processing/provider.hpp"

#include "plugin_metadata.hpp"
#include "processing/algorithms.hpp"

// Outside any namespace, as Qt requires: the icon and styles are compiled into a static
// library, whose resources are registered only when asked.
static void initOmmgpsResources() {
  Q_INIT_RESOURCE(ommgps);
}

namespace ommgps::plugin {

Provider::Provider() {
  initOmmgpsResources();
}

QString Provider::id() const {
  return QStringLiteral("ommgps");
}

QString Provider::name() const {
  return QString::fromUtf8(metadata::kName);
}

QString Provider::longName() const {
  return QObject::tr("%1 %2: odometer and map-matched GPS on a known route")
      .arg(name(), versionInfo());
}

QString Provider::versionInfo() const {
  return QString::fromUtf8(metadata::kVersion);
}

QIcon Provider::icon() const {
  return QIcon(svgIconPath());
}

QString Provider::svgIconPath() const {
  return QString::fromUtf8(metadata::kIconResource);
}

void Provider::loadAlgorithms() {
  addAlgorithm(newBuildOffsetRoute());
  addAlgorithm(newRouteFromGtfs());
  addAlgorithm(newSimulateTrip());
  addAlgorithm(newMatchTrip());
  addAlgorithm(newEvaluateBeacons());
  addAlgorithm(newComputeGpsPositions());
}

}  // namespace ommgps::plugin
