#pragma once
// A regular height grid written as a GeoTIFF (Float32, one band, NODATA -9999) in a given
// CRS. Node (i, j) is the centre of pixel (i, j), the registration geo::Terrain reads.

#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"

namespace ommgps::io {

struct HeightGrid {
  Vec2 first_node = Vec2::Zero();  // centre of the north-west pixel, CRS units
  double cell_m = 5.0;             // node spacing (east and south)
  int columns = 0, rows = 0;
  std::vector<float> heights;  // row-major from the north; NaN = NODATA
  std::string crs_wkt;
};

// Written atomically (AtomicOutput). Throws InputError naming the path if GDAL cannot.
void writeDtmGeoTiff(const std::string& path, const HeightGrid& grid);

}  // namespace ommgps::io
