#pragma once
// Where the plugin meets QGIS, every failure becomes a QgsProcessingException carrying a
// message a user can act on; nothing thrown by libommgps, Qt or the C++ library gets
// through to crash QGIS.

#include <qgsexception.h>

#include <exception>

namespace ommgps::plugin {

// The exception in flight (call inside a catch block) as a QgsProcessingException.
QgsProcessingException currentAsProcessingException();

// Runs f(); rethrows anything it throws as a QgsProcessingException.
template <class F>
auto guarded(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (...) {
    throw currentAsProcessingException();
  }
}

}  // namespace ommgps::plugin
