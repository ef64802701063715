#pragma once
// Writes small GeoTIFFs whose node values come from a function of the node's map position,
// so a test knows every value the DTM holds.

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <functional>
#include <string>
#include <vector>

namespace ommgps::test {

struct RasterSpec {
  std::string crs = "EPSG:27700";
  double x0 = 0.0, y0 = 0.0;  // top-left corner of the top-left pixel
  double cell = 10.0;
  int cols = 50, rows = 40;
  double nodata = -9999.0;
  GDALDataType type = GDT_Float64;  // of the band; GDAL rounds the values into it
  int tile = 0;                     // > 0: tiled, tile x tile pixels (a multiple of 16)
};

// value(x, y) at pixel centres; return spec.nodata to make a hole.
inline void writeRaster(const std::string& path, const RasterSpec& s,
                        const std::function<double(double, double)>& value) {
  GDALAllRegister();
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  const std::string size = std::to_string(s.tile);
  const std::string bx = "BLOCKXSIZE=" + size, by = "BLOCKYSIZE=" + size;
  const char* tiled[] = {"TILED=YES", bx.c_str(), by.c_str(), nullptr};
  GDALDataset* ds = drv->Create(path.c_str(), s.cols, s.rows, 1, s.type,
                                const_cast<char**>(s.tile > 0 ? tiled : nullptr));
  double gt[6] = {s.x0, s.cell, 0.0, s.y0, 0.0, -s.cell};
  ds->SetGeoTransform(gt);
  OGRSpatialReference srs;
  srs.SetFromUserInput(s.crs.c_str());
  ds->SetSpatialRef(&srs);
  std::vector<double> data(static_cast<size_t>(s.cols) * s.rows);
  for (int j = 0; j < s.rows; ++j) {
    for (int i = 0; i < s.cols; ++i) {
      data[j * s.cols + i] = value(s.x0 + (i + 0.5) * s.cell, s.y0 - (j + 0.5) * s.cell);
    }
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(s.nodata);
  if (band->RasterIO(GF_Write, 0, 0, s.cols, s.rows, data.data(), s.cols, s.rows, GDT_Float64, 0, 0,
                     nullptr) != CE_None) {
    ADD_FAILURE() << "cannot write " << path;
  }
  GDALClose(ds);
}

}  // namespace ommgps::test
