#pragma once
// Truth trajectory CSV: `time,x,y[,z]` in the route's CRS (further columns ignored), read
// as a stream in increasing time.

#include <optional>
#include <string>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/core/geodesy.hpp"
#include "ommgps/io/csv_table.hpp"

namespace ommgps::io {

struct TruthSample {
  GpsTime time;
  Vec2 position;
  std::optional<double> z;
  long line = 0;
};

class TruthCsvReader {
 public:
  explicit TruthCsvReader(const std::string& path);
  bool next(TruthSample& out);
  const DefectTally& defects() const { return defects_; }

 private:
  CsvTable table_;
  size_t time_col_ = 0, x_col_ = 0, y_col_ = 0;
  std::optional<size_t> z_col_;
  std::optional<GpsTime> last_;
  DefectTally defects_;
};

}  // namespace ommgps::io
