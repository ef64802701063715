#include "ommgps/gnss/spp_velocity.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "ldlt_condition.hpp"
#include "ommgps/gnss/measurement_model.hpp"
#include "ommgps/gnss/signal_selection.hpp"

namespace ommgps::gnss {
namespace {

constexpr int kUnknowns = 4;         // v_r and the clock drift
constexpr double kMinRcond = 1e-12;  // normal matrix conditioning, as SppOptions::max_condition

// One range-rate row: observed minus the satellite terms, against [v_r, d].
struct RateRow {
  Eigen::RowVector4d h;
  double y = 0.0;  // -lambda D - e.v_s - Sagnac(v_s) + c dt_s'
  double weight = 0.0;
};

std::optional<RateRow> rateRow(const SatObservation& obs, const SppSatellite& used, const Vec3& rx,
                               const GpsTime& t, const NavigationStore& nav, const SppOptions& o) {
  const auto sig = selectPseudorange(obs, o.precision_code_first);
  if (!sig || !sig->doppler_hz) return std::nullopt;
  const auto sat = satelliteAtTransmission(nav, obs.sat, t, sig->pseudorange_m, o.satellite);
  if (!sat) return std::nullopt;
  const double range_rate = -kSpeedOfLight / carrierHz(*sat) * *sig->doppler_hz;
  // The transmission time runs at dt_tx / dt_rx = 1 - Pdot / c: the satellite's motion as
  // the receiver sees it is scaled so (up to 3 mm/s per satellite, v^2 / c).
  const double transmission_rate = 1.0 - range_rate / kSpeedOfLight;
  const Vec3& xs = sat->position;
  const Vec3 vs = sat->velocity * transmission_rate;
  const Vec3 e = (xs - rx).normalized();
  const double k = wgs84::kOmegaEarth / kSpeedOfLight;
  RateRow r;
  r.h << -e.x() - k * xs.y(), -e.y() + k * xs.x(), -e.z(), 1.0;
  r.y = range_rate - e.dot(vs) - k * (vs.x() * rx.y() - vs.y() * rx.x()) +
        kSpeedOfLight * sat->clock_drift * transmission_rate;
  const double sin_el = std::sin(used.azel.elevation);
  r.weight = sin_el * sin_el;
  return r;
}

struct Fit {
  Eigen::Vector4d x;
  double max_residual = 0.0;  // m/s, largest |y - H x|
  double square_sum = 0.0;    // weighted
};

// Weighted least squares of the rows; nullopt with fewer rows than unknowns or a singular
// geometry.
std::optional<Fit> fit(const std::vector<RateRow>& rows) {
  if (static_cast<int>(rows.size()) < kUnknowns) return std::nullopt;
  Eigen::Matrix4d n = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  for (const auto& r : rows) {
    n += r.weight * r.h.transpose() * r.h;
    b += r.weight * r.h.transpose() * r.y;
  }
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(n);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || !rcondAtLeast(n, ldlt, kMinRcond)) {
    return std::nullopt;
  }
  Fit f{ldlt.solve(b)};
  for (const auto& r : rows) {
    const double v = r.y - r.h * f.x;
    f.max_residual = std::max(f.max_residual, std::fabs(v));
    f.square_sum += r.weight * v * v;
  }
  return f;
}

// The row whose removal leaves the smallest weighted square sum.
std::size_t worstRow(const std::vector<RateRow>& rows) {
  std::size_t drop = 0;
  double best = INFINITY;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<RateRow> subset = rows;
    subset.erase(subset.begin() + static_cast<long>(i));
    const auto f = fit(subset);
    if (f && f->square_sum < best) best = f->square_sum, drop = i;
  }
  return drop;
}

}  // namespace

std::optional<SppVelocity> solveVelocity(const ObservationEpoch& epoch, const SppSolution& fix,
                                         const NavigationStore& nav, const SppOptions& o) {
  if (!fix.ok()) return std::nullopt;
  std::vector<RateRow> rows;
  for (const SppSatellite& used : fix.satellites) {
    for (const SatObservation& obs : epoch.sats) {
      if (obs.sat != used.sat) continue;
      if (const auto r = rateRow(obs, used, fix.position, epoch.time, nav, o)) rows.push_back(*r);
      break;
    }
  }
  auto f = fit(rows);
  // A faulty range rate spreads over the others' residuals: drop the one whose removal
  // fits the rest best, while a redundant set remains to tell.
  while (f && f->max_residual > o.doppler_max_residual_mps) {
    if (static_cast<int>(rows.size()) <= kUnknowns + 1) return std::nullopt;
    rows.erase(rows.begin() + static_cast<long>(worstRow(rows)));
    f = fit(rows);
  }
  if (!f) return std::nullopt;
  return SppVelocity{f->x.head<3>(), f->x[3], static_cast<int>(rows.size())};
}

}  // namespace ommgps::gnss
