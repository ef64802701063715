#pragma once
// Vector outputs through OGR (GeoPackage by default): named layers of points or lines with
// typed attributes, in one CRS, written atomically (AtomicOutput) when commit() is called.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/io/layer_sink.hpp"

namespace ommgps::io {

class VectorWriter : public LayerSink {
 public:
  // crs: anything PROJ reads ("EPSG:27700", WKT); driver: an OGR vector driver name.
  // Throws InputError naming the output path if the driver or the file cannot be created.
  VectorWriter(const std::string& path, const std::string& crs, const std::string& driver = "GPKG");
  ~VectorWriter() override;  // without commit() the temporary is discarded, the old file kept
  VectorWriter(const VectorWriter&) = delete;
  VectorWriter& operator=(const VectorWriter&) = delete;

  // Returns the layer's index for the add* calls. GeoPackage: GDAL creates the table when its
  // first row comes or when the rows written since the last addLayer() are committed (where
  // OGR's own row path creates it), so a layer GDAL refuses is reported then; the rows
  // themselves go straight through SQLite (geopackage_rows.hpp), the same file as OGR writes.
  int addLayer(const std::string& name, GeometryType geometry,
               const std::vector<FieldDef>& fields) override;
  void addPoint(int layer, const Vec3& xyz, const std::vector<FieldValue>& values) override;
  void addRecord(int layer, const std::vector<FieldValue>& values) override;
  void addLine(int layer, const std::vector<Vec3>& xyz, const std::vector<FieldValue>& values);
  void commit();  // flushes, closes and renames into place

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::io
