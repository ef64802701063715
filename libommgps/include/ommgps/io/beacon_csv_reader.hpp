#pragma once
// Beacons CSV: `id,time,x,y` with x, y in the route's CRS and the detection time.

#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"

namespace ommgps::io {

struct BeaconDetection {
  std::string id;
  GpsTime time;
  Vec2 position;  // route CRS
  long line = 0;
};

// The whole (small) file; InputError for a missing column, bad value, duplicate id.
std::vector<BeaconDetection> readBeaconCsv(const std::string& path);

}  // namespace ommgps::io
