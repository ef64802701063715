#include "ommgps/io/dtm_geotiff_writer.hpp"

#include <gdal_priv.h>

#include <cmath>
#include <memory>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/atomic_output.hpp"

namespace ommgps::io {

void writeDtmGeoTiff(const std::string& path, const HeightGrid& grid) {
  constexpr float kNoData = -9999.0f;
  if (grid.columns < 2 || grid.rows < 2 ||
      grid.heights.size() != static_cast<size_t>(grid.columns) * grid.rows) {
    throw InputError(path, "height grid of " + std::to_string(grid.columns) + " x " +
                               std::to_string(grid.rows) + " nodes does not match its values");
  }
  GDALAllRegister();
  AtomicOutput output(path);
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  const char* options[] = {"COMPRESS=DEFLATE", "TILED=YES", nullptr};
  std::unique_ptr<GDALDataset> ds(driver ? driver->Create(output.tempPath().c_str(), grid.columns,
                                                          grid.rows, 1, GDT_Float32,
                                                          const_cast<char**>(options))
                                         : nullptr);
  if (!ds) throw InputError(path, "GDAL cannot create a GeoTIFF here");
  double transform[6] = {grid.first_node.x() - 0.5 * grid.cell_m, grid.cell_m, 0.0,
                         grid.first_node.y() + 0.5 * grid.cell_m, 0.0,         -grid.cell_m};
  ds->SetGeoTransform(transform);
  if (ds->SetProjection(grid.crs_wkt.c_str()) != CE_None) {
    throw InputError(path, "GDAL does not accept the CRS of the height grid");
  }
  std::vector<float> values = grid.heights;
  for (float& v : values) v = std::isnan(v) ? kNoData : v;
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(kNoData);
  if (band->RasterIO(GF_Write, 0, 0, grid.columns, grid.rows, values.data(), grid.columns,
                     grid.rows, GDT_Float32, 0, 0) != CE_None) {
    throw InputError(path, "GDAL failed to write the heights");
  }
  ds.reset();  // closes and flushes before the rename
  output.commit();
}

}  // namespace ommgps::io
