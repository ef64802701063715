#pragma once
// Vector outputs through OGR (GeoPackage by default): named layers of points or lines with
// typed attributes, in one CRS, written atomically (AtomicOutput) when commit() is called.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ommgps/core/geodesy.hpp"

namespace ommgps::io {

// kInteger: 32-bit signed (a wider value is refused); kTime: ISO text, GPS time scale.
enum class FieldType { kReal, kInteger, kString, kTime };

struct FieldDef {
  std::string name;
  FieldType type = FieldType::kReal;
};

// kNone: a table without geometry (a GeoPackage attributes table), rows by addRecord().
enum class GeometryType { kPoint, kLineString, kPoint25D, kLineString25D, kNone };

// std::monostate writes NULL (e.g. a height the DTM does not have).
using FieldValue = std::variant<std::monostate, double, std::int64_t, std::string>;

class VectorWriter {
 public:
  // crs: anything PROJ reads ("EPSG:27700", WKT); driver: an OGR vector driver name.
  // Throws InputError naming the output path if the driver or the file cannot be created.
  VectorWriter(const std::string& path, const std::string& crs, const std::string& driver = "GPKG");
  ~VectorWriter();  // without commit() the temporary is discarded, the old file kept
  VectorWriter(const VectorWriter&) = delete;
  VectorWriter& operator=(const VectorWriter&) = delete;

  // Returns the layer's index for the add* calls. GeoPackage: GDAL creates the table when its
  // first row comes or when the rows written since the last addLayer() are committed (where
  // OGR's own row path creates it), so a layer GDAL refuses is reported then; the rows
  // themselves go straight through SQLite (geopackage_rows.hpp), the same file as OGR writes.
  int addLayer(const std::string& name, GeometryType geometry, const std::vector<FieldDef>& fields);
  // values: one per field of the layer, in order. Z is used by the 2.5D geometry types.
  void addPoint(int layer, const Vec3& xyz, const std::vector<FieldValue>& values);
  // A feature with a NULL geometry (e.g. an epoch that has no position yet).
  void addRecord(int layer, const std::vector<FieldValue>& values);
  void addLine(int layer, const std::vector<Vec3>& xyz, const std::vector<FieldValue>& values);
  void commit();  // flushes, closes and renames into place

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::io
