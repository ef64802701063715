#pragma once
// Truth CSV: `time,x,y,z,chainage_m,speed_mps,odometer_scale` per epoch, positions in the
// route's CRS (z the road surface height).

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
};

void writeTruthCsv(const std::string& path, const std::vector<TruthRow>& rows);

}  // namespace ommgps::io
