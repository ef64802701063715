#pragma once
// One headless QGIS per test process: offscreen Qt platform, prefix /usr, a fresh temporary
// profile (so no user setting leaks in), QgsApplication::initQgis(). Linked into every
// plugin test executable; it registers itself as a GoogleTest global environment.

#include <filesystem>

namespace ommgps::test {

// The temporary profile folder of this process's QgsApplication.
std::filesystem::path qgisProfileDir();

}  // namespace ommgps::test
