#pragma once
// Puts the "ommgps" provider into QgsApplication::processingRegistry() and takes it out.
// Both the C++ plugin and the Python shim (for qgis_process) may ask in the same QGIS, so
// the calls are counted: the first adds the provider, the last removal takes it out.

namespace ommgps::plugin {

// true if the provider is in the registry afterwards.
bool registerProvider();
void unregisterProvider();

}  // namespace ommgps::plugin
