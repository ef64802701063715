// Route::snap: the projection proj_R(P) of ALGORITHMS.md section 1.3.
#include <algorithm>
#include <cmath>
#include <limits>

#include "route_impl.hpp"

namespace ommgps::geo {
namespace {
constexpr double kTie = 1e-6;            // m, distances this close are a tie (§1.3 step 3)
constexpr std::size_t kLinearScan = 64;  // windows of at most this many segments are scanned

struct Candidate {
  std::size_t k = 0;
  double u = 0.0;
  double distance = std::numeric_limits<double>::infinity();
  double s2 = 0.0;
};

// Nearest non-zero segment after (step +1) or before (step -1) segment k, if any.
std::optional<std::size_t> neighbour(const std::vector<double>& l2, std::size_t k, int step) {
  for (std::size_t j = k + step; j < l2.size(); j += step) {
    if (l2[j] > 0.0) return j;
  }
  return std::nullopt;
}
}  // namespace

Snap Route::snap(const Vec2& p, const ChainageWindow& window, std::optional<double> s_pred) const {
  const Impl& m = *impl_;
  const double length = m.s2.back();
  // A window beyond an end of the route shrinks to that end.
  const double lo = std::clamp(std::min(window.s_min, window.s_max), 0.0, length);
  const double hi = std::clamp(std::max(window.s_min, window.s_max), 0.0, length);
  const std::size_t last = m.segments() - 1;
  const std::size_t k_lo = std::min<std::size_t>(
      std::upper_bound(m.s2.begin(), m.s2.end(), lo) - m.s2.begin() - 1, last);
  const std::size_t above = std::lower_bound(m.s2.begin(), m.s2.end(), hi) - m.s2.begin();
  const std::size_t k_hi = std::min<std::size_t>(std::max<std::size_t>(above, 1) - 1, last);
  const std::size_t k_first = std::min(k_lo, k_hi);
  // Tie-break of step 3: nearer s_pred, else the lower chainage (independent of visit order).
  const auto preferred = [&](double s_a, double s_b) {
    return s_pred ? std::fabs(s_a - *s_pred) < std::fabs(s_b - *s_pred) : s_a < s_b;
  };

  Candidate best;
  const auto consider = [&](std::size_t k) {
    if (k < k_first || k > k_hi || m.l2[k] == 0.0) return best.distance;
    Candidate c;
    c.k = k;
    // Only the part of the segment inside the window counts.
    const double u_lo = std::max(0.0, (lo - m.s2[k]) / m.l2[k]);
    const double u_hi = std::min(1.0, (hi - m.s2[k]) / m.l2[k]);
    c.u = std::clamp(m.foot(k, p), u_lo, std::max(u_lo, u_hi));
    c.distance = m.distanceAt(k, c.u, p);
    c.s2 = m.s2[k] + c.u * m.l2[k];
    const bool tie = std::fabs(c.distance - best.distance) <= kTie;
    if ((!tie && c.distance < best.distance) || (tie && preferred(c.s2, best.s2))) {
      best = c;
    }
    return best.distance;
  };
  if (k_hi - k_first + 1 <= kLinearScan) {
    for (std::size_t k = k_first; k <= k_hi; ++k) consider(k);
  } else {
    m.grid.search(p, consider);
  }
  if (!std::isfinite(best.distance)) {  // only zero-length segments in the window
    best.k = k_first;
    best.distance = (p - m.v[k_first]).norm();
  }

  Snap out;
  out.at = at(best.k, best.u);
  out.distance = best.distance;
  out.tangent = m.tangent[best.k];
  out.bearing = std::atan2(out.tangent.x(), out.tangent.y());
  const Vec2 n_k = m.leftNormal(best.k);
  out.normal = n_k;
  // At a corner (foot point on an interior vertex) the normal is the distance gradient
  // (§1.3 step 4), signed towards the left side: the side of the sum of the two left normals,
  // which, unlike n_k alone, stays unambiguous for turns sharper than 90 degrees.
  const auto other = best.u <= 0.0   ? neighbour(m.l2, best.k, -1)
                     : best.u >= 1.0 ? neighbour(m.l2, best.k, +1)
                                     : std::nullopt;
  if (other) {
    const Vec2 sum = n_k + m.leftNormal(*other);
    const Vec2 diff = p - out.at.point;
    if (diff.norm() >= kTie) {
      out.normal = diff.normalized();
      if (out.normal.dot(sum.squaredNorm() > 1e-12 ? sum : n_k) < 0.0) out.normal = -out.normal;
    } else if (sum.squaredNorm() > 1e-12) {
      out.normal = sum.normalized();  // bisector of the two left normals
    }
  }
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
