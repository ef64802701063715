#pragma once
// The route of ALGORITHMS.md sections 1.3 and 5: a polyline in the projected route CRS in
// travel order, with optional DTM heights at its vertices, 2D and 3D chainage, snapping
// (projection of a point onto the line) with a chainage window, position at a chainage, and
// the odometer walk of Algorithm 1 with the distance3d of Algorithm 2.
//
// Heights along a segment are linear between its end vertices, so the 3D chainage of a point
// at parameter u is S3_k + u * l3_k (section 1.3) and walking d from chainage s3 lands at
// s3 + d. A segment with a missing end height counts its 2D length (section 5.2 fallback).
// Zero-length segments (repeated vertices) are kept: snapping skips them, walking steps over.

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "ommgps/geo/polyline.hpp"

namespace ommgps::geo {

class Terrain;

// A point on the route: on segment `segment` (vertices segment, segment+1) at parameter u.
struct RoutePosition {
  std::size_t segment = 0;
  double u = 0.0;        // [0, 1]
  Vec2 point{0.0, 0.0};  // m, route CRS
  double s2 = 0.0;       // m, 2D chainage
  double s3 = 0.0;       // m, 3D chainage
};

struct ChainageWindow {
  double s_min = -std::numeric_limits<double>::infinity();  // m, 2D chainage
  double s_max = std::numeric_limits<double>::infinity();
};

// The route-stage parameters of ALGORITHMS.md section 8 ("route" rows).
struct RouteParameters {
  double offset_m = 5.0;                   // m, route line left of the centre-line [P] §1.3
  double chainage_window_back_m = 50.0;    // m, snap window behind s_pred [R] §1.3 step 1
  double chainage_window_ahead_m = 200.0;  // m, snap window ahead of s_pred [R] §1.3 step 1
  OffsetOptions offset;                    // mitre limit of the offset line [R] §1.3
  double beacon_max_offset_m = 50.0;       // m, a beacon farther from R is an input error [R]

  ChainageWindow windowAround(double s_pred) const {
    return {s_pred - chainage_window_back_m, s_pred + chainage_window_ahead_m};
  }
};

struct Snap {
  RoutePosition at;          // the foot point F: the normal intersect of P with the line
  double distance = 0.0;     // m, |P - F|
  double cross_track = 0.0;  // m, n . (P - F), positive left of travel
  double bearing = 0.0;      // rad, atan2(dE, dN) of the segment, clockwise from grid north
  Vec2 tangent{0.0, 1.0};    // unit, along travel
  Vec2 normal{-1.0, 0.0};    // unit, section 1.3 step 4 (left normal, or the distance
                             // gradient at a corner's outer wedge)
};

struct Walk {
  RoutePosition at;
  bool end_of_route = false;  // the distance ran past an end of the route
};

class Route {
 public:
  // heights: one per vertex (nullopt where unknown) or empty for a 2D route. Throws
  // std::invalid_argument for fewer than 2 vertices, no non-zero segment, non-finite
  // coordinates or a heights vector of the wrong size.
  explicit Route(Polyline vertices, std::vector<std::optional<double>> heights = {});
  // Vertex heights from the DTM (Algorithm 2's DTMZ at the vertices).
  static Route withTerrain(Polyline vertices, const Terrain& terrain);
  ~Route();
  Route(Route&&) noexcept;
  Route& operator=(Route&&) noexcept;
  Route(const Route&);
  Route& operator=(const Route&);

  const Polyline& vertices() const;
  const std::vector<std::optional<double>>& heights() const;
  std::size_t segmentCount() const { return vertices().size() - 1; }
  double length2d() const;
  double length3d() const;
  double chainage2d(std::size_t vertex) const;
  double chainage3d(std::size_t vertex) const;
  // Segments whose 3D length fell back to 2D because an end height is missing.
  std::size_t segmentsWithout3d() const;

  // Nearest point of the route to p, among segments overlapping the window. On a tie within
  // 1e-6 m the candidate whose chainage is nearest s_pred (else the lower chainage) wins.
  // A window that misses the route is clamped to its nearest end.
  Snap snap(const Vec2& p, const ChainageWindow& window = {},
            std::optional<double> s_pred = std::nullopt) const;
  // The first position of a track moving along heading: where the route passes within
  // street_m of its nearest pass more than once (out and back along one street, a loop that
  // ends on its first street), the pass whose direction of travel is nearest heading's. A zero
  // heading gives snap(p).
  Snap snapHeading(const Vec2& p, const Vec2& heading, double street_m) const;

  RoutePosition at(std::size_t segment, double u) const;
  RoutePosition atChainage2d(double s2) const;                   // clamped to [0, length2d]
  RoutePosition atChainage3d(double s3) const;                   // clamped to [0, length3d]
  std::optional<double> heightAt(const RoutePosition& p) const;  // linear along the segment
  double bearingAt(const RoutePosition& p) const;

  // Algorithm 1: travel distance3d (m, 3D metres; negative walks backwards) from `from`.
  Walk walk(const RoutePosition& from, double distance3d) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::geo
