#pragma once
// Where the plugin meets QGIS, every failure becomes a QgsProcessingException carrying a
// message a user can act on; nothing thrown by libommgps, Qt or the C++ library gets
// through to crash QGIS.

#include <qgsexception.h>

#include <exception>

namespace ommgps::plugin {

// The exception in flight (call inside a catch block) as a QgsProcessingException.
QgsProcessingException currentAsProcessingException();

// Logs a failure to QGIS's message log (tag OMMGPS, critical): "<what> failed: <reason>".
void logFailure(const QString& what, const QString& reason);

// Runs f() where nothing may leave (a plugin entry point QGIS calls, a Qt slot): anything
// it throws is logged with `what` and false is returned.
template <class F>
bool loggingFailures(const QString& what, F&& f) noexcept {
  try {
    f();
    return true;
  } catch (...) {
    try {
      logFailure(what, currentAsProcessingException().what());
    } catch (...) {  // the log itself failed (out of memory): nothing more can be done
    }
    return false;
  }
}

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
