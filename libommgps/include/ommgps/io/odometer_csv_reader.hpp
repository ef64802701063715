#pragma once
// Odometer CSV: a header row; `time` plus `distance_m` (cumulative metres) or `count`
// (cumulative pulses; the caller converts with pulses per metre). Read as a stream.

#include <string>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/io/csv_table.hpp"

namespace ommgps::io {

struct OdometerReading {
  GpsTime time;
  double value = 0.0;  // metres or pulses, see OdometerCsvReader::unit()
  long line = 0;
};

class OdometerCsvReader {
 public:
  enum class Unit { Metres, Pulses };

  explicit OdometerCsvReader(const std::string& path);
  Unit unit() const { return unit_; }
  // False at the end. A repeated time is skipped (counted); a time going backwards is an
  // InputError naming the line.
  bool next(OdometerReading& out);
  const DefectTally& defects() const { return defects_; }
  double fractionRead() const { return table_.fractionRead(); }  // see CsvTable

 private:
  CsvTable table_;
  size_t time_col_ = 0, value_col_ = 0;
  Unit unit_ = Unit::Metres;
  std::optional<GpsTime> last_;
  DefectTally defects_;
};

}  // namespace ommgps::io
