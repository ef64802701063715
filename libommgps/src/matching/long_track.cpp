#include "ommgps/matching/long_track.hpp"

#include <cmath>

namespace ommgps::matching {

LongTrackResult longTrackCorrection(const geo::Route& route, const Vec2& raw, const Vec2& bias,
                                    double cdop, bool residual_ok, const geo::RoutePosition& ref,
                                    const geo::ChainageWindow& window,
                                    const LongTrackParams& params) {
  LongTrackResult r{ref, false, 0.0};
  if (!params.enable || !residual_ok || !std::isfinite(cdop) || cdop > params.cdop_max ||
      !bias.allFinite()) {
    return r;
  }
  const geo::Snap corrected = route.snap(raw - bias, window, ref.s2);
  const double shift = corrected.at.s2 - ref.s2;
  if (std::fabs(shift) > params.max_jump_m) return r;
  return {corrected.at, true, shift};
}

}  // namespace ommgps::matching
