#include "ommgps/evaluation/beacon_evaluation.hpp"

#include <algorithm>
#include <numeric>

#include "ommgps/evaluation/time_series.hpp"
#include "ommgps/evaluation/track_geometry.hpp"

namespace ommgps::evaluation {
namespace {

EstimateSource sourceOf(PositionSource s) {
  return s == PositionSource::gps_anchored ? EstimateSource::gps_anchored
                                           : EstimateSource::odometer;
}

// The two neighbours of a time (either may be null) and where the time falls between them.
template <class Record>
std::optional<double> between(const Record* before, const Record* after, const GpsTime& t,
                              double max_span_s) {
  return fractionBetween(before ? &before->t : nullptr, after ? &after->t : nullptr, t, max_span_s);
}

// The record at fraction f between the neighbours, where only the one at an end may exist.
template <class Record>
const Record& endOrBefore(const Record* before, const Record* after, double f) {
  return f == 1.0 ? *after : *before;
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

void requireUnitTangent(const Beacon& b) {
  if (b.tangent) requireUnit(*b.tangent, "beacon '" + b.id + "'");
}

}  // namespace

BeaconEvaluator::BeaconEvaluator(std::vector<Beacon> beacons, EvaluationParams p)
    : beacons_(std::move(beacons)),
      p_(p),
      errors_(beacons_.size()),
      chainage_m_(beacons_.size()),
      order_(beacons_.size()) {
  for (std::size_t i = 0; i < beacons_.size(); ++i) {
    const Beacon& b = beacons_[i];
    requireUnitTangent(b);
    errors_[i].id = b.id;
    errors_[i].t = b.t + p_.beacon_time_offset_s;
  }
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return errors_[a].t < errors_[b].t; });
}

void BeaconEvaluator::locate(std::size_t i, const Beacon& located) {
  requireUnitTangent(located);
  Beacon& b = beacons_.at(i);
  b.truth = located.truth;
  b.chainage_m = located.chainage_m;
  b.tangent = located.tangent;
}

// Settles the beacons before `incoming` (all of them when it is null: the series ended)
// from the last record and `incoming`, then keeps `incoming` as the last.
template <class Record>
void BeaconEvaluator::add(Series<Record>& s, const Record* incoming, Settle<Record> settle) {
  if (incoming && s.last) requireAfter(s.last->t, incoming->t, s.what, s.count);
  for (; s.next_beacon < order_.size(); ++s.next_beacon) {
    const std::size_t b = order_[s.next_beacon];
    if (incoming && !(errors_[b].t < incoming->t)) break;
    (this->*settle)(b, s.last ? &*s.last : nullptr, incoming);
  }
  if (incoming) {
    s.last = *incoming;
    ++s.count;
  }
}

void BeaconEvaluator::settleTrack(std::size_t b, const TrackEpoch* before,
                                  const TrackEpoch* after) {
  BeaconError& e = errors_[b];
  const auto f = between(before, after, e.t, p_.epoch_interval_s);
  if (!f) return;  // no estimate
  if (*f == 0.0 || *f == 1.0) {
    const TrackEpoch& at = endOrBefore(before, after, *f);
    e.estimate = at.en;
    e.source = sourceOf(at.source);
    chainage_m_[b] = at.chainage_m;
  } else {
    e.estimate = lerp(before->en, after->en, *f);
    e.source = before->source == after->source ? sourceOf(before->source) : EstimateSource::mixed;
    chainage_m_[b] = lerp(before->chainage_m, after->chainage_m, *f);
  }
}

// GPS only: Raw interpolated between the fixes around the time, else the nearer of them
// within gps_only_max_gap_s.
void BeaconEvaluator::settleRaw(std::size_t b, const RawFix* before, const RawFix* after) {
  BeaconError& e = errors_[b];
  if (const auto f = between(before, after, e.t, p_.epoch_interval_s)) {
    e.gps_method = GpsOnlyMethod::interpolated;
    e.gps_estimate = *f == 0.0 || *f == 1.0 ? endOrBefore(before, after, *f).en
                                            : lerp(before->en, after->en, *f);
  } else {
    const double gap = p_.gps_only_max_gap_s + kSameTimeS;
    const double to_before = before ? e.t - before->t : gap + 1.0;
    const double to_after = after ? after->t - e.t : gap + 1.0;
    if (std::min(to_before, to_after) > gap) return;  // no GPS
    e.gps_method = GpsOnlyMethod::nearest;
    e.gps_estimate = to_after < to_before ? after->en : before->en;
  }
}

void BeaconEvaluator::measure(std::size_t b) {
  BeaconError& e = errors_[b];
  const Beacon& beacon = beacons_[b];
  if (e.estimate) {
    const Vec2 d = *e.estimate - beacon.truth;
    e.error_m = d.norm();
    e.along_m = chainage_m_[b] - beacon.chainage_m;
    if (beacon.tangent) e.cross_m = crossTrack(*beacon.tangent, d);
  }
  if (e.gps_estimate) e.gps_error_m = (*e.gps_estimate - beacon.truth).norm();
}

void BeaconEvaluator::addTrack(const TrackEpoch& epoch) {
  add(track_, &epoch, &BeaconEvaluator::settleTrack);
}

void BeaconEvaluator::addRaw(const RawFix& fix) {
  add(raw_, &fix, &BeaconEvaluator::settleRaw);
}

BeaconReport BeaconEvaluator::finish() {
  add<TrackEpoch>(track_, nullptr, &BeaconEvaluator::settleTrack);
  add<RawFix>(raw_, nullptr, &BeaconEvaluator::settleRaw);
  BeaconReport r;
  std::vector<double> errors, gps_errors;
  for (std::size_t b = 0; b < errors_.size(); ++b) {
    measure(b);
    const BeaconError& e = errors_[b];
    count(e, r);
    if (e.estimate) errors.push_back(e.error_m);
    if (e.gps_estimate) gps_errors.push_back(e.gps_error_m);
  }
  r.beacons = std::move(errors_);
  r.ommgps = errorStatistics(errors, p_.sd_mode);
  r.ommgps_cutoff = applyCutoff(errors, p_.cutoff, p_.sd_mode);
  r.gps_only = errorStatistics(gps_errors, p_.sd_mode);
  return r;
}

BeaconReport evaluateBeacons(const std::vector<TrackEpoch>& track, const std::vector<RawFix>& raw,
                             const std::vector<Beacon>& beacons, const EvaluationParams& p) {
  BeaconEvaluator evaluator(beacons, p);
  for (const TrackEpoch& e : track) evaluator.addTrack(e);
  for (const RawFix& f : raw) evaluator.addRaw(f);
  return evaluator.finish();
}

}  // namespace ommgps::evaluation
