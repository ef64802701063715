#pragma once
// Odometer CSV as a bus logs it: `time,count`, cumulative pulses (see trip_csv_columns.hpp).

#include <cstdint>
#include <string>
#include <vector>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::io {

struct OdometerCountRow {
  GpsTime time;
  int64_t count = 0;  // cumulative pulses
};

void writeOdometerCsv(const std::string& path, const std::vector<OdometerCountRow>& rows);

}  // namespace ommgps::io
