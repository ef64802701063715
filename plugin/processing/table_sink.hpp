#pragma once
// A libommgps output table streamed into a QGIS sink row by row, as the trip runner produces
// it: the fields come from libommgps's column registries (io::positionColumns(),
// rawFixColumns(), postprocessedFields(), ...), so a column added there reaches the plugin's
// outputs with no change here, and one feature's storage is reused for every row, so memory
// stays flat in the trip's length.

// libommgps first: Qt's `signals` macro would rewrite a gnss member of that name.
#include "ommgps/io/match_output.hpp"

#include <qgsfeature.h>

#include <optional>
#include <vector>

#include "processing/output_sink.hpp"

namespace ommgps::plugin {

class TableSink {
 public:
  explicit TableSink(OutputSink sink);
  // One row (values in field order) with its geometry (empty: none).
  void add(const std::vector<io::FieldValue>& row, const QgsGeometry& geometry);
  OutputSink& sink() { return sink_; }

 private:
  OutputSink sink_;
  QgsFeature feature_;
};

// A table with a row per epoch (or per epoch that has one): its columns, and the row's
// geometry, nullopt where the epoch has no row in the table.
struct EpochTable {
  const std::vector<io::EpochColumn>& (*columns)();
  std::optional<QgsGeometry> (*geometry)(const engine::EpochSolution&);
};

class EpochTableSink {
 public:
  EpochTableSink(const EpochTable& table, OutputSink sink)
      : table_(table), sink_(std::move(sink)) {}
  void add(const engine::EpochSolution& epoch);
  OutputSink& sink() { return sink_.sink(); }

 private:
  const EpochTable& table_;
  TableSink sink_;
  std::vector<io::FieldValue> row_;  // storage reused
};

}  // namespace ommgps::plugin
