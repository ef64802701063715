#include "ommgps/engine/paper/ommgps_engine.hpp"

#include <cmath>
#include <stdexcept>

#include "ommgps/core/input_error.hpp"
#include "ommgps/gnss/spp_correction.hpp"
#include "ommgps/gnss/spp_solver.hpp"
#include "ommgps/matching/cdop_window.hpp"
#include "ommgps/matching/long_track.hpp"
#include "ommgps/matching/virtual_dgps.hpp"

namespace ommgps::engine {

std::string_view sourceName(PositionSource s) {
  switch (s) {
    case PositionSource::gps:
      return "gps";
    case PositionSource::odometer:
      return "odometer";
    case PositionSource::none:
      return "none";
  }
  return "none";
}

namespace {

// What the next epoch needs of this one (ALGORITHMS.md 2.3).
struct PreviousEpoch {
  GpsTime time;
  std::optional<matching::MatchedFix> fix;  // Raw and Ref, where there was a Raw in the gate
  std::optional<geo::RoutePosition> ref;    // step 5a
  std::optional<geo::RoutePosition> ref_adjusted;
  std::optional<geo::RoutePosition> out;
  std::optional<Vec2> raw_en;
  std::optional<Vec3> raw_ecef;
  std::optional<double> raw_ground_height;  // DTM at Raw, for raw_3d calibration distances
  std::optional<double> odometer_m;
  bool accepted = false;
};

// The last accepted epoch: where the next calibration sample starts (ALGORITHMS.md 4.6).
struct AcceptedEpoch {
  GpsTime time;
  geo::RoutePosition ref;  // step 5a
  Vec2 raw_en;
  std::optional<double> raw_ground_height;
  double odometer_m;
};

// An epoch's satellites, computed once for Raw and Cor, and the Raw solve.
struct GnssEpoch {
  std::vector<gnss::SppCandidate> satellites;
  std::optional<gnss::SppSolution> raw;
};

// Where the vehicle should be now, and the chainage window a snap may use (ALGORITHMS.md 1.3).
struct Prediction {
  geo::ChainageWindow window;    // the whole route when nothing is known yet
  std::optional<double> s_pred;  // m, 2D chainage
};

}  // namespace

struct OmmgpsEngine::State {
  State(const TripContext& c, const EngineParameters& p)
      : context(c),
        params(p),
        solver(p.spp),
        cdop(p.cdop),
        vdgps(p.vdgps),
        calibration(p.calibration),
        factor(p.calibration.c_init) {}

  TripContext context;
  EngineParameters params;
  gnss::SppSolver solver;
  matching::CdopWindow cdop;
  matching::VirtualDgps vdgps;
  odometer::OdometerCalibration calibration;
  double factor;       // the factor of the last odometer walk, for the snap-window prediction
  int far_epochs = 0;  // consecutive Raws in the gate but beyond it from the window's Ref
  bool lost = false;   // the prediction is not trusted: snap on the whole route
  double unaccepted_m = 0.0;  // odometer distance since the last accepted epoch
  std::optional<PreviousEpoch> prev;
  std::optional<AcceptedEpoch> last_accepted;  // with an odometer reading

  EpochSolution push(const EpochInput& in);

 private:
  std::optional<double> groundHeight(const Vec2& en) const;
  std::optional<geo::RoutePosition> anchor() const;
  std::optional<gnss::SppAiding> aiding(const std::optional<double>& dd) const;
  bool solveRaw(const EpochInput& in, const gnss::SppAiding* aid, EpochSolution& out,
                GnssEpoch& observed) const;
  void correct(const EpochInput& in, const GnssEpoch& observed, const gnss::SppAiding* aid,
               EpochSolution& out) const;
  Prediction predict(const std::optional<double>& dd) const;
  std::optional<double> odometerStep(const std::optional<double>& dd) const;
  void matchAndTest(EpochSolution& out, const Prediction& prediction);
  std::optional<odometer::CalibrationSample> calibrationSample(
      const EpochSolution& out, const std::optional<double>& odometer_m) const;
  void position(EpochSolution& out, const std::optional<double>& odometer_m);
  void remember(const EpochSolution& out, const EpochInput& in);
  Geodetic antennaAt(const Vec2& en, double ground) const;  // WGS84, ground: DTM height H
  Vec3 antennaEcef(const geo::RoutePosition& p) const;
  Vec3 fixEcef(const gnss::PositionFix& f) const;
};

std::optional<double> OmmgpsEngine::State::groundHeight(const Vec2& en) const {
  if (context.terrain) return context.terrain->height(en);
  return context.route.heightAt(context.route.snap(en).at);
}

Geodetic OmmgpsEngine::State::antennaAt(const Vec2& en, double ground) const {
  return context.frames.geodeticAtOrthometric(en, ground + params.height.antenna_height_m);
}

Vec3 OmmgpsEngine::State::antennaEcef(const geo::RoutePosition& p) const {
  return geodeticToEcef(antennaAt(p.point, groundHeight(p.point).value_or(0.0)));
}

// The previous Ref' if that epoch was accepted, else the previous Out (ALGORITHMS.md 2.4
// steps 1 and 6, 4.7).
std::optional<geo::RoutePosition> OmmgpsEngine::State::anchor() const {
  if (!prev) return std::nullopt;
  if (params.odo_anchor == OdoAnchor::prev_ref_if_accepted && prev->accepted &&
      prev->ref_adjusted) {
    return prev->ref_adjusted;
  }
  return prev->out;
}

std::optional<gnss::SppAiding> OmmgpsEngine::State::aiding(const std::optional<double>& dd) const {
  if (!prev) return std::nullopt;
  std::optional<geo::RoutePosition> point =
      prev->accepted && prev->ref_adjusted ? prev->ref_adjusted : prev->out;
  if (point && params.height.aid_point == HeightAidPoint::predicted && dd) {
    point = context.route.walk(*point, factor * *dd).at;
  }
  gnss::SppAiding aid;
  aid.sigma_h_m = params.height.sigma_h_m;
  if (!point) {
    if (!prev->raw_ecef) return std::nullopt;
    aid.apriori_ecef = *prev->raw_ecef;  // start-up: no route position yet, no height row
    return aid;
  }
  const auto ground = groundHeight(point->point);
  const Geodetic antenna = antennaAt(point->point, ground.value_or(0.0));
  aid.apriori_ecef = geodeticToEcef(antenna);
  if (params.height.enable && ground) aid.height_m = antenna.h;
  return aid;
}

// A given fix in ECEF: at its own height, else at the antenna above the DTM.
Vec3 OmmgpsEngine::State::fixEcef(const gnss::PositionFix& f) const {
  const Vec2 en = context.frames.toGrid({f.lat, f.lon, 0.0});
  return f.height ? context.frames.toEcef(en, *f.height)
                  : geodeticToEcef(antennaAt(en, groundHeight(en).value_or(0.0)));
}

// Step 2: Raw from the observations (observed receives the satellites and the solve), or
// the given fix; then the 100 m gate. True when there is a Raw within the gate.
bool OmmgpsEngine::State::solveRaw(const EpochInput& in, const gnss::SppAiding* aid,
                                   EpochSolution& out, GnssEpoch& observed) const {
  RawFix raw;
  if (in.observations) {
    if (!context.navigation) {
      throw InputError("engine", "observations were given but no navigation data");
    }
    observed.satellites = solver.candidates(*in.observations, *context.navigation);
    auto& spp = observed.raw;
    spp = solver.solve(in.time, observed.satellites, *context.navigation, aid);
    if (!spp->ok()) {
      out.no_raw_reason = std::string(gnss::toString(spp->status)) + ": " + spp->reason;
      return false;
    }
    raw.ecef = spp->position;
    raw.nsat = spp->nsat;
    raw.pdop = spp->dop.pdop;
    raw.hdop = spp->dop.hdop;
    raw.height_aided = spp->height_aided;
    for (const auto& s : spp->satellites) raw.satellites.push_back(s.sat);
  } else if (in.fix) {
    raw.nsat = in.fix->nsat;
    raw.pdop = in.fix->pdop;
    raw.hdop = in.fix->hdop;
  } else {
    out.no_raw_reason = "no GPS data at this epoch";
    return false;
  }
  try {
    if (!in.observations) raw.ecef = fixEcef(*in.fix);
    const geo::GridPoint grid = context.frames.fromEcef(raw.ecef);
    raw.en = grid.en;
    raw.h_ellipsoidal = grid.h_ellipsoidal;
  } catch (const std::domain_error& e) {  // a wild fix or solution, far from the route
    out.no_raw_reason = std::string("not on the route's grid: ") + e.what();
    return false;
  }
  raw.centreline_distance_m = context.centreline.snap(raw.en).distance;
  raw.within_gate = matching::withinGate(params.criteria, raw.centreline_distance_m);
  out.raw = raw;
  if (!raw.within_gate) {
    out.no_raw_reason = "outside the gate: " + std::to_string(raw.centreline_distance_m) +
                        " m from the centre-line";
    return false;
  }
  return true;
}

// Step 4: Cor = Raw with the previous epoch's virtual-DGPS corrections. For given fixes the
// correction can only be in the position domain: the previous Ref' - Raw offset [R].
void OmmgpsEngine::State::correct(const EpochInput& in, const GnssEpoch& observed,
                                  const gnss::SppAiding* aid, EpochSolution& out) const {
  out.cor = out.raw->en;
  if (in.observations) {
    const auto* prc = vdgps.usableAt(in.time);
    if (!prc || vdgps.commonSatellites(*observed.raw) < params.vdgps.min_satellites) return;
    // Every Raw satellite corrected: the position-domain shortcut; else re-solve on the
    // common set (ALGORITHMS.md 2.6).
    std::optional<Vec3> cor = gnss::correctedPosition(*observed.raw, *prc);
    if (!cor) {
      gnss::SppAiding at_raw = aid ? *aid : gnss::SppAiding{};
      at_raw.apriori_ecef = observed.raw->position;
      const auto s = solver.solve(in.time, observed.satellites, *context.navigation, &at_raw, prc);
      if (!s.ok()) return;
      cor = s.position;
    }
    out.cor = context.frames.fromEcef(*cor).en;
    out.cor_corrected = true;
  } else if (params.vdgps.enable && prev && prev->accepted && prev->raw_en && prev->ref_adjusted &&
             in.time - prev->time <= params.vdgps.max_age_s) {
    out.cor = out.raw->en + (prev->ref_adjusted->point - *prev->raw_en);
    out.cor_corrected = true;
  }
}

// s_pred = chainage of the previous Out + C dd (ALGORITHMS.md 1.3 step 1).
Prediction OmmgpsEngine::State::predict(const std::optional<double>& dd) const {
  if (!prev || !prev->out || lost) return {};
  const double s_pred = prev->out->s2 + factor * dd.value_or(0.0);
  return {params.route.windowAround(s_pred), s_pred};
}

// The Ref step criterion 6 expects, C dd; within odometer_step_memory_m of driving after an
// acceptance, plus how far the previous Ref lies from the odometer position (the anchor),
// so a jump held for several epochs stays rejected, not only its first epoch.
std::optional<double> OmmgpsEngine::State::odometerStep(const std::optional<double>& dd) const {
  if (!dd) return std::nullopt;
  const double step = factor * *dd;
  const auto from = anchor();
  if (!from || !prev || !prev->ref || unaccepted_m > params.odometer_step_memory_m) return step;
  return step + (from->s3 - prev->ref->s3);
}

// Steps 5a, 7 and 5b: Ref, the CDOP fit of the window of Raw offsets, the criteria.
void OmmgpsEngine::State::matchAndTest(EpochSolution& out, const Prediction& prediction) {
  const auto& [window, s_pred] = prediction;
  out.ref = context.route.snap(*out.cor, window, s_pred);
  // Fixes near the route but far from the window's part of it: the position may be lost.
  // Once lost, snaps use the whole route until an epoch is accepted again.
  far_epochs = out.ref->distance > params.criteria.gate_dist_m ? far_epochs + 1 : 0;
  lost = lost || far_epochs >= params.reacquire_after_epochs;
  const geo::Snap raw_foot = context.route.snap(out.raw->en, window, s_pred);
  cdop.push({out.time, raw_foot.normal, raw_foot.cross_track, 1.0});
  const matching::CdopResult fit = cdop.solve();
  out.cdop = fit.cdop;
  out.cdop_sigma0 = fit.sigma0;
  out.cdop_bias = fit.bias;
  // Criterion 4 measures Raw to the part of the centre-line it is matched to (the window),
  // so a fix near another leg of the route does not pass for this one.
  const double matched_distance = context.centreline.snap(out.raw->en, window, s_pred).distance;
  const matching::MatchedFix fix{out.raw->en, out.ref->at.point, matched_distance,
                                 out.raw->satellites, odometerStep(out.dd_m)};
  out.criteria =
      matching::evaluateCriteria(params.criteria, fix, prev ? prev->fix : std::nullopt, fit);
  out.accepted = out.criteria.accepted;
  out.reject = out.criteria.reason;
  if (out.accepted) lost = false, far_epochs = 0;
  out.ref_adjusted = out.ref->at;
  if (out.accepted) {
    const auto lt = matching::longTrackCorrection(context.route, out.raw->en, fit.bias, fit.cdop,
                                                  out.criteria.cdop_residual.pass, out.ref->at,
                                                  window, params.longtrack);
    out.ref_adjusted = lt.position;
    out.longtrack_shift_m = lt.shift_m;
  }
}

// Step 3's sample: from the last accepted epoch to this accepted one, both with odometer
// readings, at most one epoch apart plus calib_allow_gap_s (ALGORITHMS.md 4.6).
std::optional<odometer::CalibrationSample> OmmgpsEngine::State::calibrationSample(
    const EpochSolution& out, const std::optional<double>& odometer_m) const {
  if (!out.accepted || !last_accepted || !odometer_m || !out.ref) return std::nullopt;
  const AcceptedEpoch& from = *last_accepted;
  if (out.time - from.time > params.epoch_interval_s * 1.5 + params.calib_allow_gap_s) {
    return std::nullopt;
  }
  double dD = 0.0;
  switch (params.calib_distance) {
    case CalibDistanceSource::ref_chainage_3d:
      dD = out.ref->at.s3 - from.ref.s3;
      break;
    case CalibDistanceSource::ref_chainage_2d:
      dD = out.ref->at.s2 - from.ref.s2;
      break;
    case CalibDistanceSource::raw_3d: {  // a straight line: meant for consecutive epochs
      const auto h0 = from.raw_ground_height, h1 = groundHeight(out.raw->en);
      const double dz = h0 && h1 ? *h1 - *h0 : 0.0;
      dD = std::hypot((out.raw->en - from.raw_en).norm(), dz);
      break;
    }
  }
  return odometer::CalibrationSample{dD, *odometer_m - from.odometer_m};
}

// Steps 3, 6 and the output policy.
void OmmgpsEngine::State::position(EpochSolution& out, const std::optional<double>& odometer_m) {
  const auto sample = calibrationSample(out, odometer_m);
  if (sample) out.dD_m = sample->dD;
  out.calibration = calibration.update(sample);
  const auto from = anchor();
  if (!from) {  // start-up: the first accepted Ref' seeds the trip, or the known start
    if (out.accepted) {
      out.position = out.ref_adjusted;
      out.source = PositionSource::gps;
    } else if (params.init_chainage_m >= 0.0) {
      out.position = context.route.atChainage3d(params.init_chainage_m);
      out.source = PositionSource::odometer;
    }
  } else {
    factor = out.calibration.factor;
    const geo::Walk walk = context.route.walk(*from, factor * out.dd_m.value_or(0.0));
    out.position = walk.at;
    out.end_of_route = walk.end_of_route;
    out.source = out.accepted ? PositionSource::gps : PositionSource::odometer;
    const bool return_gps = out.calibration.return_gps ||
                            (params.output == OutputPolicy::gps_ref_when_accepted && out.accepted);
    if (return_gps && out.ref_adjusted) out.position = out.ref_adjusted;
  }
  if (out.position) out.height_m = groundHeight(out.position->point);
  unaccepted_m = out.accepted ? 0.0 : unaccepted_m + std::abs(factor * out.dd_m.value_or(0.0));
}

void OmmgpsEngine::State::remember(const EpochSolution& out, const EpochInput& in) {
  PreviousEpoch p;
  p.time = out.time;
  p.accepted = out.accepted;
  p.out = out.position;
  p.odometer_m = in.odometer_m;
  if (out.raw) {
    p.raw_ecef = out.raw->ecef;
    p.raw_en = out.raw->en;
    p.raw_ground_height = groundHeight(out.raw->en);
  }
  if (out.ref) {
    p.ref = out.ref->at;
    p.ref_adjusted = out.ref_adjusted;
    p.fix = matching::MatchedFix{out.raw->en, out.ref->at.point, out.raw->centreline_distance_m,
                                 out.raw->satellites, std::nullopt};
  }
  prev = std::move(p);
  if (out.accepted && in.odometer_m) {
    last_accepted =
        AcceptedEpoch{out.time, out.ref->at, out.raw->en, prev->raw_ground_height, *in.odometer_m};
  }
}

EpochSolution OmmgpsEngine::State::push(const EpochInput& in) {
  checkEpochInput(in);
  if (prev && in.time <= prev->time) {
    throw InputError("epoch " + in.time.iso(),
                     "epochs must come in increasing time; the previous was " + prev->time.iso());
  }
  EpochSolution out;
  out.time = in.time;
  if (prev && prev->odometer_m && in.odometer_m) out.dd_m = *in.odometer_m - *prev->odometer_m;

  const auto aid = aiding(out.dd_m);
  const gnss::SppAiding* aid_ptr = aid ? &*aid : nullptr;
  GnssEpoch observed;
  if (solveRaw(in, aid_ptr, out, observed)) {
    correct(in, observed, aid_ptr, out);
    matchAndTest(out, predict(out.dd_m));
  }
  position(out, in.odometer_m);
  // Step 9: corrections for the next epoch from this epoch's Ref'.
  const auto& spp = observed.raw;
  if (spp && spp->ok() && out.ref_adjusted &&
      (out.accepted || params.vdgps.policy == matching::VdgpsUpdatePolicy::always)) {
    vdgps.update(*spp, antennaEcef(*out.ref_adjusted));
  }
  remember(out, in);
  return out;
}

OmmgpsEngine::OmmgpsEngine(const TripContext& context, const EngineParameters& params)
    : state_(std::make_unique<State>(context, params)) {}
OmmgpsEngine::~OmmgpsEngine() = default;
OmmgpsEngine::OmmgpsEngine(OmmgpsEngine&&) noexcept = default;
OmmgpsEngine& OmmgpsEngine::operator=(OmmgpsEngine&&) noexcept = default;

EpochSolution OmmgpsEngine::push(const EpochInput& input) {
  return state_->push(input);
}
const EngineParameters& OmmgpsEngine::parameters() const {
  return state_->params;
}

}  // namespace ommgps::engine
