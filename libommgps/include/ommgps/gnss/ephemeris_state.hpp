#pragma once
// What a broadcast record gives for one satellite at one instant: position and velocity in
// the ECEF frame of that instant (Earth rotation during signal flight is applied by the
// range, see satellite_position.hpp) and the clock offset and its rate, in the system's own
// constants. The rates are the record's own derivatives (Kepler's, or the integrated
// GLONASS state): the Doppler rows need them without differencing the orbit again.

#include "ommgps/core/geodesy.hpp"

namespace ommgps::gnss {

struct EphemerisState {
  Vec3 position = Vec3::Zero();  // m, ECEF (WGS84 / PZ-90 / GTRF / CGCS2000 as broadcast)
  Vec3 velocity = Vec3::Zero();  // m/s, d/dt of position in the rotating frame
  double clock_s = 0.0;          // satellite clock offset incl. relativity, without group delay
  double relativity_s = 0.0;     // the relativistic part of clock_s (0 for GLONASS: in gamma_n)
  double clock_drift = 0.0;      // s/s, d/dt of clock_s
};

}  // namespace ommgps::gnss
