#pragma once
// A position a receiver (or another program) already computed: the input of OMMGPS's
// "GPS-derived coordinates" mode, read from NMEA, GPX, CSV or a point layer.

#include <cmath>
#include <optional>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::gnss {

struct PositionFix {
  GpsTime time;
  double lat = 0.0;              // rad, WGS84
  double lon = 0.0;              // rad
  std::optional<double> height;  // ellipsoidal, m, where the source gives it
  int nsat = -1;                 // satellites used, -1 where unknown
  double hdop = std::nan("");    // NaN where unknown
  double pdop = std::nan("");
  long line = 0;  // where it was read, for messages
};

}  // namespace ommgps::gnss
