// The exported C entry points of libommgpsplugin.so. QGIS 3.22 resolves classFactory, unload
// and the metadata functions (const QString* in 3.22) by name; the Python shim calls the
// two ommgps_* functions through ctypes. Nothing may throw across this C boundary.

#include <qgisinterface.h>
#include <qgsmessagelog.h>

#include "desktop/ommgps_plugin.hpp"
#include "plugin_metadata.hpp"
#include "processing/exception_boundary.hpp"
#include "processing/provider_registration.hpp"

namespace {
using ommgps::plugin::loggingFailures;
using ommgps::plugin::OmmgpsPlugin;
namespace metadata = ommgps::plugin::metadata;

const QString kName = QString::fromUtf8(metadata::kName);
const QString kDescription = QString::fromUtf8(metadata::kDescription);
const QString kCategory = QString::fromUtf8(metadata::kCategory);
const QString kVersion = QString::fromUtf8(metadata::kVersion);
const QString kIcon = QString::fromUtf8(metadata::kIconResource);

}  // namespace

#define OMMGPS_EXPORT extern "C" Q_DECL_EXPORT

OMMGPS_EXPORT QgisPlugin* classFactory(QgisInterface* iface) {
  QgisPlugin* plugin = nullptr;  // QGIS reports a plugin it could not create
  loggingFailures(QStringLiteral("creating the OMMGPS plugin"),
                  [&] { plugin = new OmmgpsPlugin(iface); });
  return plugin;
}
OMMGPS_EXPORT void unload(QgisPlugin* plugin) {
  loggingFailures(QStringLiteral("unloading the OMMGPS plugin"), [&] { delete plugin; });
}
OMMGPS_EXPORT const QString* name() {
  return &kName;
}
OMMGPS_EXPORT const QString* description() {
  return &kDescription;
}
OMMGPS_EXPORT const QString* category() {
  return &kCategory;
}
OMMGPS_EXPORT const QString* version() {
  return &kVersion;
}
OMMGPS_EXPORT const QString* icon() {
  return &kIcon;
}
OMMGPS_EXPORT int type() {
  return QgisPlugin::UI;
}

// 1 when the provider is registered, -1 when it could not be (the reason is logged).
OMMGPS_EXPORT int ommgps_register_processing_provider() {
  bool registered = false;
  const bool ok = loggingFailures(QStringLiteral("registering the OMMGPS provider"),
                                  [&] { registered = ommgps::plugin::registerProvider(); });
  return ok && registered ? 1 : -1;
}

OMMGPS_EXPORT void ommgps_unregister_processing_provider() {
  loggingFailures(QStringLiteral("removing the OMMGPS provider"),
                  [] { ommgps::plugin::unregisterProvider(); });
}
