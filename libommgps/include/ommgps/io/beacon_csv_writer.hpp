#pragma once
// Beacons CSV: `id,time,x,y`, detection time and position in the route's CRS.

#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"

namespace ommgps::io {

struct BeaconRow {
  std::string id;
  GpsTime time;  // detection
  Vec2 position = Vec2::Zero();
};

void writeBeaconCsv(const std::string& path, const std::vector<BeaconRow>& rows);

}  // namespace ommgps::io
