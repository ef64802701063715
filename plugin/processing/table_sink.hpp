#pragma once
// A libommgps output table streamed row by row as the trip runner produces it, into a QGIS
// output: the fields come from libommgps's column registries (io::positionColumns(),
// rawFixColumns(), postprocessedFields(), ...), so a column added there reaches the plugin's
// outputs with no change here, and nothing per row is kept, so memory stays flat in the
// trip's length.

// libommgps first: Qt's `signals` macro would rewrite a gnss member of that name.
#include "ommgps/io/match_output.hpp"

#include <qgscoordinatereferencesystem.h>
#include <qgsfeature.h>

#include <memory>
#include <optional>
#include <vector>

#include "processing/output_sink.hpp"

namespace ommgps::plugin {

// Where the rows of one output table go.
class RowSink {
 public:
  virtual ~RowSink() = default;
  // One row (values in field order); point: its geometry, none if nullopt.
  virtual void add(const std::vector<io::FieldValue>& row, const std::optional<Vec3>& point) = 0;
  // Closes the output, whole; returns the destination for the results map.
  virtual QString finish() = 0;
};

// The rows of `fields` into the QGIS output `sink` (created with qgsFields(fields)). Into a
// GeoPackage file, QGIS's sink only registers the destination and the rows go through the
// writer of `ommgps match` (io::VectorWriter: straight through SQLite, the R-tree packed once,
// renamed into place at finish()), three times faster than OGR's row path; other
// destinations (memory layers, other formats) are QGIS's. geometry: the sink's (kPoint25D:
// points with heights, kPoint: without, kNone: a table without geometry).
std::unique_ptr<RowSink> rowSink(OutputSink sink, const std::vector<io::FieldDef>& fields,
                                 const QgsCoordinateReferenceSystem& crs,
                                 io::GeometryType geometry = io::GeometryType::kPoint25D);

// A table with a row per epoch (or per epoch that has one): its columns, which epochs have a
// row, and the row's point (nullopt: a row without geometry).
struct EpochTable {
  const std::vector<io::EpochColumn>& (*columns)();
  bool (*has_row)(const engine::EpochSolution&);
  std::optional<Vec3> (*point)(const engine::EpochSolution&);
};

class EpochTableSink {
 public:
  EpochTableSink(const EpochTable& table, std::unique_ptr<RowSink> sink)
      : table_(table), sink_(std::move(sink)) {}
  void add(const engine::EpochSolution& epoch);
  QString finish() { return sink_->finish(); }

 private:
  const EpochTable& table_;
  std::unique_ptr<RowSink> sink_;
  std::vector<io::FieldValue> row_;  // storage reused
};

}  // namespace ommgps::plugin
