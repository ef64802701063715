#include "processing/raster_layer.hpp"

#include <qgsrasterlayer.h>

#include "ommgps/core/input_error.hpp"

namespace ommgps::plugin {

std::string gdalSource(const QgsRasterLayer& layer) {
  const std::string where = QStringLiteral("raster layer '%1'").arg(layer.name()).toStdString();
  if (layer.providerType() != QLatin1String("gdal")) {
    throw InputError(where, QStringLiteral("comes from the '%1' provider; a DTM must be a file "
                                           "GDAL reads (GeoTIFF, ASCII grid, ...)")
                                .arg(layer.providerType())
                                .toStdString());
  }
  const std::string source = layer.source().toStdString();
  if (source.empty()) throw InputError(where, "has no data source");
  return source;
}

}  // namespace ommgps::plugin
