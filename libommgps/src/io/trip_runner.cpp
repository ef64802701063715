#include "ommgps/io/trip_runner.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "ommgps/core/input_error.hpp"
#include "ommgps/engine/odometer_bridging.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"
#include "ommgps/io/match_output.hpp"
#include "ommgps/io/truth_csv_reader.hpp"

namespace ommgps::io {
namespace {

evaluation::TrackEpoch trackEpoch(const GpsTime& t, const geo::RoutePosition& p, bool gps) {
  return {t, p.point, p.s2,
          gps ? evaluation::PositionSource::gps_anchored : evaluation::PositionSource::odometer};
}

// What the evaluations need of the run, collected as the epochs stream by.
struct Tracks {
  std::vector<evaluation::TrackEpoch> ommgps, postprocessed;
  std::vector<evaluation::RawFix> raw;
};

void count(const engine::EpochSolution& e, TripRunReport& r) {
  auto& c = r.epochs;
  ++c.total;
  switch (e.source) {
    case engine::PositionSource::gps:
      ++c.gps;
      break;
    case engine::PositionSource::odometer:
      ++c.odometer;
      break;
    case engine::PositionSource::none:
      ++c.none;
      break;
  }
  if (e.raw) {
    ++c.raw;
    if (e.raw->height_aided) ++c.spp_aided;
    if (e.raw->within_gate) {
      ++c.raw_in_gate;
      ++r.reject_reasons[std::string(e.accepted ? "accepted" : matching::reasonName(e.reject))];
    }
  }
  if (e.cor_corrected) ++c.vdgps_corrected;
}

// The beacons' normal intersects with the route line, near where the track was at their
// detection times so that a route passing a beacon twice takes the right leg.
std::vector<evaluation::Beacon> beaconTruth(const std::string& path, const geo::Route& route,
                                            const std::vector<evaluation::TrackEpoch>& track,
                                            const geo::RouteParameters& rp) {
  std::vector<evaluation::Beacon> out;
  for (const auto& b : readBeaconCsv(path)) {
    geo::ChainageWindow window;
    std::optional<double> s_pred;
    const auto after = std::lower_bound(track.begin(), track.end(), b.time,
                                        [](const auto& e, const GpsTime& t) { return e.t < t; });
    if (after != track.end()) {
      s_pred = after->chainage_m;
      window = rp.windowAround(*s_pred);
    }
    geo::Snap snap = route.snap(b.position, window, s_pred);
    if (snap.distance > rp.beacon_max_offset_m) snap = route.snap(b.position);  // track far off
    if (snap.distance > rp.beacon_max_offset_m) {
      throw InputError(path, b.line,
                       "beacon '" + b.id + "' is " + std::to_string(snap.distance) +
                           " m from the route line: expected at most " +
                           std::to_string(rp.beacon_max_offset_m) + " m (wrong CRS or route?)");
    }
    out.push_back({b.id, b.time, snap.at.point, snap.at.s2, snap.tangent});
  }
  return out;
}

std::vector<evaluation::TruthSample> truthSamples(const std::string& path, const geo::Route& route,
                                                  const geo::RouteParameters& rp) {
  std::vector<evaluation::TruthSample> out;
  TruthCsvReader reader(path);
  TruthSample s;
  std::optional<double> s_pred;
  while (reader.next(s)) {
    const geo::Snap snap =
        route.snap(s.position, s_pred ? rp.windowAround(*s_pred) : geo::ChainageWindow{}, s_pred);
    s_pred = snap.at.s2;
    out.push_back({s.time, s.position, snap.at.s2, snap.tangent});
  }
  return out;
}

TrackEvaluation evaluate(const std::vector<evaluation::TrackEpoch>& track, const Tracks& tracks,
                         const std::vector<evaluation::Beacon>& beacons,
                         const std::vector<evaluation::TruthSample>& truth,
                         const evaluation::EvaluationParams& p) {
  TrackEvaluation e;
  if (!beacons.empty()) e.beacons = evaluation::evaluateBeacons(track, tracks.raw, beacons, p);
  if (!truth.empty()) e.truth = evaluation::trajectoryErrors(track, truth, p);
  return e;
}

}  // namespace

std::optional<TripRunReport> runTrip(const TripSetup& setup, const TripRunOptions& o,
                                     const RunParameters& params, const EpochProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  TripRunReport report;
  report.notes = setup.notes();
  TripStreams streams = o.streams;
  streams.counter = params.odometer;
  streams.odo_time_offset_s = params.odo_time_offset_s;
  if (!streams.observations.empty() && !setup.navigation()) {
    throw InputError(streams.observations, "RINEX observations need navigation files (--nav)");
  }
  TripEpochSource source(streams);
  engine::OmmgpsEngine engine(setup.context(), params.engine);
  std::unique_ptr<MatchOutput> output;
  if (!o.output.empty()) output = std::make_unique<MatchOutput>(o.output, setup.routeLine().crs);

  Tracks tracks;  // kept only for the evaluation: without beacons or truth, memory is flat
  const bool keep_tracks = !o.beacons.empty() || !o.truth.empty();
  engine::OdometerBridging bridge(setup.route(), [&](const engine::BridgedPosition& b) {
    if (keep_tracks) tracks.postprocessed.push_back(trackEpoch(b.time, b.position, b.anchor));
    if (!output && !o.on_postprocessed) return;
    const auto z = setup.terrain() ? setup.terrain()->height(b.position.point) : std::nullopt;
    if (output) output->addPostprocessed(b.time, b.position, z);
    if (o.on_postprocessed) o.on_postprocessed(b.time, b.position, z);
  });
  engine::EpochInput in;
  long n = 0;
  while (source.next(in)) {
    const engine::EpochSolution e = engine.push(in);
    count(e, report);
    // Table 1's "GPS only": the satellites of the aided fix give a position without the
    // height row where their unaided geometry (the unit-weight DOP) is full rank. This
    // equals solving each epoch again unaided on every trip tried (canyon, suburban,
    // smartLoc) at a twentieth of the cost.
    if (in.observations && e.raw && std::isfinite(e.raw->pdop)) ++report.epochs.spp_unaided;
    if (keep_tracks && e.position) {
      tracks.ommgps.push_back(trackEpoch(e.time, *e.position, e.accepted));
    }
    if (keep_tracks && e.raw) tracks.raw.push_back({e.time, e.raw->en});
    if (o.postprocess) bridge.add(e);
    if (output) output->add(e);
    report.final_calibration = e.calibration;
    if (progress && !progress(++n, e)) return std::nullopt;
  }
  if (o.postprocess) bridge.finish();
  report.odometer_events = source.odometerEvents();
  report.defects = source.defects();

  const auto& rp = params.engine.route;
  if (!o.beacons.empty()) report.beacons = beaconTruth(o.beacons, setup.route(), tracks.ommgps, rp);
  const auto truth = o.truth.empty() ? std::vector<evaluation::TruthSample>{}
                                     : truthSamples(o.truth, setup.route(), rp);
  report.ommgps = evaluate(tracks.ommgps, tracks, report.beacons, truth, params.evaluation);
  if (o.postprocess) {
    report.postprocessed =
        evaluate(tracks.postprocessed, tracks, report.beacons, truth, params.evaluation);
  }
  if (output) {
    if (report.ommgps.beacons) output->addBeacons(*report.ommgps.beacons, report.beacons);
    output->commit();
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ommgps::io
