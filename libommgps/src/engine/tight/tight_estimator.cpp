#include "ommgps/engine/tight/tight_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "ommgps/core/input_error.hpp"
#include "ommgps/engine/tight/block_smoother.hpp"
#include "ommgps/engine/tight/chainage_search.hpp"
#include "ommgps/engine/tight/error_level.hpp"
#include "ommgps/engine/tight/horizontal_bound.hpp"
#include "ommgps/engine/tight/range_measurements.hpp"
#include "ommgps/engine/tight/route_curve.hpp"
#include "ommgps/engine/tight/route_filter.hpp"
#include "ommgps/gnss/spp_solver.hpp"
#include "ommgps/matching/criteria.hpp"

namespace ommgps::engine {
namespace {

// What the smoother carries of each filtered epoch besides its Gaussian.
struct Payload {
  GpsTime time;
  PositionSource source = PositionSource::odometer;
  int nsat_used = -1;
};

// The bound is never tighter than the smoother's own covariance.
double smoothedAlongVariance(const Gaussian& g) {
  return std::max(g.P(kChainage, kChainage), g.B.size() > 0 ? g.B(kChainage, kChainage) : 0.0);
}

// The error level's sources: each satellite its own, the fixes one.
int levelSource(const gnss::SatId& sat) {
  return static_cast<int>(sat.system) << 8 | sat.prn;
}
constexpr int kFixLevelSource = 0;  // no system is 0

// A start far from everything known: the first update's measurements set these.
constexpr double kUnknownClockSigma_m = 1e5;
constexpr double kUnknownDriftSigma_mps = 1e3;
constexpr double kUnknownSpeedSigma_mps = 10.0;
constexpr double kStepSpeedSigma_mps = 1.0;  // the first speed from an odometer step

// The raw fix whose accuracy the trip estimates is the plain single point solution a
// receiver would give, not validated: a fix that fails the chi-square test is exactly one
// whose error the estimator should tell.
gnss::SppOptions receiverFix(gnss::SppOptions o) {
  o.validate = false;
  o.raim_fde = false;
  return o;
}

std::vector<gnss::System> clockSystems(const gnss::SppOptions& o) {
  std::vector<gnss::System> out;
  for (const auto s : o.systems) {
    const auto c = gnss::clockSystem(s);
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

}  // namespace

struct TightEstimator::State {
  State(const TripContext& c, const EngineParameters& p, SmoothedSink s)
      : context(c),
        params(p),
        tp(params.tight),
        spp(measurementOptions(p)),
        curve(c.route, c.frames, c.terrain, p.height.antenna_height_m),
        solver(receiverFix(spp)),
        clocks(c.navigation ? clockSystems(spp) : std::vector<gnss::System>{}),
        filter(static_cast<int>(clocks.size()), tp,
               [this](double from_s, double to_s) { return curve.turn(from_s, to_s); }),
        level(tp.bound_level_window_s, tp.bound_level_lag_s),
        sink(std::move(s)),
        smoother(tp.smoother_lag_s,
                 [this](const Payload& e, const Gaussian& g) { smoothed(e, g); }) {
    if (c.navigation) {
      if (tp.orbit_node_spacing_s > 0.0) {
        orbits.emplace(*c.navigation, spp.satellite, tp.orbit_node_spacing_s);
      }
      model.emplace(spp, *c.navigation, orbits ? &*orbits : nullptr);
      ranges.emplace(clocks, tp, *model);
    }
  }

  TripContext context;
  EngineParameters params;
  const TightParameters& tp;
  gnss::SppOptions spp;  // the systems resolved
  RouteCurve curve;
  gnss::SppSolver solver;
  std::vector<gnss::System> clocks;
  std::optional<gnss::OrbitCache> orbits;
  std::optional<gnss::MeasurementModel> model;
  std::optional<RangeMeasurements> ranges;
  RouteFilter filter;
  ErrorLevel level;  // the code's, for the bound
  bool running = false;
  std::optional<ChainageSearch> search;  // before the start, or while reacquiring
  struct Waiting {
    GpsTime time;
    std::optional<double> odometer_m;  // its reading
    std::optional<double> back_m;      // from the start: the odometer's distance back to it
  };
  // The epochs before the start, walked back from its smoothed state once the smoother has
  // it, and delivered before it.
  std::vector<Waiting> waiting;
  SmoothedSink sink;
  BlockSmoother<Payload> smoother;
  std::optional<GpsTime> prev_time, prev_gnss_time;
  std::optional<double> prev_odometer;
  bool prev_observed = false;  // the last epoch had observations: the clones take its state
  int inconsistent = 0;        // GNSS epochs in a row with fewer than 2 agreeing pseudoranges
  std::optional<GpsTime> first_outvoted;  // the first of the fixes voted out in a row
  int outvoted_fixes = 0;

  EpochSolution push(const EpochInput& in);

 private:
  // One epoch's measurements, whichever kind.
  struct Measured {
    bool ranges = false;                // RINEX: ranges has this epoch's measurements
    std::optional<geo::Snap> fix_snap;  // --fixes: the fix on the route, within the gate
  };

  bool rawFromObservations(const EpochInput& in, const std::vector<gnss::SppCandidate>& sats,
                           const gnss::SppAiding& aid, EpochSolution& out);
  bool measureRanges(const EpochInput& in, double correlation, EpochSolution& out);
  void rawFromFix(const gnss::PositionFix& fix, EpochSolution& out) const;
  void finishRaw(RawFix raw, EpochSolution& out) const;
  Measured measure(const EpochInput& in, double correlation, EpochSolution& out);
  void searchStep(const Measured& m, std::optional<double> dd, double dt, double correlation);
  void start(const ChainageSearch::Peak& peak, std::optional<double> dd, double dt);
  // link: this epoch's prediction, as the smoother will join it (a clock jump restarts its
  // clocks too).
  int update(const Measured& m, double correlation, double error_factor, PredictionLink& link,
             EpochSolution& out);
  bool clockJumped(const Eigen::VectorXd& profiled) const;
  void watchConsistency(const UpdateResult& r);
  bool outvoted(bool used, const GpsTime& t);
  void moveTo(double s, double var);
  void reacquire(std::optional<double> dd, double dt, const Measured& m, double correlation);
  void describe(EpochSolution& out, int nsat_used) const;
  // along_var: the chainage variance the bound reads (m^2).
  EstimateState estimateOf(const Gaussian& g, double along_var, int nsat_used) const;
  double boundAlongVariance() const;
  geo::RoutePosition positionAt(double s3) const {
    return context.route.atChainage3d(std::clamp(s3, 0.0, curve.length()));
  }
  void smoothed(const Payload& e, const Gaussian& g);
  void walkBackWaiting(const GpsTime& start, const Gaussian& g);
  // Without an odometer the prediction's sigma_along_m grows without bound while nothing
  // measures it (a vehicle off its route, a long gap): beyond the reacquisition window the
  // position is lost, and the estimator starts again as at the trip's start.
  bool lost() const { return boundAlongVariance() > tp.reacquire_window_m * tp.reacquire_window_m; }
  void stop();
  // The bound's measurement variance over the model's (RouteFilter::update's error_factor).
  double boundErrorFactor(double dt_gnss, double correlation) const;
  // An epoch before the start, held for the walk back from it.
  void holdBeforeStart(const EpochInput& in, const EpochSolution& out, const Measured& m);
  void smooth(const GpsTime& t, bool started_now, const PredictionLink& link,
              const Payload& payload);
};

void TightEstimator::State::finishRaw(RawFix raw, EpochSolution& out) const {
  raw.centreline_distance_m = context.centreline.snap(raw.en).distance;
  raw.within_gate = matching::withinGate(params.criteria, raw.centreline_distance_m);
  out.raw = std::move(raw);
}

// The raw fix whose accuracy the trip estimates: single point positioning of the epoch, at
// the current estimate as a priori (aid), without the height row.
bool TightEstimator::State::rawFromObservations(const EpochInput& in,
                                                const std::vector<gnss::SppCandidate>& sats,
                                                const gnss::SppAiding& aid, EpochSolution& out) {
  const auto fix = solver.solve(in.time, sats, *context.navigation, &aid);
  if (!fix.ok()) {
    out.no_raw_reason = std::string(gnss::toString(fix.status)) + ": " + fix.reason;
    return false;
  }
  RawFix raw;
  raw.ecef = fix.position;
  raw.nsat = fix.nsat;
  raw.pdop = fix.dop.pdop;
  raw.hdop = fix.dop.hdop;
  for (const auto& s : fix.satellites) raw.satellites.push_back(s.sat);
  try {
    const geo::GridPoint grid = context.frames.fromEcef(raw.ecef);
    raw.en = grid.en;
    raw.h_ellipsoidal = grid.h_ellipsoidal;
  } catch (const std::domain_error& e) {
    out.no_raw_reason = std::string("not on the route's grid: ") + e.what();
    return false;
  }
  finishRaw(raw, out);
  return true;
}

// The raw fix and the ranges, their models evaluated where the vehicle is thought to be: the
// prediction, which is also the raw fix's a priori (so one evaluation serves both), else the
// raw fix, else the middle of the route (the search's first epochs). True: ranges were built.
bool TightEstimator::State::measureRanges(const EpochInput& in, double correlation,
                                          EpochSolution& out) {
  if (!model) throw InputError("engine", "observations were given but no navigation data");
  const gnss::ObservationEpoch& epoch = *in.observations;
  const auto sats = model->candidates(epoch);
  gnss::SppAiding aid;
  std::vector<gnss::SppSatellite> models;
  if (running) {
    aid.apriori_ecef = curve.at(filter.state().x[kChainage]).ecef;
    models = model->evaluateAll(sats, epoch.time, aid.apriori_ecef);
    // The raw fix is solved at the epoch's time, which an odometer reading it was merged
    // with may have moved off the observations' own: then these are not its models.
    if (in.time == epoch.time) {
      aid.apriori_models = &models;
      aid.apriori_models_radius_m = tp.raw_fix_model_radius_m;
    }
  }
  const bool raw = rawFromObservations(in, sats, aid, out);
  if (!running) {
    const Vec3 reference = raw ? out.raw->ecef : curve.at(0.5 * curve.length()).ecef;
    models = model->evaluateAll(sats, epoch.time, reference);
  }
  ranges->build(epoch, sats, models, correlation);
  return !ranges->ranges().empty();
}

void TightEstimator::State::rawFromFix(const gnss::PositionFix& fix, EpochSolution& out) const {
  RawFix raw;
  try {
    raw.en = context.frames.toGrid({fix.lat, fix.lon, 0.0});
    raw.ecef = context.frames.toEcef(raw.en, fix.height.value_or(0.0));
  } catch (const std::domain_error& e) {  // a wild fix, far from the route
    out.no_raw_reason = std::string("not on the route's grid: ") + e.what();
    return;
  }
  raw.h_ellipsoidal = fix.height.value_or(NAN);
  raw.nsat = fix.nsat;
  raw.pdop = fix.pdop;
  raw.hdop = fix.hdop;
  finishRaw(raw, out);
}

TightEstimator::State::Measured TightEstimator::State::measure(const EpochInput& in,
                                                               double correlation,
                                                               EpochSolution& out) {
  Measured m;
  if (in.observations) {
    m.ranges = measureRanges(in, correlation, out);
  } else if (in.fix) {
    rawFromFix(*in.fix, out);
    if (!out.raw) return m;
    geo::ChainageWindow window;
    if (running) {
      const auto& g = filter.state();
      const double half = 5.0 * std::sqrt(g.P(kChainage, kChainage)) + 50.0;
      const double s2 = positionAt(g.x[kChainage]).s2;
      window = {s2 - half, s2 + half};
    }
    const geo::Snap snap = context.route.snap(out.raw->en, window);
    if (matching::withinGate(params.criteria, snap.distance)) m.fix_snap = snap;
  } else {
    out.no_raw_reason = "no GPS data at this epoch";
  }
  return m;
}

// Before the start: the search over the route moves with the vehicle and takes the epoch's
// cost; once one mode dominates, the filter starts there.
void TightEstimator::State::searchStep(const Measured& m, std::optional<double> dd, double dt,
                                       double correlation) {
  if (m.fix_snap) {  // a fix is on the route already: no search needed
    start({1.0, m.fix_snap->at.s3, tp.fix_sigma_m}, dd, dt);
    return;
  }
  if (!m.ranges && !search) return;  // nothing known yet: the search would start flat
  if (!search) {
    search.emplace(0.0, curve.length(), tp.init_grid_m);
  } else if (dd) {
    search->move(*dd, tp.odo_sigma_m + tp.scale_init_sigma * std::fabs(*dd));
  } else {
    search->move(0.0, tp.init_speed_max_mps * dt);
  }
  if (!m.ranges) return;
  search->observe([&](double s) { return ranges->searchCost(curve, s) / correlation; });
  const ChainageSearch::Peak peak = search->peak(search->mode(), tp.init_peak_window_m);
  if (peak.mass >= tp.init_peak_mass || search->observations() >= tp.init_max_epochs) {
    start(peak, dd, dt);
  }
}

void TightEstimator::State::start(const ChainageSearch::Peak& peak, std::optional<double> dd,
                                  double dt) {
  Gaussian g;
  const int n = filter.dimension();
  g.x = Eigen::VectorXd::Zero(n);
  g.P = Eigen::MatrixXd::Zero(n, n);
  g.x[kChainage] = peak.mean;
  g.P(kChainage, kChainage) = std::max(peak.sigma * peak.sigma, tp.init_grid_m * tp.init_grid_m);
  const bool step = dd && dt > 0.0;
  g.x[kSpeed] = step ? *dd / dt : 0.0;
  g.P(kSpeed, kSpeed) = std::pow(step ? kStepSpeedSigma_mps : kUnknownSpeedSigma_mps, 2);
  g.x[kScale] = 1.0;
  g.P(kScale, kScale) = tp.scale_init_sigma * tp.scale_init_sigma;
  if (filter.hasClocks()) {
    g.P(kClockDrift, kClockDrift) = kUnknownDriftSigma_mps * kUnknownDriftSigma_mps;
    for (int c = kFirstClock; c < n; ++c) g.P(c, c) = kUnknownClockSigma_m * kUnknownClockSigma_m;
  }
  filter.reset(g);
  if (ranges) ranges->dropCarrierSteps();  // the clones are not yet the previous epoch's
  running = true;
  search.reset();
  inconsistent = 0;
}

// The robust update; returns the satellites (or fix) used.
int TightEstimator::State::update(const Measured& m, double correlation, double error_factor,
                                  PredictionLink& link, EpochSolution& out) {
  if (m.fix_snap) {
    const double s_meas = m.fix_snap->at.s3, sigma = tp.fix_sigma_m * std::sqrt(correlation);
    // The iterations start at the fix, so that it is judged by its residual from the
    // posterior: a filter that ran on alone (the fixes lost for a while, a stop at constant
    // speed) takes them back as its sigma grows, where a residual from the prediction beyond
    // the gate would vote every later fix out. Where the prediction is sure, the posterior
    // stays near it and a wild fix is voted down as before.
    Eigen::VectorXd at_fix = filter.state().x;
    at_fix[kChainage] = s_meas;
    const auto r = filter.update(
        [&](const Eigen::VectorXd& x, Linearisation& l) {
          l.residual = Eigen::VectorXd::Constant(1, s_meas - x[kChainage]);
          l.H = Eigen::MatrixXd::Zero(1, x.size());
          l.H(0, kChainage) = 1.0;
          l.sigma = Eigen::VectorXd::Constant(1, sigma);
        },
        at_fix, error_factor);
    level.nextEpoch(out.time);
    level.add(kFixLevelSource, r.residual[0], sigma, r.weight[0], r.leverage[0]);
    if (outvoted(r.used[0], out.time)) moveTo(s_meas, sigma * sigma);
    return r.used[0] ? 1 : 0;
  }
  if (!m.ranges) return 0;
  const auto start_x = ranges->withProfiledClocks(curve, filter.state().x);
  if (clockJumped(start_x)) filter.releaseClocks(kUnknownClockSigma_m, link);
  const UpdateResult r = filter.update(
      [&](const Eigen::VectorXd& x, Linearisation& l) { ranges->linearise(curve, x, l); }, start_x,
      error_factor);
  int used = 0;
  const auto& rs = ranges->ranges();
  out.satellites.reserve(rs.size());
  level.nextEpoch(out.time);
  for (std::size_t j = 0; j < rs.size(); ++j) {  // the pseudoranges are the first rows
    const auto row = static_cast<Eigen::Index>(j);
    SatelliteResidual s;
    s.sat = rs[j].sat;
    s.elevation_deg = rs[j].azel.elevation / kDegToRad;
    s.azimuth_deg = rs[j].azel.azimuth / kDegToRad;
    s.residual_m = r.residual[row];
    s.weight = r.weight[row];
    s.used = r.used[j];
    used += s.used;
    out.satellites.push_back(s);
    level.add(levelSource(s.sat), s.residual_m, r.sigma[row], s.weight, r.leverage[row]);
  }
  watchConsistency(r);
  return used;
}

// A receiver clock jump: a profiled clock far from its prediction, in metres and sigmas.
bool TightEstimator::State::clockJumped(const Eigen::VectorXd& profiled) const {
  const Gaussian& g = filter.state();
  for (int c = kFirstClock; c < kFirstClock + filter.clocks(); ++c) {
    const double jump = std::fabs(profiled[c] - g.x[c]);
    if (jump > tp.clock_jump_m && jump > tp.gate_sigmas * std::sqrt(g.P(c, c))) return true;
  }
  return false;
}

// Lost: for reacquire_after_epochs GNSS epochs in a row, fewer than two of four or more
// pseudoranges agree with the state within the loss's scale.
void TightEstimator::State::watchConsistency(const UpdateResult& r) {
  const int n = static_cast<int>(ranges->ranges().size());
  const int agreeing = static_cast<int>((r.weight.head(n).array() >= 0.5).count());
  inconsistent = n >= 4 && agreeing < 2 ? inconsistent + 1 : 0;
  if (inconsistent >= tp.reacquire_after_epochs && !search) {
    const double s = filter.state().x[kChainage];
    search.emplace(std::max(0.0, s - tp.reacquire_window_m),
                   std::min(curve.length(), s + tp.reacquire_window_m), tp.init_grid_m);
  }
}

// While reacquiring, the search runs beside the filter; where it settles far from the
// filter's chainage, the filter restarts there (a new smoother chain).
void TightEstimator::State::reacquire(std::optional<double> dd, double dt, const Measured& m,
                                      double correlation) {
  if (!search || !m.ranges) return;
  if (search->observations() > 0) {
    search->move(dd ? *dd * filter.state().x[kScale] : filter.state().x[kSpeed] * dt,
                 tp.odo_sigma_m + tp.scale_init_sigma * std::fabs(dd.value_or(0.0)));
  }
  search->observe([&](double s) { return ranges->searchCost(curve, s) / correlation; });
  const ChainageSearch::Peak peak = search->peak(search->mode(), tp.init_peak_window_m);
  if (peak.mass < tp.init_peak_mass && search->observations() < tp.init_max_epochs) return;
  const Gaussian& g = filter.state();
  const double far = 3.0 * std::sqrt(g.P(kChainage, kChainage)) + tp.init_peak_window_m;
  if (std::fabs(peak.mean - g.x[kChainage]) > far) {
    moveTo(peak.mean, std::max(peak.sigma * peak.sigma, 1.0));
  }
  search.reset();
  inconsistent = 0;
}

// Lost, with fixes: they have been voted out, at least three of them, for longer than their
// errors last (fix_correlation_s), so they are independent witnesses against the state.
bool TightEstimator::State::outvoted(bool used, const GpsTime& t) {
  if (used) {
    first_outvoted.reset();
    outvoted_fixes = 0;
    return false;
  }
  if (!first_outvoted) first_outvoted = t;
  return ++outvoted_fixes >= 3 && t - *first_outvoted > tp.fix_correlation_s;
}

// The filter restarted at chainage s of variance var, its other elements kept: a new
// smoother chain, and no carrier step across the move.
void TightEstimator::State::moveTo(double s, double var) {
  Gaussian moved = filter.state();
  moved.x[kChainage] = s;
  restartElement(moved, kChainage, var);
  filter.reset(moved);
  if (ranges) ranges->dropCarrierSteps();
  smoother.flush();
  first_outvoted.reset();
  outvoted_fixes = 0;
}

void TightEstimator::State::stop() {
  smoother.flush();
  running = false;
  search.reset();
  inconsistent = 0;
}

double TightEstimator::State::boundAlongVariance() const {
  return filter.state().B(kChainage, kChainage);
}

EstimateState TightEstimator::State::estimateOf(const Gaussian& g, double along_var,
                                                int nsat_used) const {
  EstimateState e;
  e.sigma_along_m = std::sqrt(along_var);
  // Across, the error is the route line's own offset; along, B holds what that offset does
  // at the bends (ALGORITHMS.md 12).
  e.bound95_m = horizontalBound95(e.sigma_along_m, tp.route_sigma_m);
  e.speed_mps = g.x[kSpeed];
  e.odo_scale = g.x[kScale];
  if (filter.hasClocks()) e.clock_bias_m = g.x[kFirstClock];
  e.nsat_used = nsat_used;
  return e;
}

void TightEstimator::State::describe(EpochSolution& out, int nsat_used) const {
  const Gaussian& g = filter.state();
  const double s = g.x[kChainage];
  out.position = positionAt(s);
  out.end_of_route = s < 0.0 || s > curve.length();
  const double h = curve.groundHeight(*out.position);
  if (std::isfinite(h)) out.height_m = h;
  out.estimate = estimateOf(g, boundAlongVariance(), nsat_used);
}

void TightEstimator::State::smoothed(const Payload& e, const Gaussian& g) {
  if (!sink) return;
  if (!waiting.empty()) walkBackWaiting(e.time, g);
  sink({e.time, positionAt(g.x[kChainage]), e.source,
        estimateOf(g, smoothedAlongVariance(g), e.nsat_used)});
}

// The epochs before the start, placed by walking back from its smoothed state g, as a linear
// function of it: s - scale x the odometer's distance where both have a reading, else
// s - speed x dt with the acceleration's noise over dt.
void TightEstimator::State::walkBackWaiting(const GpsTime& start, const Gaussian& g) {
  const double q = tp.accel_sigma_mps2 * tp.accel_sigma_mps2;
  for (const auto& w : waiting) {
    const double dt = start - w.time;
    StateVector J = StateVector::Unit(g.x.size(), kChainage);
    if (w.back_m) {
      J[kScale] = -*w.back_m;
    } else {
      J[kSpeed] = -dt;
    }
    const double noise = w.back_m ? 0.0 : q * dt * dt * dt / 3.0;
    Gaussian at = g;
    at.x[kChainage] = J.dot(g.x);
    at.P(kChainage, kChainage) = J.dot(g.P * J) + noise;
    if (at.B.size() > 0) at.B(kChainage, kChainage) = J.dot(g.B * J) + noise;
    sink({w.time, positionAt(at.x[kChainage]), PositionSource::odometer,
          estimateOf(at, smoothedAlongVariance(at), 0)});
  }
  waiting.clear();
}

// The code's measured long-run level, and at least bound_correlation_s over the epoch
// spacing.
double TightEstimator::State::boundErrorFactor(double dt_gnss, double correlation) const {
  return std::max(std::max(1.0, tp.bound_correlation_s / dt_gnss) / correlation,
                  tp.bound_level_scale * level.level());
}

void TightEstimator::State::holdBeforeStart(const EpochInput& in, const EpochSolution& out,
                                            const Measured& m) {
  // A fix beyond the gate: the vehicle was off the route (a layover, a deadhead), so the
  // walk back from the start must not reach this epoch or any before it.
  if (in.fix && out.raw && !m.fix_snap) {
    waiting.clear();
  } else {
    waiting.push_back({in.time, in.odometer_m, std::nullopt});
  }
}

void TightEstimator::State::smooth(const GpsTime& t, bool started_now, const PredictionLink& link,
                                   const Payload& payload) {
  if (started_now || link.F.size() == 0) {
    smoother.start(t, filter.state(), payload);
  } else {
    smoother.add(t, filter.state(), link.predicted, link.F, payload);
  }
}

EpochSolution TightEstimator::State::push(const EpochInput& in) {
  checkEpochInput(in);
  if (prev_time && in.time <= *prev_time) {
    throw InputError("epoch " + in.time.iso(),
                     "epochs must come in increasing time; the previous was " + prev_time->iso());
  }
  EpochSolution out;
  out.time = in.time;
  out.estimator = EstimatorKind::tight;
  const double dt = prev_time ? in.time - *prev_time : 0.0;
  std::optional<double> dd;
  if (prev_odometer && in.odometer_m) dd = *in.odometer_m - *prev_odometer;
  out.dd_m = dd;

  PredictionLink link;
  if (running) {
    link.F = filter.predict(dt, dd, prev_observed);
    link.predicted = filter.state();
    if (!dd && lost()) stop();
  }
  const bool gnss_epoch = in.observations || in.fix;
  const double dt_gnss = gnss_epoch && prev_gnss_time ? in.time - *prev_gnss_time : 1.0;
  const double correlation =
      std::max(1.0, (in.fix ? tp.fix_correlation_s : tp.pr_correlation_s) / dt_gnss);
  const Measured m = measure(in, correlation, out);
  const bool was_running = running;
  if (!running) searchStep(m, dd, dt, correlation);

  prev_time = in.time;
  prev_observed = in.observations != nullptr;
  if (gnss_epoch) prev_gnss_time = in.time;
  prev_odometer = in.odometer_m;
  if (!running) {
    holdBeforeStart(in, out, m);
    return out;
  }
  if (was_running) reacquire(dd, dt, m, correlation);
  const int used = update(m, correlation, boundErrorFactor(dt_gnss, correlation), link, out);
  if (!was_running) {  // the start: how far back each epoch before it is by the odometer
    if (!sink) waiting.clear();
    for (auto& w : waiting) {
      if (w.odometer_m && in.odometer_m) w.back_m = *in.odometer_m - *w.odometer_m;
    }
  }
  out.source = used > 0 ? PositionSource::gps : PositionSource::odometer;
  describe(out, used);
  if (sink) smooth(in.time, !was_running, link, {in.time, out.source, used});
  return out;
}

TightEstimator::TightEstimator(const TripContext& context, const EngineParameters& params,
                               SmoothedSink smoothed)
    : state_(std::make_unique<State>(context, params, std::move(smoothed))) {}
TightEstimator::~TightEstimator() = default;

EpochSolution TightEstimator::push(const EpochInput& input) {
  return state_->push(input);
}

void TightEstimator::finish() {
  state_->smoother.flush();
}

}  // namespace ommgps::engine
