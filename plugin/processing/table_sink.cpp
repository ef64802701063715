#include "processing/table_sink.hpp"

#include "processing/table_fields.hpp"

namespace ommgps::plugin {

TableSink::TableSink(OutputSink sink) : sink_(std::move(sink)), feature_(sink_.fields()) {}

void TableSink::add(const std::vector<io::FieldValue>& row, const QgsGeometry& geometry) {
  setTableRow(feature_, row, geometry);
  sink_.add(feature_);
}

void EpochTableSink::add(const engine::EpochSolution& epoch) {
  const std::optional<QgsGeometry> geometry = table_.geometry(epoch);
  if (!geometry) return;
  io::fillRow(table_.columns(), epoch, row_);
  sink_.add(row_, *geometry);
}

}  // namespace ommgps::plugin
