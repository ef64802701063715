#pragma once
// The plain records the evaluations read: OMMGPS's output per epoch and the raw GPS fixes.
// The engine and the readers fill them; evaluation needs neither.

#include <cmath>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"

namespace ommgps::evaluation {

// Where an output position came from, in the sense of the paper's "four positions were
// calculated using only GPS, nine using only odometer" (ALGORITHMS.md 2.4, 9 item 12).
enum class PositionSource {
  gps_anchored,  // the epoch was accepted by map matching
  odometer,      // odometer only
};

struct TrackEpoch {
  GpsTime t;
  Vec2 en = Vec2::Zero();   // Out (E, N), m
  double chainage_m = 0.0;  // Out's chainage along the route line R, m
  PositionSource source = PositionSource::odometer;
  double bound95_m = NAN;  // m, the estimator's 95 % horizontal bound; NaN: none
};

struct RawFix {
  GpsTime t;
  Vec2 en = Vec2::Zero();  // Raw (E, N), m
};

}  // namespace ommgps::evaluation
