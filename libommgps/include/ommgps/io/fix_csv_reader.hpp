#pragma once
// Position fixes from CSV: `time,lat,lon` in degrees (WGS84) with optional `h` (ellipsoidal
// m), `nsat`, `pdop`, `hdop`. The output of `ommgps spp` reads back as it is; rows without
// a position (an epoch with no solution) are skipped and counted.

#include <optional>
#include <string>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/gnss/position_fix.hpp"
#include "ommgps/io/csv_table.hpp"

namespace ommgps::io {

class FixCsvReader {
 public:
  explicit FixCsvReader(const std::string& path);
  bool next(gnss::PositionFix& out);
  const DefectTally& defects() const { return defects_; }

 private:
  CsvTable table_;
  size_t time_col_ = 0, lat_col_ = 0, lon_col_ = 0;
  std::optional<size_t> h_col_, nsat_col_, pdop_col_, hdop_col_;
  std::optional<GpsTime> last_;
  DefectTally defects_;
};

}  // namespace ommgps::io
