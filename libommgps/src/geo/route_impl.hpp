#pragma once
// Private to geo: the state of a Route, shared by route.cpp (chainage, walking) and
// route_snap.cpp (projection onto the line).

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include "ommgps/geo/route.hpp"
#include "segment_grid.hpp"

namespace ommgps::geo {

struct Route::Impl {
  Polyline v;
  std::vector<std::optional<double>> h;
  std::vector<double> l2, l3;  // per segment
  std::vector<double> s2, s3;  // per vertex
  std::vector<Vec2> tangent;   // per segment, unit; a zero-length one borrows a neighbour's
  std::size_t without_3d = 0;
  detail::SegmentGrid grid;

  std::size_t segments() const { return v.size() - 1; }
  Vec2 leftNormal(std::size_t k) const { return {-tangent[k].y(), tangent[k].x()}; }
  // On non-zero segment k: the fraction u in [0, 1] of p's foot point, p's distance from the
  // point at u, and from the foot.
  double foot(std::size_t k, const Vec2& p) const {
    const Vec2 d = v[k + 1] - v[k];
    return std::clamp((p - v[k]).dot(d) / d.squaredNorm(), 0.0, 1.0);
  }
  double distanceAt(std::size_t k, double u, const Vec2& p) const {
    return (p - (v[k] + u * (v[k + 1] - v[k]))).norm();
  }
  double distance(std::size_t k, const Vec2& p) const { return distanceAt(k, foot(k, p), p); }

  // route_snap.cpp. The point of the line between 2D chainages lo <= hi nearest p, on a
  // non-zero segment where the window has one (ties: nearer s_pred, else lower chainage).
  struct Nearest {
    std::size_t k = 0;
    double u = 0.0;
    double distance = std::numeric_limits<double>::infinity();
    double s2 = 0.0;
  };
  Nearest nearest(const Vec2& p, double lo, double hi, std::optional<double> s_pred) const;
  // The unit normal at segment k, fraction u, foot `at` of p: k's left normal, or at a
  // corner the distance gradient signed to the left.
  Vec2 snapNormal(std::size_t k, double u, const Vec2& p, const Vec2& at) const;
};

}  // namespace ommgps::geo
