#pragma once
// A QGIS raster layer as libommgps reads it: geo::Terrain opens rasters with GDAL itself
// (its own cache, usable from the algorithm's thread), so it takes the layer's GDAL source.

#include <string>

class QgsRasterLayer;

namespace ommgps::plugin {

// The GDAL data source of the layer (a path, or a GDAL connection string). Throws
// ommgps::InputError naming the layer when it is not GDAL-based (WMS, PostGIS raster, ...).
std::string gdalSource(const QgsRasterLayer& layer);

}  // namespace ommgps::plugin
