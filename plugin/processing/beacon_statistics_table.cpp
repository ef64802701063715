#include "processing/beacon_statistics_table.hpp"

#include <cmath>

namespace ommgps::plugin {

namespace {

QgsAttributes statisticsRow(const char* set, const evaluation::ErrorStatistics& s) {
  QgsAttributes row;
  row << QString::fromLatin1(set) << static_cast<qlonglong>(s.n) << finiteOrNull(s.mean)
      << finiteOrNull(s.sd) << finiteOrNull(s.range) << finiteOrNull(s.min) << finiteOrNull(s.max);
  return row;
}

}  // namespace

const std::vector<const char*>& statisticsColumns() {
  static const std::vector<const char*> kColumns = {"set",   "n",   "mean", "sd",
                                                    "range", "min", "max"};
  return kColumns;
}

QgsFields statisticsFields() {
  const std::vector<const char*>& c = statisticsColumns();
  QgsFields f;
  f.append(QgsField(c[0], QVariant::String));
  f.append(QgsField(c[1], QVariant::LongLong));
  for (size_t i = 2; i < c.size(); ++i) f.append(QgsField(c[i], QVariant::Double));
  return f;
}

QVariant finiteOrNull(double v) {
  return std::isfinite(v) ? QVariant(v) : QVariant();
}

std::vector<QgsAttributes> statisticsRows(const evaluation::BeaconReport& report) {
  return {statisticsRow("ommgps", report.ommgps),
          statisticsRow("ommgps_95", report.ommgps_cutoff.kept),
          statisticsRow("gps_only", report.gps_only)};
}

}  // namespace ommgps::plugin
