#pragma once
// The two small geometric pieces the evaluations share: interpolation between epochs and the
// signed cross-track distance from a route direction.

#include <cmath>
#include <string>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/input_error.hpp"

namespace ommgps::evaluation {

inline Vec2 lerp(const Vec2& a, const Vec2& b, double f) {
  return a + f * (b - a);
}
inline double lerp(double a, double b, double f) {
  return a + f * (b - a);
}

// tangent x d (2D cross product, E then N): positive when d points left of the direction of
// travel.
inline double crossTrack(const Vec2& tangent, const Vec2& d) {
  return tangent.x() * d.y() - tangent.y() * d.x();
}

inline void requireUnit(const Vec2& tangent, const std::string& what) {
  if (!tangent.allFinite() || std::abs(tangent.norm() - 1.0) > 1e-6) {
    throw InputError(what, "the route tangent must be a unit vector");
  }
}

}  // namespace ommgps::evaluation
