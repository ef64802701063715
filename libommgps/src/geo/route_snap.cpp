// Route::snap: the projection proj_R(P) of ALGORITHMS.md section 1.3.
#include <algorithm>
#include <cmath>

#include "route_impl.hpp"

namespace ommgps::geo {
namespace {
constexpr double kTie = 1e-6;            // m, distances this close are a tie (§1.3 step 3)
constexpr std::size_t kLinearScan = 64;  // windows of at most this many segments are scanned

// Nearest non-zero segment after (step +1) or before (step -1) segment k, if any.
std::optional<std::size_t> neighbour(const std::vector<double>& l2, std::size_t k, int step) {
  for (std::size_t j = k + step; j < l2.size(); j += step) {
    if (l2[j] > 0.0) return j;
  }
  return std::nullopt;
}
}  // namespace

Route::Impl::Nearest Route::Impl::nearest(const Vec2& p, double lo, double hi,
                                          std::optional<double> s_pred) const {
  const std::size_t last = segments() - 1;
  const std::size_t k_lo =
      std::min<std::size_t>(std::upper_bound(s2.begin(), s2.end(), lo) - s2.begin() - 1, last);
  const std::size_t above = std::lower_bound(s2.begin(), s2.end(), hi) - s2.begin();
  const std::size_t k_hi = std::min<std::size_t>(std::max<std::size_t>(above, 1) - 1, last);
  const std::size_t k_first = std::min(k_lo, k_hi);
  // Tie-break of step 3: nearer s_pred, else the lower chainage (independent of visit order).
  const auto preferred = [&](double s_a, double s_b) {
    return s_pred ? std::fabs(s_a - *s_pred) < std::fabs(s_b - *s_pred) : s_a < s_b;
  };

  Nearest best;
  const auto consider = [&](std::size_t k) {
    if (k < k_first || k > k_hi || l2[k] == 0.0) return best.distance;
    Nearest c;
    c.k = k;
    // Only the part of the segment inside the window counts.
    const double u_lo = std::max(0.0, (lo - s2[k]) / l2[k]);
    const double u_hi = std::min(1.0, (hi - s2[k]) / l2[k]);
    c.u = std::clamp(foot(k, p), u_lo, std::max(u_lo, u_hi));
    c.distance = distanceAt(k, c.u, p);
    c.s2 = s2[k] + c.u * l2[k];
    const bool tie = std::fabs(c.distance - best.distance) <= kTie;
    if ((!tie && c.distance < best.distance) || (tie && preferred(c.s2, best.s2))) {
      best = c;
    }
    return best.distance;
  };
  if (k_hi - k_first + 1 <= kLinearScan) {
    for (std::size_t k = k_first; k <= k_hi; ++k) consider(k);
  } else {
    grid.search(p, consider);
  }
  if (!std::isfinite(best.distance)) {  // only zero-length segments in the window
    best.k = k_first;
    best.distance = (p - v[k_first]).norm();
  }
  return best;
}

Vec2 Route::Impl::snapNormal(std::size_t k, double u, const Vec2& p, const Vec2& at) const {
  const Vec2 n_k = leftNormal(k);
  // At a corner (foot point on an interior vertex) the normal is the distance gradient
  // (§1.3 step 4), signed towards the left side: the side of the sum of the two left normals,
  // which, unlike n_k alone, stays unambiguous for turns sharper than 90 degrees.
  const auto other = u <= 0.0   ? neighbour(l2, k, -1)
                     : u >= 1.0 ? neighbour(l2, k, +1)
                                : std::nullopt;
  if (!other) return n_k;
  const Vec2 sum = n_k + leftNormal(*other);
  const Vec2 diff = p - at;
  if (diff.norm() >= kTie) {
    const Vec2 normal = diff.normalized();
    return normal.dot(sum.squaredNorm() > 1e-12 ? sum : n_k) < 0.0 ? Vec2(-normal) : normal;
  }
  return sum.squaredNorm() > 1e-12 ? Vec2(sum.normalized()) : n_k;  // the bisector
}

Snap Route::snap(const Vec2& p, const ChainageWindow& window, std::optional<double> s_pred) const {
  const Impl& m = *impl_;
  const double length = m.s2.back();
  // A window beyond an end of the route shrinks to that end.
  const double lo = std::clamp(std::min(window.s_min, window.s_max), 0.0, length);
  const double hi = std::clamp(std::max(window.s_min, window.s_max), 0.0, length);
  const Impl::Nearest best = m.nearest(p, lo, hi, s_pred);
  Snap out;
  out.at = at(best.k, best.u);
  out.distance = best.distance;
  out.tangent = m.tangent[best.k];
  out.bearing = std::atan2(out.tangent.x(), out.tangent.y());
  out.normal = m.snapNormal(best.k, best.u, p, out.at.point);
  out.cross_track = out.normal.dot(p - out.at.point);
  return out;
}

// A pass: a run of consecutive segments within reach of p (zero-length ones join it); the
// nearest point of each is a candidate.
Snap Route::snapHeading(const Vec2& p, const Vec2& heading, double street_m) const {
  const Snap nearest = snap(p);
  if (!(heading.squaredNorm() > 0.0)) return nearest;
  const Impl& m = *impl_;
  const Vec2 along = heading.normalized();
  const double reach = nearest.distance + street_m;
  const auto within = [&](std::size_t k) { return m.l2[k] == 0.0 || m.distance(k, p) <= reach; };
  Snap best = nearest;
  for (std::size_t k = 0; k < m.segments(); ++k) {
    if (m.l2[k] == 0.0 || !within(k)) continue;
    std::size_t end = k;
    while (end + 1 < m.segments() && within(end + 1)) ++end;
    const Snap pass = snap(p, {m.s2[k], m.s2[end + 1]});
    if (pass.tangent.dot(along) > best.tangent.dot(along)) best = pass;
    k = end;
  }
  return best;
}

}  // namespace ommgps::geo
