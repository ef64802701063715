#include "ommgps/pipeline/trip_runner.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <memory>

#include "ommgps/core/input_error.hpp"
#include "ommgps/engine/estimator.hpp"
#include "ommgps/evaluation/quantile_sketch.hpp"
#include "ommgps/gnss/navigation_coverage.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"
#include "ommgps/io/beacon_locator.hpp"
#include "ommgps/io/match_output.hpp"
#include "ommgps/io/truth_csv_reader.hpp"
#include "ommgps/pipeline/raw_fix_queue.hpp"

namespace ommgps::pipeline {
namespace {

evaluation::TrackEpoch trackEpoch(const GpsTime& t, const geo::RoutePosition& p, bool gps,
                                  double bound95_m) {
  return {t, p.point, p.s2,
          gps ? evaluation::PositionSource::gps_anchored : evaluation::PositionSource::odometer,
          bound95_m};
}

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
    if (e.raw->within_gate && e.estimator == engine::EstimatorKind::paper) {
      ++c.raw_in_gate;
      ++r.reject_reasons[std::string(e.accepted ? "accepted" : matching::reasonName(e.reject))];
    }
  }
  if (e.cor_corrected) ++c.vdgps_corrected;
}

// The truth trajectory read alongside one output track. Each track has a reader of its own:
// the post-processed track arrives late (bridged), and a shared reader would have to keep
// the samples between the two. Each sample's snap predicts from the previous one's chainage.
class TruthFollower {
 public:
  TruthFollower(const std::string& path, const geo::Route& route, const geo::RouteParameters& rp,
                const evaluation::EvaluationParams& p)
      : reader_(path), route_(route), rp_(rp), evaluator_(p) {}

  std::optional<evaluation::EpochError> add(const evaluation::TrackEpoch& e) {
    while (!ended_ && evaluator_.needsTruthAfter(e.t)) pull();
    return evaluator_.addTrack(e);
  }

  // None for a truth file without samples. The samples after the track are read for their
  // input errors only.
  std::optional<evaluation::TrajectoryErrors> finish() {
    for (io::TruthSample s; reader_.next(s);) any_ = true;
    if (!any_) return std::nullopt;
    return evaluator_.result();
  }

 private:
  void pull() {
    io::TruthSample s;
    if (!next(s)) {
      ended_ = true;
      return;
    }
    any_ = true;
    const geo::Snap snap =
        s_pred_ ? route_.snap(s.position, rp_.windowAround(*s_pred_), s_pred_) : firstSnap(s);
    s_pred_ = snap.at.s2;
    evaluator_.addTruth({s.time, s.position, snap.at.s2, snap.tangent});
  }

  bool next(io::TruthSample& s) {
    if (ahead_.empty()) return reader_.next(s);
    s = ahead_.front();
    ahead_.pop_front();
    return true;
  }

  // Where the route passes the first sample more than once (out and back along a street, a
  // loop that ends on its first street), the pass its travel follows: towards the first
  // later sample kHeadingBaseline_m away, read ahead (at most kMaxLookAhead).
  geo::Snap firstSnap(const io::TruthSample& s) {
    for (std::size_t i = 0;; ++i) {
      if (i == ahead_.size()) {
        io::TruthSample n;
        if (ahead_.size() >= kMaxLookAhead || !reader_.next(n)) return route_.snap(s.position);
        ahead_.push_back(n);
      }
      const Vec2 heading = ahead_[i].position - s.position;
      if (heading.norm() >= kHeadingBaseline_m) {
        return route_.snapHeading(s.position, heading, kStreetWidth_m);
      }
    }
  }

  static constexpr double kHeadingBaseline_m = 2.0;
  static constexpr double kStreetWidth_m = 10.0;  // passes this much farther are other streets
  static constexpr std::size_t kMaxLookAhead = 10000;

  io::TruthCsvReader reader_;
  std::deque<io::TruthSample> ahead_;  // read, not yet taken
  const geo::Route& route_;
  const geo::RouteParameters& rp_;
  evaluation::TrajectoryEvaluator evaluator_;
  std::optional<double> s_pred_;
  bool ended_ = false, any_ = false;
};

// How well the raw fixes' estimated errors match their true errors against the truth.
class RawErrorCheck {
 public:
  RawErrorCheck(const std::string& truth, const geo::Route& route, const geo::RouteParameters& rp,
                const evaluation::EvaluationParams& p)
      : route_(route),
        truth_(truth, route, rp, p),
        diff_(p.quantile_relative_accuracy, p.quantile_exact_epochs) {}

  void add(const engine::EpochSolution& e) {
    const auto& raw = *e.raw;
    const auto error = truth_.add({e.time, raw.en, route_.snap(raw.en).at.s2});
    if (error && raw.estimated_error_m)
      diff_.add(std::fabs(*raw.estimated_error_m - error->total_m));
  }
  RawErrorEstimate finish() {
    truth_.finish();
    return {diff_.size(), diff_.size() ? diff_.quantile(0.5) : NAN};
  }

 private:
  const geo::Route& route_;
  TruthFollower truth_;
  evaluation::QuantileSketch diff_;
};

// The evaluations of one output track, fed as its epochs stream by.
struct TrackEvaluator {
  std::optional<evaluation::BeaconEvaluator> beacons;
  std::optional<TruthFollower> truth;

  void add(const evaluation::TrackEpoch& e) {
    if (beacons) beacons->addTrack(e);
    if (truth) truth->add(e);
  }
  void addRaw(const evaluation::RawFix& f) {
    if (beacons) beacons->addRaw(f);
  }
  TrackEvaluation finish(const std::vector<evaluation::Beacon>& located) {
    TrackEvaluation out;
    if (beacons) {
      for (std::size_t i = 0; i < located.size(); ++i) beacons->locate(i, located[i]);
      out.beacons = beacons->finish();
    }
    if (truth) out.truth = truth->finish();
    return out;
  }
};

// A trip's evaluations at the beacons and against the truth, in memory flat in the trip's
// length: nothing per epoch is kept.
class TripEvaluation {
 public:
  TripEvaluation(const TripRunOptions& o, const geo::Route& route, const io::RunParameters& params)
      : route_(route), rp_(params.engine.route) {
    if (!o.beacons.empty()) locator_.emplace(io::readBeaconCsv(o.beacons), o.beacons);
    setUp(ommgps_, o.truth, params.evaluation);
    if (o.postprocess) setUp(postprocessed_, o.truth, params.evaluation);
    if (o.postprocess && !o.truth.empty()) {
      raw_check_.emplace(o.truth, route_, rp_, params.evaluation);
    }
  }

  void addOmmgps(const evaluation::TrackEpoch& e) {
    if (locator_) locator_->add(e);
    ommgps_.add(e);
  }
  void addPostprocessed(const evaluation::TrackEpoch& e) { postprocessed_.add(e); }
  void addRaw(const evaluation::RawFix& f) {
    ommgps_.addRaw(f);
    postprocessed_.addRaw(f);
  }
  // A raw fix whose estimated error is known (or never will be).
  void addRawEstimate(const engine::EpochSolution& e) {
    if (raw_check_) raw_check_->add(e);
  }

  void finish(TripRunReport& r) {
    if (locator_) r.beacons = locator_->locate(route_, rp_);
    r.ommgps = ommgps_.finish(r.beacons);
    r.postprocessed = postprocessed_.finish(r.beacons);  // empty without post-processing
    if (raw_check_) r.raw_error_estimate = raw_check_->finish();
  }

 private:
  void setUp(TrackEvaluator& t, const std::string& truth, const evaluation::EvaluationParams& p) {
    if (locator_) t.beacons.emplace(locator_->detections(), p);
    if (!truth.empty()) t.truth.emplace(truth, route_, rp_, p);
  }

  const geo::Route& route_;
  const geo::RouteParameters& rp_;
  std::optional<io::BeaconLocator> locator_;
  TrackEvaluator ommgps_, postprocessed_;
  std::optional<RawErrorCheck> raw_check_;
};

void checkStreams(const TripStreams& streams, const TripSetup& setup,
                  const io::RunParameters& params) {
  if (streams.odometer.empty() && params.engine.estimator == engine::EstimatorKind::paper) {
    throw InputError("odometer",
                     "the paper's loop walks the route by the odometer: give an "
                     "odometer file, or use estimator=tight, which runs without one");
  }
  if (!streams.observations.empty() && !setup.navigation()) {
    throw InputError(streams.observations, "RINEX observations need navigation files (--nav)");
  }
}

// The tables: into the output file, else into the caller's sink, else none.
std::unique_ptr<io::MatchOutput> openOutput(const TripRunOptions& o, const TripSetup& setup) {
  if (!o.output.empty()) return std::make_unique<io::MatchOutput>(o.output, setup.routeLine().crs);
  if (o.tables) return std::make_unique<io::MatchOutput>(*o.tables);
  return nullptr;
}

// An empty output would pass for a trip matched.
void throwIfNoEpoch(const TripStreams& streams, const TripRunReport& report) {
  if (report.epochs.total > 0) return;
  const std::string& input = !streams.observations.empty() ? streams.observations
                             : !streams.fixes.empty()      ? streams.fixes
                                                           : streams.odometer;
  throw InputError(input, "no epoch to position: " +
                              (report.defects.empty()
                                   ? std::string("it holds none")
                                   : "every one was skipped (" + report.defects.summary() + ")"));
}

// What a trip's epochs go to: the report's counts, the evaluations, the tables and the
// caller's callbacks, causal epochs as they come and smoothed ones as the smoother gives them.
class TripRecorder {
 public:
  TripRecorder(const TripSetup& setup, const TripRunOptions& o, const io::RunParameters& params,
               TripRunReport& report)
      : setup_(setup),
        o_(o),
        params_(params),
        report_(report),
        output_(openOutput(o, setup)),
        evaluation_(o, setup.route(), params),
        raws_(o.postprocess, [this](engine::EpochSolution& e) { rawFix(e); }) {}
  // Its sinks point to it.
  TripRecorder(const TripRecorder&) = delete;
  TripRecorder& operator=(const TripRecorder&) = delete;

  // The estimator's smoothed sink; empty without post-processing.
  engine::SmoothedSink smoothedSink() {
    if (!o_.postprocess) return {};
    return [this](const engine::SmoothedEpoch& s) { smoothed(s); };
  }

  void epoch(const engine::EpochInput& in, const engine::EpochSolution& e) {
    count(e, report_);
    if (e.raw && !first_fix_seen_) firstFix(*e.raw);
    // Table 1's "GPS only": the satellites of the aided fix give a position without the
    // height row where their unaided geometry (the unit-weight DOP) is full rank. This
    // equals solving each epoch again unaided on every trip tried (canyon, suburban,
    // smartLoc) at a twentieth of the cost.
    if (in.observations && e.raw && std::isfinite(e.raw->pdop)) ++report_.epochs.spp_unaided;
    if (e.position) {
      evaluation_.addOmmgps(trackEpoch(e.time, *e.position, e.source == engine::PositionSource::gps,
                                       e.estimate.bound95_m));
    }
    if (e.raw) evaluation_.addRaw({e.time, e.raw->en});
    if (output_) output_->add(e);
    if (e.raw) raws_.add(e);
    report_.final_calibration = e.calibration;
  }

  // The estimator has finished: the raw fixes still held are delivered.
  void endOfEpochs() { raws_.finish(); }

  void finish() {
    evaluation_.finish(report_);
    if (!output_) return;
    if (report_.ommgps.beacons) output_->addBeacons(*report_.ommgps.beacons, report_.beacons);
    output_->commit();
  }

 private:
  void firstFix(const engine::RawFix& raw) {
    first_fix_seen_ = true;
    for (const auto& w :
         setup_.firstFixWarnings(raw.ecef, raw.en, params_.first_fix_max_route_distance_m)) {
      report_.notes.push_back("warning: " + w);
    }
  }
  void rawFix(engine::EpochSolution& e) {
    evaluation_.addRawEstimate(e);
    if (output_) output_->addRawFix(e);
    if (o_.on_raw_fix) o_.on_raw_fix(e);
  }
  void smoothed(const engine::SmoothedEpoch& s) {
    evaluation_.addPostprocessed(trackEpoch(
        s.time, s.position, s.source == engine::PositionSource::gps, s.estimate.bound95_m));
    raws_.smoothed(s.time, s.position.point);
    if (!output_ && !o_.on_postprocessed) return;
    const auto z = setup_.groundHeight(s.position.point);
    if (output_) output_->addPostprocessed(s, z);
    if (o_.on_postprocessed) o_.on_postprocessed(s, z);
  }

  const TripSetup& setup_;
  const TripRunOptions& o_;
  const io::RunParameters& params_;
  TripRunReport& report_;
  std::unique_ptr<io::MatchOutput> output_;
  TripEvaluation evaluation_;
  RawFixQueue raws_;
  bool first_fix_seen_ = false;
};

}  // namespace

TripStreams withParameters(TripStreams streams, const io::RunParameters& params) {
  streams.counter = params.odometer;
  streams.odo_time_offset_s = params.odo_time_offset_s;
  streams.odo_merge_s = params.odo_merge_s;
  return streams;
}

std::optional<TripRunReport> runTrip(const TripSetup& setup, const TripRunOptions& o,
                                     const io::RunParameters& given,
                                     const EpochProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const io::RunParameters params = withRouteAccuracy(given, setup.routeLine());
  TripRunReport report;
  report.estimator = params.engine.estimator;
  report.notes = setup.notes();
  if (auto note = routeAccuracyNote(given, setup.routeLine()); !note.empty())
    report.notes.push_back(std::move(note));
  const TripStreams streams = withParameters(o.streams, params);
  checkStreams(streams, setup, params);
  TripEpochSource source(streams);
  std::optional<gnss::CoverageWatch> coverage;
  if (const auto* reader = source.observationReader()) {
    coverage.emplace(*setup.navigation(), reader->header(), streams.observations,
                     setup.navigationFiles(), engine::measurementOptions(params.engine).systems);
  }
  TripRecorder recorder(setup, o, params, report);
  const auto estimator =
      engine::makeEstimator(setup.context(), params.engine, recorder.smoothedSink());
  engine::EpochInput in;
  for (long n = 1; source.next(in); ++n) {
    if (coverage && in.observations) coverage->observe(in.time);
    const engine::EpochSolution e = estimator->push(in);
    recorder.epoch(in, e);
    if (o.on_fraction) {
      if (const auto f = source.fractionRead()) o.on_fraction(*f);
    }
    if (progress && !progress(n, e)) return std::nullopt;
  }
  estimator->finish();
  recorder.endOfEpochs();
  if (coverage) {
    if (const std::string w = coverage->finish(); !w.empty())
      report.notes.push_back("warning: " + w);
  }
  report.odometer_events = source.odometerEvents();
  report.defects = source.defects();
  throwIfNoEpoch(streams, report);
  recorder.finish();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ommgps::pipeline
