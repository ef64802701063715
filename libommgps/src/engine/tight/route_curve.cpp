#include "ommgps/engine/tight/route_curve.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ommgps::engine {
namespace {

// m. Between nodes the antenna path is a chord: over 10 m of a 100 m radius bend the chord
// is 0.1 m off the arc, and the DTM is sampled at least this often.
constexpr double kNodeSpacing = 10.0;

}  // namespace

RouteCurve::RouteCurve(const geo::Route& route, const geo::Frames& frames,
                       const geo::Terrain* terrain, double antenna_height_m)
    : route_(route),
      frames_(frames),
      terrain_(terrain),
      antenna_height_m_(antenna_height_m),
      segments_(route.segmentCount()) {
  vertex_s3_.reserve(route.vertices().size());
  for (std::size_t v = 0; v < route.vertices().size(); ++v) {
    vertex_s3_.push_back(route.chainage3d(v));
  }
}

double RouteCurve::groundHeight(const geo::RoutePosition& p) const {
  if (terrain_) {
    if (const auto h = terrain_->height(p.point)) return *h;
  }
  return route_.heightAt(p).value_or(NAN);
}

const std::vector<RouteCurve::Node>& RouteCurve::nodes(std::size_t segment) const {
  auto& out = segments_[segment];
  if (!out.empty()) return out;
  const double s0 = vertex_s3_[segment], length = vertex_s3_[segment + 1] - s0;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kNodeSpacing)));
  out.reserve(steps + 1);
  for (int i = 0; i <= steps; ++i) {
    const double u = static_cast<double>(i) / steps;
    const geo::RoutePosition p = route_.at(segment, u);
    const double ground = groundHeight(p);
    const Geodetic g = frames_.geodeticAtOrthometric(
        p.point, (std::isfinite(ground) ? ground : 0.0) + antenna_height_m_);
    const Vec3 up(std::cos(g.lat) * std::cos(g.lon), std::cos(g.lat) * std::sin(g.lon),
                  std::sin(g.lat));
    out.push_back({s0 + u * length, geodeticToEcef(g), up});
  }
  return out;
}

// Whether at(s3) would look up interval i again: s3 within its segment, and the segment's
// nodes' upper_bound there is i's end node.
bool RouteCurve::within(const Interval& i, double s3) const {
  if (!(vertex_s3_[i.segment] <= s3 && s3 < vertex_s3_[i.segment + 1])) return false;
  const auto& n = segments_[i.segment];
  return (i.next == 1 || n[i.next - 1].s3 <= s3) && (i.next + 1 == n.size() || s3 < n[i.next].s3);
}

RouteCurve::Interval RouteCurve::lookUp(double s3) const {
  // The segment holding s3; zero-length segments never do.
  auto it = std::upper_bound(vertex_s3_.begin(), vertex_s3_.end(), s3);
  std::size_t segment = it == vertex_s3_.begin() ? 0 : (it - vertex_s3_.begin()) - 1;
  while (segment + 1 < vertex_s3_.size() && vertex_s3_[segment + 1] <= vertex_s3_[segment]) {
    ++segment;  // s3 at a repeated vertex
  }
  if (segment + 1 >= vertex_s3_.size()) {  // the end of the route: its last real segment
    segment = vertex_s3_.size() - 2;
    while (segment > 0 && vertex_s3_[segment + 1] <= vertex_s3_[segment]) --segment;
  }
  const auto& n = nodes(segment);
  const auto next = std::upper_bound(n.begin() + 1, n.end() - 1, s3,
                                     [](double s, const Node& node) { return s < node.s3; });
  Interval i;
  i.segment = segment;
  i.next = static_cast<std::size_t>(next - n.begin());
  i.tangent = (next->ecef - (next - 1)->ecef).normalized();
  i.left = (next - 1)->up.cross(i.tangent).normalized();
  return i;
}

RouteCurve::Point RouteCurve::at(double s3) const {
  s3 = std::clamp(s3, 0.0, length());
  if (!recent_[0] || !within(*recent_[0], s3)) {
    if (recent_[1] && within(*recent_[1], s3)) {
      std::swap(recent_[0], recent_[1]);
    } else {
      recent_[1] = recent_[0];
      recent_[0] = lookUp(s3);
    }
  }
  const Interval& i = *recent_[0];
  const auto& n = segments_[i.segment];
  const Node& a = n[i.next - 1];
  const Node& b = n[i.next];
  const double span = b.s3 - a.s3;
  const double f = span > 0.0 ? (s3 - a.s3) / span : 0.0;
  Point p;
  p.ecef = a.ecef + f * (b.ecef - a.ecef);
  p.tangent = i.tangent;
  p.left = i.left;
  return p;
}

double RouteCurve::turn(double from_s3, double to_s3) const {
  const Point a = at(from_s3), b = at(to_s3);
  return std::atan2(b.tangent.dot(a.left), b.tangent.dot(a.tangent));
}

}  // namespace ommgps::engine
