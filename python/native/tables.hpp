#pragma once
// The tables of a matched trip in memory, column by column, as the match output's registries
// (io/match_output.hpp) define them: whatever table or column libommgps writes to a file
// appears here with no change to the binding. Handed to Python as NumPy arrays that own the
// columns' storage (no copy).

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "ommgps/io/layer_sink.hpp"

namespace ommgps::python {

class ColumnSink : public io::LayerSink {
 public:
  int addLayer(const std::string& name, io::GeometryType geometry,
               const std::vector<io::FieldDef>& fields) override;
  void addPoint(int layer, const Vec3& xyz, const std::vector<io::FieldValue>& values) override;
  void addRecord(int layer, const std::vector<io::FieldValue>& values) override;

  // {table: {"columns": [(name, kind, values, null_mask)], "geometry": (x, y, z) with NaN
  // for a NULL geometry, "dimensions": 2 or 3}}. kind: "real", "integer" (NumPy arrays),
  // "string", "time" (lists, None for NULL). Moves the storage out: call once, with the GIL
  // held.
  pybind11::dict release();

 private:
  struct Column {
    io::FieldDef field;
    std::vector<double> reals;        // kReal (NaN for NULL)
    std::vector<std::int64_t> ints;   // kInteger
    std::vector<std::string> texts;   // kString, kTime
    std::vector<std::uint8_t> nulls;  // 1 where NULL
  };
  struct Layer {
    std::string name;
    io::GeometryType geometry;
    std::vector<Column> columns;
    std::vector<double> x, y, z;  // NaN for a NULL geometry
  };
  void append(Layer& layer, const std::vector<io::FieldValue>& values);

  std::vector<Layer> layers_;
};

// One row as a dict of Python values (None for NULL).
pybind11::dict rowDict(const std::vector<io::FieldDef>& fields,
                       const std::vector<io::FieldValue>& values);

}  // namespace ommgps::python
