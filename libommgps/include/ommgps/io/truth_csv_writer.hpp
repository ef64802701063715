#pragma once
// Truth CSV: `time,x,y,z,chainage_m,speed_mps,odometer_scale,antenna_ecef_x,antenna_ecef_y,
// antenna_ecef_z` per epoch: positions in the route's CRS (z the road surface height), then
// the antenna in WGS84 ECEF, so that GNSS solutions can be scored without a CRS transform.

#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"

namespace ommgps::io {

struct TruthRow {
  GpsTime time;
  Vec3 position = Vec3::Zero();
  double chainage_m = 0.0;
  double speed_mps = 0.0;
  double odometer_scale = 1.0;
  Vec3 antenna_ecef = Vec3::Zero();  // m
};

void writeTruthCsv(const std::string& path, const std::vector<TruthRow>& rows);

}  // namespace ommgps::io
