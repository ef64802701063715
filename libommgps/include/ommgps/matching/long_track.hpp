#pragma once
// The long-track correction of step 8 (ALGORITHMS.md 2.7): snapping removes only the
// cross-track error of Ref; the CDOP error vector b of the window gives a second estimate
// of where along the route the vehicle is: proj_R(Raw_t - b). Gated mode uses it when the
// route geometry makes b well determined (low CDOP) and the window fits well.

#include "ommgps/geo/route.hpp"

namespace ommgps::matching {

struct LongTrackParams {
  bool enable = true;        // [P] step 8
  double cdop_max = 3.0;     // use the CDOP estimate only when CDOP <= this [R] §2.7
  double max_jump_m = 30.0;  // m, keep Ref when the correction would move it further [R]
};

struct LongTrackResult {
  geo::RoutePosition position;  // Ref' on the route line
  bool applied = false;         // false: Ref' = Ref
  double shift_m = 0.0;         // 2D chainage of Ref' minus that of Ref
};

// raw: this epoch's Raw (grid); bias: the CDOP error vector b (grid, m); cdop and whether
// the CDOP residual criterion passed; ref: this epoch's Ref; window: the snap window used.
LongTrackResult longTrackCorrection(const geo::Route& route, const Vec2& raw, const Vec2& bias,
                                    double cdop, bool residual_ok, const geo::RoutePosition& ref,
                                    const geo::ChainageWindow& window,
                                    const LongTrackParams& params);

}  // namespace ommgps::matching
