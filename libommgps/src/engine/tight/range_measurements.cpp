#include "ommgps/engine/tight/range_measurements.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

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
                              const std::vector<gnss::SppCandidate>& sats,
                              const std::vector<gnss::SppSatellite>& models, double correlation) {
  ranges_.clear();
  steps_.clear();
  step_dt_ = epoch.time - carriers_time_;
  if (!(step_dt_ > 0.0 && step_dt_ <= p_.tdcp_max_gap_s)) carriers_.clear();  // arcs broken
  std::vector<Carrier>& carriers = next_carriers_;  // the last epoch's but one: its storage
  carriers.clear();
  const double mask = model_.options().elevation_mask_deg * kDegToRad;
  for (std::size_t i = 0; i < sats.size(); ++i) {
    const gnss::SppCandidate& c = sats[i];
    const gnss::SppSatellite& u = models[i];
    // A record that gives no finite state is no measurement (nor is one below the mask).
    if (!std::isfinite(u.corrected_pseudorange_m) || !c.sat.position.allFinite() ||
        !(u.azel.elevation >= mask)) {
      continue;
    }
    const auto obs = std::find_if(epoch.sats.begin(), epoch.sats.end(),
                                  [&](const auto& o) { return o.sat == c.sat.sat; });
    RangeMeasurement r;
    r.sat = c.sat.sat;
    r.clock = clock_of_system_[static_cast<unsigned char>(gnss::clockSystem(r.sat.system))];
    if (r.clock < 0) continue;
    r.position = c.sat.position;
    r.pseudorange_m = u.corrected_pseudorange_m;
    r.azel = u.azel;
    const double s = std::max(std::sin(u.azel.elevation), kMinSinElevation);
    double weak = 1.0;  // the C/N0 variance factor
    if (p_.cn0_ref_dbhz > 0.0 && c.snr_dbhz > 0.0 && c.snr_dbhz < p_.cn0_ref_dbhz) {
      weak = std::pow(10.0, (p_.cn0_ref_dbhz - c.snr_dbhz) / 10.0);
    }
    const double factor = weak * correlation;
    const double code_var = p_.pr_sigma_m * p_.pr_sigma_m + std::pow(p_.pr_sigma_el_m / s, 2);
    r.sigma_m = std::sqrt(code_var * factor + c.sat.variance_m2);
    // With the C/N0 factor in the loss's scale too, seed 3's twenty reflections of 25 dB-Hz
    // and 30 m each stayed inliers and drew it 10 m along.
    r.scale_m = std::sqrt(code_var * correlation + c.sat.variance_m2);
    const auto d = doppler(*obs, c.code);
    if (d && std::isfinite(*d) && c.sat.velocity.allFinite()) {
      r.has_rate = true;
      r.velocity = c.sat.velocity;
      r.range_rate_mps =
          -*d * kSpeedOfLight / gnss::carrierHz(c.sat) + kSpeedOfLight * c.sat.clock_drift;
      r.sigma_rate_mps = p_.doppler_sigma_mps * std::sqrt(factor) / s;
    }
    ranges_.push_back(r);
    if (p_.tdcp) addCarrier(*obs, c.code, c, u, weak, carriers);
  }
  carriers_.swap(carriers);
  carriers_time_ = epoch.time;
}

// The carrier of the pseudorange's signal (C1C -> L1C) as L = lambda phi + c dt_sv + I - T,
// kept for the next epoch; and its step since the last, where the arc runs on unbroken.
void RangeMeasurements::addCarrier(const gnss::SatObservation& obs, const std::string& code,
                                   const gnss::SppCandidate& c, const gnss::SppSatellite& u,
                                   double weak, std::vector<Carrier>& now) {
  const std::array<char, 3> phase = {'L', code[1], code[2]};
  const auto l = std::find_if(obs.signals.begin(), obs.signals.end(), [&](const auto& s) {
    return std::equal(phase.begin(), phase.end(), s.code) && s.value != 0.0;
  });
  if (l == obs.signals.end() || !std::isfinite(l->value)) return;
  const double lambda = kSpeedOfLight / gnss::carrierHz(c.sat);
  const RangeMeasurement& r = ranges_.back();
  now.push_back({obs.sat, phase,
                 lambda * l->value + kSpeedOfLight * u.clock_s + u.iono_m - u.tropo_m,
                 c.sat.position, r.has_rate ? r.range_rate_mps : NAN});
  if (l->lli & 1) return;  // lost lock: the ambiguity may have changed
  const auto before = std::find_if(carriers_.begin(), carriers_.end(), [&](const Carrier& k) {
    return k.sat == obs.sat && k.code == phase;
  });
  if (before == carriers_.end()) return;
  const double step = now.back().carrier_m - before->carrier_m;
  // A step the Doppler does not confirm is an unflagged slip, or a reflection whose path
  // changed: in a street canyon both are common, and carrier-smoothed code hides them.
  const double doppler_step = 0.5 * (now.back().rate_mps + before->rate_mps) * step_dt_;
  if (std::fabs(step - doppler_step) > p_.tdcp_doppler_gate_m) return;  // kept without Doppler
  steps_.push_back({static_cast<int>(ranges_.size()) - 1, before->position, step,
                    p_.tdcp_sigma_m * std::sqrt(weak)});
}

double RangeMeasurements::stepSigma(const CarrierStep& c, const Vec3& los,
                                    const RouteCurve::Point& p) const {
  const double along = los.dot(p.tangent);
  const double off = p_.tdcp_path_sigma_mps * step_dt_;
  return std::sqrt(c.sigma_m * c.sigma_m + off * off * std::max(0.0, 1.0 - along * along));
}

double RangeMeasurements::routeSigma2(const Vec3& los, const RouteCurve::Point& p) const {
  const double across = p_.route_sigma_m * los.dot(p.left);
  return across * across;
}

void RangeMeasurements::linearise(const RouteCurve& curve, const Eigen::VectorXd& x,
                                  Linearisation& out) const {
  linearise(curve, x, true, out);
}

void RangeMeasurements::linearise(const RouteCurve& curve, const Eigen::VectorXd& x,
                                  bool range_rows, Linearisation& out) const {
  const int n = static_cast<int>(ranges_.size());
  const int rows = (range_rows ? n + rateCount() : 0) + static_cast<int>(steps_.size());
  out.residual.resize(rows);
  out.sigma.resize(rows);
  out.scale.resize(rows);
  out.H.setZero(rows, x.size());
  out.offset.setZero(rows);
  out.offset_var.setZero(rows);
  out.columns.resize(rows);
  const auto bit = [](int column) { return std::uint32_t{1} << column; };
  const RouteCurve::Point p = curve.at(x[kChainage]);
  const Vec3 v_rx = p.tangent * x[kSpeed];
  // Each range and line of sight at p, which its carrier step's row takes again.
  thread_local std::vector<double> ranges_at;
  thread_local std::vector<Vec3> los_at;
  ranges_at.resize(n);
  los_at.resize(n);
  int k = range_rows ? n : 0;
  for (int j = 0; j < n; ++j) {
    const RangeMeasurement& r = ranges_[j];
    const Vec3& los = los_at[j];
    const double range = ranges_at[j] = gnss::sagnacRange(r.position, p.ecef, &los_at[j]);
    if (!range_rows) continue;
    const int clock = kFirstClock + r.clock;
    const double along = -los.dot(p.tangent);
    out.residual[j] = r.pseudorange_m - (range + x[clock]);
    const double route_var = routeSigma2(los, p);
    out.sigma[j] = std::sqrt(r.sigma_m * r.sigma_m + route_var);
    out.scale[j] = std::sqrt(r.scale_m * r.scale_m + route_var);
    out.offset[j] = -los.dot(p.left);
    out.offset_var[j] = route_var;
    out.H(j, kChainage) = along;
    out.H(j, clock) = 1.0;
    out.columns[j] = bit(kChainage) | bit(clock);
    if (!r.has_rate) continue;
    const double rate =
        los.dot(r.velocity - v_rx) + sagnacRate(r.position, r.velocity, p.ecef, v_rx);
    out.residual[k] = r.range_rate_mps - (rate + x[kClockDrift]);
    out.sigma[k] = out.scale[k] = r.sigma_rate_mps;
    out.H(k, kSpeed) = along;
    out.H(k, kClockDrift) = 1.0;
    out.columns[k] = bit(kSpeed) | bit(kClockDrift);
    ++k;
  }
  if (steps_.empty()) return;
  const int cloned_s = clonedChainageIndex(clocks_), cloned_clock = clonedClockIndex(clocks_);
  const RouteCurve::Point q = curve.at(x[cloned_s]);
  for (const CarrierStep& c : steps_) {
    Vec3 los_before;
    const Vec3& los = los_at[c.range];
    const double now = ranges_at[c.range];
    const double before = gnss::sagnacRange(c.previous_position, q.ecef, &los_before);
    out.residual[k] = c.step_m - (now - before + x[kFirstClock] - x[cloned_clock]);
    out.sigma[k] = out.scale[k] = stepSigma(c, los, p);
    out.H(k, kChainage) = -los.dot(p.tangent);
    out.H(k, cloned_s) = los_before.dot(q.tangent);
    out.H(k, kFirstClock) = 1.0;
    out.H(k, cloned_clock) = -1.0;
    out.offset[k] = los_before.dot(q.left) - los.dot(p.left);
    out.columns[k] = bit(kChainage) | bit(cloned_s) | bit(kFirstClock) | bit(cloned_clock);
    ++k;
  }
}

// The chainage and clock steps (ds, dc) the carrier step rows of m agree on, by a robust fit
// r = a ds + dc whose Cauchy scale shrinks from a metre to the rows' own sigmas: without an
// odometer the prediction may be metres off, beyond the gate of the rows' sigmas, and an arc
// that slipped or changed path is voted out.
Eigen::Vector2d RangeMeasurements::carrierStepStart(const Linearisation& m) const {
  const int ns = static_cast<int>(steps_.size());
  const Eigen::Index first = m.residual.size() - ns;
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  if (ns < 2) return d;
  thread_local std::vector<std::pair<double, double>> offsets;  // its storage kept
  offsets.clear();
  for (int j = 0; j < ns; ++j) offsets.push_back({m.residual[first + j], 1.0});
  d[1] = weightedMedian(offsets);
  constexpr double kWidest_m = 1.0;
  constexpr int kSteps = 12;
  const double c2 = p_.robust_c * p_.robust_c;
  double widen = kWidest_m;
  for (int it = 0; it < kSteps; ++it, widen *= 0.5) {
    // The normal equations of the two unknowns by hand: this loop runs 12 times an epoch.
    double n00 = 0.0, n01 = 0.0, n11 = 0.0, b0 = 0.0, b1 = 0.0;
    for (int j = 0; j < ns; ++j) {
      const double a = m.H(first + j, kChainage), z = m.residual[first + j];
      const double sigma = m.sigma[first + j], r = z - a * d[0] - d[1];
      const double w = 1.0 / (c2 * (sigma * sigma + widen * widen) + r * r);
      n00 += w * a * a;
      n01 += w * a;
      n11 += w;
      b0 += w * a * z;
      b1 += w * z;
    }
    const Eigen::Vector2d next =
        (Eigen::Matrix2d() << n00, n01, n01, n11).finished().ldlt().solve(Eigen::Vector2d(b0, b1));
    if (!next.allFinite()) break;
    d = next;
  }
  return d;
}

Eigen::VectorXd RangeMeasurements::withProfiledClocks(const RouteCurve& curve,
                                                      Eigen::VectorXd x) const {
  // Once an epoch: the buffers keep their storage between calls, one for each size.
  thread_local Linearisation steps, m;
  thread_local std::vector<std::vector<std::pair<double, double>>> by_clock;
  thread_local std::vector<std::pair<double, double>> rates;
  if (steps_.size() >= 2) {
    linearise(curve, x, false, steps);
    const Eigen::Vector2d d = carrierStepStart(steps);
    x[kChainage] += d[0];
    x[kFirstClock] += d[1];
  }
  linearise(curve, x, m);
  by_clock.resize(clocks_);
  for (auto& values : by_clock) values.clear();
  rates.clear();
  const int n = static_cast<int>(ranges_.size());
  int k = n;
  for (int j = 0; j < n; ++j) {
    by_clock[ranges_[j].clock].push_back({m.residual[j], 1.0 / (m.sigma[j] * m.sigma[j])});
    if (ranges_[j].has_rate) {
      rates.push_back({m.residual[k], 1.0 / (m.sigma[k] * m.sigma[k])});
      ++k;
    }
  }
  const double first_clock = x[kFirstClock];
  for (int c = 0; c < clocks_; ++c) {
    if (!by_clock[c].empty()) x[kFirstClock + c] += weightedMedian(by_clock[c]);
  }
  // The cloned clock moves with the first, so the clock step the carriers gave stays.
  x[clonedClockIndex(clocks_)] += x[kFirstClock] - first_clock;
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
// los: each range's unit line of sight.
double forwardSpeed(const std::vector<RangeMeasurement>& ranges, const std::vector<Vec3>& los,
                    const RouteCurve::Point& p) {
  double sw = 0, sa = 0, sb = 0, saa = 0, sab = 0;  // rate = a v + d, a = -e't
  for (std::size_t j = 0; j < ranges.size(); ++j) {
    const RangeMeasurement& r = ranges[j];
    if (!r.has_rate) continue;
    const double w = 1.0 / (r.sigma_rate_mps * r.sigma_rate_mps);
    const double a = -los[j].dot(p.tangent), b = r.range_rate_mps - los[j].dot(r.velocity);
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
  thread_local std::vector<double> range;
  thread_local std::vector<Vec3> los;  // the speed's and the residuals'
  by_clock.resize(clocks_);
  for (auto& values : by_clock) values.clear();
  rates.clear();
  range.resize(ranges_.size());
  los.resize(ranges_.size());
  for (std::size_t j = 0; j < ranges_.size(); ++j) {
    range[j] = gnss::sagnacRange(ranges_[j].position, p.ecef, &los[j]);
  }
  const double v = forwardSpeed(ranges_, los, p);
  for (std::size_t j = 0; j < ranges_.size(); ++j) {
    const RangeMeasurement& r = ranges_[j];
    const double var = r.sigma_m * r.sigma_m + routeSigma2(los[j], p);
    by_clock[r.clock].push_back({r.pseudorange_m - range[j], 1.0 / var});
    if (r.has_rate) {
      rates.push_back({r.range_rate_mps - los[j].dot(r.velocity - p.tangent * v),
                       1.0 / (r.sigma_rate_mps * r.sigma_rate_mps)});
    }
  }
  double cost = profiledCost(rates, p_.robust_c);
  for (auto& res : by_clock) cost += profiledCost(res, p_.robust_c);
  return cost;
}

}  // namespace ommgps::engine
