#include "processing/provider_registration.hpp"

#include <qgsapplication.h>
#include <qgsprocessingregistry.h>

#include "processing/provider.hpp"

namespace ommgps::plugin {

namespace {
int registrations = 0;  // only ever touched from the main thread, as QGIS loads plugins there
}  // namespace

bool registerProvider() {
  QgsProcessingRegistry* registry = QgsApplication::processingRegistry();
  if (!registry) return false;
  if (!registry->providerById(QStringLiteral("ommgps")) && !registry->addProvider(new Provider)) {
    return false;
  }
  ++registrations;
  return true;
}

void unregisterProvider() {
  if (registrations == 0 || --registrations > 0) return;
  if (QgsProcessingRegistry* registry = QgsApplication::processingRegistry()) {
    registry->removeProvider(QStringLiteral("ommgps"));
  }
}

}  // namespace ommgps::plugin
