#pragma once
// Where the tables of an output go, a row at a time: an OGR file (VectorWriter) or memory
// (the Python API's columns). Named layers of points with typed attributes.

#include <cstdint>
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

class LayerSink {
 public:
  virtual ~LayerSink() = default;
  // Returns the layer's index for the add* calls.
  virtual int addLayer(const std::string& name, GeometryType geometry,
                       const std::vector<FieldDef>& fields) = 0;
  // values: one per field of the layer, in order. Z is used by the 2.5D geometry types.
  virtual void addPoint(int layer, const Vec3& xyz, const std::vector<FieldValue>& values) = 0;
  // A feature with a NULL geometry (e.g. an epoch that has no position yet).
  virtual void addRecord(int layer, const std::vector<FieldValue>& values) = 0;
};

}  // namespace ommgps::io
