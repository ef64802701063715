#include "ommgps/engine/tight/range_measurements.hpp"

#include <algorithm>
#include <cmath>

#include "ommgps/gnss/signal_selection.hpp"

namespace ommgps::engine {
namespace {

constexpr double kMinSinElevation = 0.05;  // no infinite sigma at the horizon

// The Doppler of the same band and tracking as the pseudorange chosen (C1C -> D1C), else
// any Doppler of that band; Hz, nullopt where the satellite has none.
std::optional<double> doppler(const gnss::SatObservation& obs, const std::string& code) {
  const gnss::Signal* band = nullptr;
  for (const auto& s : obs.signals) {
    if (s.code[0] != 'D' || s.code[1] != code[1] || s.value == 0.0) continue;
    if (s.code[2] == code[2]) return s.value;
    if (!band) band = &s;
  }
  if (band) return band->value;
  return std::nullopt;
}

// Weighted median of values (weights > 0).
double weightedMedian(std::vector<std::pair<double, double>>& vw) {
  std::sort(vw.begin(), vw.end());
  double total = 0.0;
  for (const auto& [v, w] : vw) total += w;
  double acc = 0.0;
  for (const auto& [v, w] : vw) {
    acc += w;
    if (acc >= 0.5 * total) return v;
  }
  return vw.back().first;
}

// d/dt of the Sagnac term of gnss::sagnacRange for satellite and receiver velocities.
double sagnacRate(const Vec3& xs, const Vec3& vs, const Vec3& xr, const Vec3& vr) {
  return wgs84::kOmegaEarth *
         (vs.x() * xr.y() + xs.x() * vr.y() - vs.y() * xr.x() - xs.y() * vr.x()) / kSpeedOfLight;
}

}  // namespace

RangeMeasurements::RangeMeasurements(const std::vector<gnss::System>& clocks,
                                     const TightParameters& params,
                                     const gnss::MeasurementModel& model)
    : clock_of_system_(128, -1),
      p_(params),
      model_(model),
      clocks_(static_cast<int>(clocks.size())) {
  for (std::size_t i = 0; i < clocks.size(); ++i) {
    clock_of_system_[static_cast<unsigned char>(clocks[i])] = static_cast<int>(i);
  }
}

int RangeMeasurements::rateCount() const {
  return static_cast<int>(
      std::count_if(ranges_.begin(), ranges_.end(), [](const auto& r) { return r.has_rate; }));
}

void RangeMeasurements::build(const gnss::ObservationEpoch& epoch,
                              const std::vector<gnss::SppCandidate>& sats, const Vec3& reference,
                              double correlation) {
  ranges_.clear();
  const Geodetic geo = ecefToGeodetic(reference);
  const double mask = model_.options().elevation_mask_deg * kDegToRad;
  for (const auto& c : sats) {
    gnss::SppSatellite u;
    model_.evaluate(c, epoch.time, reference, geo, true, u);
    // A record that gives no finite state is no measurement (nor is one below the mask).
    if (!std::isfinite(u.corrected_pseudorange_m) || !c.sat.position.allFinite() ||
        !(u.azel.elevation >= mask)) {
      continue;
    }
    const auto obs = std::find_if(epoch.sats.begin(), epoch.sats.end(),
                                  [&](const auto& o) { return o.sat == c.sat.sat; });
    const auto sel = gnss::selectPseudorange(*obs, model_.options().precision_code_first);
    RangeMeasurement r;
    r.sat = c.sat.sat;
    r.clock = clock_of_system_[static_cast<unsigned char>(gnss::clockSystem(r.sat.system))];
    if (r.clock < 0) continue;
    r.position = c.sat.position;
    r.pseudorange_m = u.corrected_pseudorange_m;
    r.azel = u.azel;
    const double s = std::max(std::sin(u.azel.elevation), kMinSinElevation);
    double factor = correlation;
    if (p_.cn0_ref_dbhz > 0.0 && sel->snr_dbhz && *sel->snr_dbhz < p_.cn0_ref_dbhz) {
      factor *= std::pow(10.0, (p_.cn0_ref_dbhz - *sel->snr_dbhz) / 10.0);
    }
    r.sigma_m =
        std::sqrt((p_.pr_sigma_m * p_.pr_sigma_m + std::pow(p_.pr_sigma_el_m / s, 2)) * factor +
                  c.sat.variance_m2);
    const auto d = doppler(*obs, sel->code);
    const auto motion = d ? gnss::satelliteMotion(model_.navigation(), c.sat) : std::nullopt;
    if (motion && std::isfinite(*d) && motion->velocity.allFinite()) {
      r.has_rate = true;
      r.velocity = motion->velocity;
      r.range_rate_mps =
          -*d * kSpeedOfLight / gnss::carrierHz(c.sat) + kSpeedOfLight * motion->clock_drift;
      r.sigma_rate_mps = p_.doppler_sigma_mps * std::sqrt(factor) / s;
    }
    ranges_.push_back(r);
  }
}

double RangeMeasurements::routeSigma2(const Vec3& los, const RouteCurve::Point& p) const {
  const double across = p_.route_sigma_m * los.dot(p.left);
  return across * across;
}

void RangeMeasurements::linearise(const RouteCurve& curve, const Eigen::VectorXd& x,
                                  Linearisation& out) const {
  const int n = static_cast<int>(ranges_.size()), rows = n + rateCount();
  out.residual.resize(rows);
  out.sigma.resize(rows);
  out.H.setZero(rows, x.size());
  const RouteCurve::Point p = curve.at(x[kChainage]);
  const Vec3 v_rx = p.tangent * x[kSpeed];
  int k = n;
  for (int j = 0; j < n; ++j) {
    const RangeMeasurement& r = ranges_[j];
    Vec3 los;
    const double range = gnss::sagnacRange(r.position, p.ecef, &los);
    const int clock = kFirstClock + r.clock;
    const double along = -los.dot(p.tangent);
    out.residual[j] = r.pseudorange_m - (range + x[clock]);
    out.sigma[j] = std::sqrt(r.sigma_m * r.sigma_m + routeSigma2(los, p));
    out.H(j, kChainage) = along;
    out.H(j, clock) = 1.0;
    if (!r.has_rate) continue;
    const double rate =
        los.dot(r.velocity - v_rx) + sagnacRate(r.position, r.velocity, p.ecef, v_rx);
    out.residual[k] = r.range_rate_mps - (rate + x[kClockDrift]);
    out.sigma[k] = r.sigma_rate_mps;
    out.H(k, kSpeed) = along;
    out.H(k, kClockDrift) = 1.0;
    ++k;
  }
}

Eigen::VectorXd RangeMeasurements::withProfiledClocks(const RouteCurve& curve,
                                                      Eigen::VectorXd x) const {
  Linearisation m;
  linearise(curve, x, m);
  std::vector<std::vector<std::pair<double, double>>> by_clock(clocks_);
  std::vector<std::pair<double, double>> rates;
  const int n = static_cast<int>(ranges_.size());
  int k = n;
  for (int j = 0; j < n; ++j) {
    by_clock[ranges_[j].clock].push_back({m.residual[j], 1.0 / (m.sigma[j] * m.sigma[j])});
    if (ranges_[j].has_rate) {
      rates.push_back({m.residual[k], 1.0 / (m.sigma[k] * m.sigma[k])});
      ++k;
    }
  }
  for (int c = 0; c < clocks_; ++c) {
    if (!by_clock[c].empty()) x[kFirstClock + c] += weightedMedian(by_clock[c]);
  }
  if (!rates.empty()) x[kClockDrift] += weightedMedian(rates);
  return x;
}

namespace {

// Cauchy cost of residuals around a common offset (a clock) profiled out: the weighted
// median, refined by two reweighted means. values: (residual, 1/variance).
double profiledCost(std::vector<std::pair<double, double>>& values, double c) {
  if (values.size() < 2) return 0.0;  // the offset takes all they say
  double offset = weightedMedian(values);
  for (int it = 0; it < 2; ++it) {
    double sw = 0.0, swr = 0.0;
    for (const auto& [r, w] : values) {
      const double wc = w / (1.0 + (r - offset) * (r - offset) * w / (c * c));
      sw += wc;
      swr += wc * r;
    }
    offset = swr / sw;
  }
  double cost = 0.0;
  for (const auto& [r, w] : values) cost += std::log1p((r - offset) * (r - offset) * w / (c * c));
  return cost;
}

// The speed along the route that the range rates give at tangent t, with the clock drift
// profiled out (weighted least squares), held at zero or more: a vehicle does not travel its
// route backwards, which tells a street passed twice apart by the direction of travel.
double forwardSpeed(const std::vector<RangeMeasurement>& ranges, const RouteCurve::Point& p) {
  double sw = 0, sa = 0, sb = 0, saa = 0, sab = 0;  // rate = a v + d, a = -e't
  for (const auto& r : ranges) {
    if (!r.has_rate) continue;
    const Vec3 los = (r.position - p.ecef).normalized();
    const double w = 1.0 / (r.sigma_rate_mps * r.sigma_rate_mps);
    const double a = -los.dot(p.tangent), b = r.range_rate_mps - los.dot(r.velocity);
    sw += w;
    sa += w * a;
    sb += w * b;
    saa += w * a * a;
    sab += w * a * b;
  }
  const double det = sw * saa - sa * sa;
  if (!(det > 0.0)) return 0.0;
  return std::max(0.0, (sw * sab - sa * sb) / det);
}

}  // namespace

double RangeMeasurements::searchCost(const RouteCurve& curve, double s) const {
  const RouteCurve::Point p = curve.at(s);
  // Called for every cell of the search: the buffers keep their storage between calls.
  thread_local std::vector<std::vector<std::pair<double, double>>> by_clock;
  thread_local std::vector<std::pair<double, double>> rates;
  by_clock.resize(clocks_);
  for (auto& values : by_clock) values.clear();
  rates.clear();
  const double v = forwardSpeed(ranges_, p);
  for (const auto& r : ranges_) {
    Vec3 los;
    const double range = gnss::sagnacRange(r.position, p.ecef, &los);
    const double var = r.sigma_m * r.sigma_m + routeSigma2(los, p);
    by_clock[r.clock].push_back({r.pseudorange_m - range, 1.0 / var});
    if (r.has_rate) {
      rates.push_back({r.range_rate_mps - los.dot(r.velocity - p.tangent * v),
                       1.0 / (r.sigma_rate_mps * r.sigma_rate_mps)});
    }
  }
  double cost = profiledCost(rates, p_.robust_c);
  for (auto& res : by_clock) cost += profiledCost(res, p_.robust_c);
  return cost;
}

}  // namespace ommgps::engine
