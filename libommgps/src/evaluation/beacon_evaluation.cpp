#include "ommgps/evaluation/beacon_evaluation.hpp"

#include "ommgps/evaluation/time_series.hpp"
#include "ommgps/evaluation/track_geometry.hpp"

namespace ommgps::evaluation {
namespace {

struct Estimate {
  Vec2 en;
  double chainage_m;
  EstimateSource source;
};

EstimateSource sourceOf(PositionSource s) {
  return s == PositionSource::gps_anchored ? EstimateSource::gps_anchored
                                           : EstimateSource::odometer;
}

std::optional<Estimate> trackAt(const std::vector<TrackEpoch>& track, const GpsTime& t,
                                const EvaluationParams& p) {
  const auto b = bracketAt(track, t, p.epoch_interval_s);
  if (!b) return std::nullopt;
  const TrackEpoch &e0 = track[b->before], &e1 = track[b->after];
  const EstimateSource source =
      e0.source == e1.source ? sourceOf(e0.source) : EstimateSource::mixed;
  return Estimate{lerp(e0.en, e1.en, b->fraction), lerp(e0.chainage_m, e1.chainage_m, b->fraction),
                  source};
}

void gpsOnly(const std::vector<RawFix>& raw, const EvaluationParams& p, const Beacon& beacon,
             BeaconError& e) {
  if (const auto b = bracketAt(raw, e.t, p.epoch_interval_s)) {
    e.gps_method = GpsOnlyMethod::interpolated;
    e.gps_estimate = lerp(raw[b->before].en, raw[b->after].en, b->fraction);
  } else if (const auto i = nearestTo(raw, e.t, p.gps_only_max_gap_s)) {
    e.gps_method = GpsOnlyMethod::nearest;
    e.gps_estimate = raw[*i].en;
  } else {
    return;  // no GPS
  }
  e.gps_error_m = (*e.gps_estimate - beacon.truth).norm();
}

BeaconError evaluateOne(const std::vector<TrackEpoch>& track, const std::vector<RawFix>& raw,
                        const Beacon& beacon, const EvaluationParams& p) {
  BeaconError e;
  e.id = beacon.id;
  e.t = beacon.t + p.beacon_time_offset_s;
  if (beacon.tangent) requireUnit(*beacon.tangent, "beacon '" + beacon.id + "'");
  if (const auto est = trackAt(track, e.t, p)) {
    e.estimate = est->en;
    e.source = est->source;
    const Vec2 d = est->en - beacon.truth;
    e.error_m = d.norm();
    e.along_m = est->chainage_m - beacon.chainage_m;
    if (beacon.tangent) e.cross_m = crossTrack(*beacon.tangent, d);
  }
  gpsOnly(raw, p, beacon, e);
  return e;
}

void count(const BeaconError& e, BeaconReport& r) {
  if (!e.estimate) {
    ++r.no_estimate;
  } else if (e.source == EstimateSource::gps_anchored) {
    ++r.from_gps;
  } else if (e.source == EstimateSource::odometer) {
    ++r.from_odometer;
  } else {
    ++r.from_mixed;
  }
  if (!e.gps_estimate) ++r.no_gps;
}

}  // namespace

BeaconReport evaluateBeacons(const std::vector<TrackEpoch>& track, const std::vector<RawFix>& raw,
                             const std::vector<Beacon>& beacons, const EvaluationParams& p) {
  requireTimeOrdered(track, "output track");
  requireTimeOrdered(raw, "raw fixes");
  BeaconReport r;
  std::vector<double> errors, gps_errors;
  for (const Beacon& beacon : beacons) {
    r.beacons.push_back(evaluateOne(track, raw, beacon, p));
    const BeaconError& e = r.beacons.back();
    count(e, r);
    if (e.estimate) errors.push_back(e.error_m);
    if (e.gps_estimate) gps_errors.push_back(e.gps_error_m);
  }
  r.ommgps = errorStatistics(errors, p.sd_mode);
  r.ommgps_cutoff = applyCutoff(errors, p.cutoff, p.sd_mode);
  r.gps_only = errorStatistics(gps_errors, p.sd_mode);
  return r;
}

}  // namespace ommgps::evaluation
