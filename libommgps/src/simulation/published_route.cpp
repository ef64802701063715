#include "ommgps/simulation/published_route.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ommgps::sim {
namespace {

// The centre-line with vertices at most kPublishedVertexSpacing_m apart, its own kept.
geo::Polyline densified(const geo::Polyline& line) {
  geo::Polyline out;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec2 d = line[k + 1] - line[k];
    const int parts =
        std::max(1, static_cast<int>(std::ceil(d.norm() / kPublishedVertexSpacing_m)));
    for (int i = 0; i < parts; ++i) out.push_back(line[k] + d * (static_cast<double>(i) / parts));
  }
  if (!line.empty()) out.push_back(line.back());
  return out;
}

// Unit normal left of travel at vertex k: of the mean direction of its two segments.
Vec2 leftAt(const geo::Polyline& v, std::size_t k) {
  const Vec2 ahead = v[std::min(k + 1, v.size() - 1)] - v[k > 0 ? k - 1 : 0];
  const Vec2 u = ahead.normalized();
  return {-u.y(), u.x()};
}

}  // namespace

io::RouteLine publishedRoute(const io::RouteLine& centre, const TripGeometry& g, Rng rng) {
  io::RouteLine out = centre;
  out.accuracy_m = std::max(0.0, g.published_error_m);  // what its publisher states
  if (!(g.published_error_m > 0.0) || centre.vertices.size() < 2) return out;
  out.vertices = densified(centre.vertices);
  geo::Polyline& v = out.vertices;
  const std::vector<Vec2> left = [&] {
    std::vector<Vec2> l;
    for (std::size_t k = 0; k < v.size(); ++k) l.push_back(leftAt(v, k));
    return l;
  }();
  double error = g.published_error_m * rng.normal();
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0) {
      const double step = (v[k] - v[k - 1]).norm();
      const double rho =
          g.published_error_length_m > 0.0 ? std::exp(-step / g.published_error_length_m) : 0.0;
      error = rho * error + g.published_error_m * std::sqrt(1.0 - rho * rho) * rng.normal();
    }
    v[k] += error * left[k];
  }
  return out;
}

}  // namespace ommgps::sim
