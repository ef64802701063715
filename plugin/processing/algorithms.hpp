#pragma once
// The algorithms of the "ommgps" provider, one file each (alg_<name>.cpp).

class QgsProcessingAlgorithm;

namespace ommgps::plugin {

QgsProcessingAlgorithm* newBuildOffsetRoute();
QgsProcessingAlgorithm* newRouteFromGtfs();
QgsProcessingAlgorithm* newSimulateTrip();
QgsProcessingAlgorithm* newMatchTrip();
QgsProcessingAlgorithm* newEvaluateBeacons();
QgsProcessingAlgorithm* newComputeGpsPositions();

}  // namespace ommgps::plugin
