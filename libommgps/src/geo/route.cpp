#include "ommgps/geo/route.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ommgps/geo/terrain.hpp"
#include "route_impl.hpp"

namespace ommgps::geo {
namespace {
// A zero-length segment's tangent: the nearest non-zero segment's, after it, else before it.
void fillZeroLengthTangents(std::vector<Vec2>& tangent, const std::vector<double>& l2) {
  const std::size_t n = tangent.size();
  for (std::size_t k = n; k-- > 0;) {
    if (l2[k] == 0.0 && k + 1 < n) tangent[k] = tangent[k + 1];
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (l2[k] == 0.0 && tangent[k].isZero() && k > 0) tangent[k] = tangent[k - 1];
  }
}

// Index k of the segment holding chainage s in the per-vertex table S, and u along it.
std::pair<std::size_t, double> locate(const std::vector<double>& S, const std::vector<double>& l,
                                      double s) {
  s = std::clamp(s, 0.0, S.back());
  const auto it = std::upper_bound(S.begin(), S.end(), s);
  const std::size_t k = std::min<std::size_t>(it - S.begin() - 1, l.size() - 1);
  const double u = l[k] > 0.0 ? std::clamp((s - S[k]) / l[k], 0.0, 1.0) : 0.0;
  return {k, u};
}
}  // namespace

Route::Route(Polyline vertices, std::vector<std::optional<double>> heights)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (vertices.size() < 2) throw std::invalid_argument("a route needs at least 2 vertices");
  if (!heights.empty() && heights.size() != vertices.size()) {
    throw std::invalid_argument("a route needs one height per vertex or none");
  }
  for (const auto& p : vertices) {
    if (!p.allFinite()) throw std::invalid_argument("a route vertex is not a finite number");
  }
  m.v = std::move(vertices);
  m.h = heights.empty() ? std::vector<std::optional<double>>(m.v.size()) : std::move(heights);
  const std::size_t n = m.segments();
  m.l2.resize(n);
  m.l3.resize(n);
  m.tangent.assign(n, Vec2::Zero());
  m.s2.assign(n + 1, 0.0);
  m.s3.assign(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 d = m.v[k + 1] - m.v[k];
    m.l2[k] = d.norm();
    if (m.l2[k] > 0.0) m.tangent[k] = d / m.l2[k];
    const bool has3d = m.h[k] && m.h[k + 1];
    m.l3[k] = has3d ? std::hypot(m.l2[k], *m.h[k + 1] - *m.h[k]) : m.l2[k];
    if (!has3d && m.l2[k] > 0.0) ++m.without_3d;
    m.s2[k + 1] = m.s2[k] + m.l2[k];
    m.s3[k + 1] = m.s3[k] + m.l3[k];
  }
  if (m.s2.back() <= 0.0) throw std::invalid_argument("a route needs a segment of non-zero length");
  fillZeroLengthTangents(m.tangent, m.l2);
  m.grid = detail::SegmentGrid(m.v);
}

Route Route::withTerrain(Polyline vertices, const Terrain& terrain) {
  std::vector<std::optional<double>> heights;
  heights.reserve(vertices.size());
  for (const auto& p : vertices) heights.push_back(terrain.height(p));
  return Route(std::move(vertices), std::move(heights));
}

Route::~Route() = default;
Route::Route(Route&&) noexcept = default;
Route& Route::operator=(Route&&) noexcept = default;
Route::Route(const Route& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
Route& Route::operator=(const Route& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}

const Polyline& Route::vertices() const {
  return impl_->v;
}
const std::vector<std::optional<double>>& Route::heights() const {
  return impl_->h;
}
double Route::length2d() const {
  return impl_->s2.back();
}
double Route::length3d() const {
  return impl_->s3.back();
}
double Route::chainage2d(std::size_t vertex) const {
  return impl_->s2.at(vertex);
}
double Route::chainage3d(std::size_t vertex) const {
  return impl_->s3.at(vertex);
}
std::size_t Route::segmentsWithout3d() const {
  return impl_->without_3d;
}

RoutePosition Route::at(std::size_t segment, double u) const {
  const Impl& m = *impl_;
  segment = std::min(segment, m.segments() - 1);
  u = std::clamp(u, 0.0, 1.0);
  return {segment, u, m.v[segment] + u * (m.v[segment + 1] - m.v[segment]),
          m.s2[segment] + u * m.l2[segment], m.s3[segment] + u * m.l3[segment]};
}

RoutePosition Route::atChainage2d(double s2) const {
  const auto [k, u] = locate(impl_->s2, impl_->l2, s2);
  return at(k, u);
}

RoutePosition Route::atChainage3d(double s3) const {
  const auto [k, u] = locate(impl_->s3, impl_->l3, s3);
  return at(k, u);
}

std::optional<double> Route::heightAt(const RoutePosition& p) const {
  const auto& a = impl_->h[p.segment];
  const auto& b = impl_->h[p.segment + 1];
  if (!a || !b) return p.u <= 0.0 ? a : (p.u >= 1.0 ? b : std::nullopt);
  return *a + p.u * (*b - *a);
}

double Route::bearingAt(const RoutePosition& p) const {
  const Vec2& t = impl_->tangent[p.segment];
  return std::atan2(t.x(), t.y());
}

// Algorithm 1 of section 5.1, in both directions: D1..D2 is the 3D distance span of the
// segment being entered; the loop stops at the segment where the distance runs out.
Walk Route::walk(const RoutePosition& from, double distance3d) const {
  const Impl& m = *impl_;
  const bool forward = distance3d >= 0.0;
  const double d = std::fabs(distance3d);
  std::size_t k = std::min(from.segment, m.segments() - 1);
  const double u0 = std::clamp(from.u, 0.0, 1.0);
  double d1 = 0.0;
  double d2 = m.l3[k] * (forward ? 1.0 - u0 : u0);
  while (d2 < d && (forward ? k + 1 < m.segments() : k > 0)) {
    k = forward ? k + 1 : k - 1;
    d1 = d2;
    d2 = d1 + m.l3[k];
  }
  if (d > d2 + 1e-9) return {at(forward ? m.segments() - 1 : 0, forward ? 1.0 : 0.0), true};
  // Where this segment's stretch starts (the anchor on the first one) and ends.
  const double start = k == from.segment ? u0 : (forward ? 0.0 : 1.0);
  const double end = forward ? 1.0 : 0.0;
  const double beta = d2 - d1 <= 1e-9 ? 1.0 : std::clamp((d - d1) / (d2 - d1), 0.0, 1.0);
  return {at(k, start + beta * (end - start)), false};
}

}  // namespace ommgps::geo
