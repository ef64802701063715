#pragma once
// The antenna's path in ECEF as a function of the route's 3D chainage s (ALGORITHMS.md 12):
// p(s) from the route's plan position, the ground height there (DTM, else the route's own
// vertex heights), the geoid and the antenna height; its unit tangent t(s) = dp/ds, and the
// horizontal unit normal left of travel, across which the route line itself may be off.
//
// p is linear in s between nodes at most kNodeSpacing apart along each segment, computed the
// first time a segment is visited (a search over a long route visits them all once).

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/geo/frames.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"

namespace ommgps::engine {

class RouteCurve {
 public:
  struct Point {
    Vec3 ecef = Vec3::Zero();     // m
    Vec3 tangent = Vec3::Zero();  // unit, along travel
    Vec3 left = Vec3::Zero();     // unit, horizontal, left of travel
  };

  // Keeps references: route, frames and terrain (nullptr: route vertex heights) must
  // outlive it.
  RouteCurve(const geo::Route& route, const geo::Frames& frames, const geo::Terrain* terrain,
             double antenna_height_m);

  double length() const { return route_.length3d(); }
  Point at(double s3) const;  // s3 clamped to [0, length()]
  // The line's heading change from one chainage to another (rad, left positive), from
  // their tangents: within half a turn, as between two epochs.
  double turn(double from_s3, double to_s3) const;
  // The ground height under the route at s3 (m, orthometric), NaN where unknown.
  double groundHeight(const geo::RoutePosition& p) const;

 private:
  struct Node {
    double s3;
    Vec3 ecef;
    Vec3 up;
  };
  const std::vector<Node>& nodes(std::size_t segment) const;
  // A node interval that at() found: the search's cells and the filter's iterates come in
  // runs within one, which then skip both look-ups and share its tangent and normal.
  struct Interval {
    std::size_t segment = 0, next = 0;  // next: the index of its end node
    Vec3 tangent, left;
  };
  bool within(const Interval& i, double s3) const;
  Interval lookUp(double s3) const;

  const geo::Route& route_;
  const geo::Frames& frames_;
  const geo::Terrain* terrain_;
  double antenna_height_m_;
  std::vector<double> vertex_s3_;
  mutable std::vector<std::vector<Node>> segments_;  // filled on first visit
  // The last two intervals, the latest first: the carrier steps' rows alternate between the
  // chainage and its clone at the last epoch.
  mutable std::array<std::optional<Interval>, 2> recent_;
};

}  // namespace ommgps::engine
