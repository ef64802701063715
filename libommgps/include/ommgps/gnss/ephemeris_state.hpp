#pragma once
// What a broadcast record gives for one satellite at one instant: position in the ECEF frame
// of that instant (Earth rotation during signal flight is applied by the range, see
// satellite_position.hpp) and the clock offset, in the system's own constants.

#include "ommgps/core/geodesy.hpp"

namespace ommgps::gnss {

struct EphemerisState {
  Vec3 position = Vec3::Zero();  // m, ECEF (WGS84 / PZ-90 / GTRF / CGCS2000 as broadcast)
  double clock_s = 0.0;          // satellite clock offset incl. relativity, without group delay
  double relativity_s = 0.0;     // the relativistic part of clock_s (0 for GLONASS: in gamma_n)
};

}  // namespace ommgps::gnss
