#pragma once
// A whole trip from files: the epochs streamed through the OMMGPS engine (and the
// post-processing bridge), written to the outputs, and evaluated at the beacons and against
// a truth trajectory as they go by, so that memory stays flat in the trip's length. The loop
// the command line and the plugin share.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/engine/estimator.hpp"
#include "ommgps/evaluation/beacon_evaluation.hpp"
#include "ommgps/evaluation/trajectory_errors.hpp"
#include "ommgps/io/layer_sink.hpp"
#include "ommgps/io/run_parameters.hpp"
#include "ommgps/pipeline/trip_epoch_source.hpp"
#include "ommgps/pipeline/trip_setup.hpp"

namespace ommgps::pipeline {

struct TripRunOptions {
  TripStreams streams;
  std::string beacons;              // beacons CSV, optional
  std::string truth;                // truth CSV, optional
  std::string output;               // .gpkg or .csv, optional (nothing written without it)
  io::LayerSink* tables = nullptr;  // without an output file, the tables go here (optional)
  bool postprocess = true;          // also run the estimator's smoother (paper: the bridge)
  // Called with each post-processed position as the smoother delivers it (z: the DTM height
  // there, if any), for callers that write their own outputs (the QGIS plugin).
  std::function<void(const engine::SmoothedEpoch&, std::optional<double> z)> on_postprocessed;
  // Called after each epoch (before the EpochProgress) with the fraction of the trip done,
  // 0 to 1 (TripEpochSource::fractionRead(): the odometer file's bytes read over its size),
  // for a progress bar that needs no second pass over the inputs; never without an odometer.
  std::function<void(double fraction)> on_fraction;
  // Called with each raw fix once final: its epoch's smoothed position known, so its
  // estimated_error_m set (without post-processing, at once and without it).
  std::function<void(const engine::EpochSolution&)> on_raw_fix;
};

struct EpochCounts {
  long total = 0, gps = 0, odometer = 0, none = 0;
  long raw = 0;              // epochs with a Raw (SPP solved, or a fix given)
  long raw_in_gate = 0;      // of those, within the gate
  long spp_aided = 0;        // RINEX mode: SPP solved with the DTM height row
  long spp_unaided = 0;      // RINEX mode: the same satellites solve without it
  long vdgps_corrected = 0;  // Cor had virtual-DGPS corrections
};

// One evaluation of a track (causal OMMGPS, or post-processed).
struct TrackEvaluation {
  std::optional<evaluation::BeaconReport> beacons;
  std::optional<evaluation::TrajectoryErrors> truth;
};

// The raw fixes' estimated errors (distance from the smoothed track) against their true
// errors (distance from the truth).
struct RawErrorEstimate {
  std::size_t n = 0;               // raw fixes with both
  double median_abs_diff_m = NAN;  // m, median |estimated - true|
};

struct TripRunReport {
  engine::EstimatorKind estimator = engine::EstimatorKind::paper;
  EpochCounts epochs;
  TrackEvaluation ommgps, postprocessed;
  std::vector<evaluation::Beacon> beacons;  // the truth points on the route line
  odometer::CalibrationStep final_calibration;
  odometer::CounterEventCounts odometer_events;
  std::map<std::string, long> reject_reasons;          // epochs with a Raw in the gate, by reason
  std::optional<RawErrorEstimate> raw_error_estimate;  // with a truth and post-processing
  DefectTally defects;
  std::vector<std::string> notes;
  double seconds = 0.0;  // wall time of the run
};

// Called after each epoch; return false to cancel (InputError "cancelled" is not thrown:
// the run stops, writes nothing and returns an empty optional).
using EpochProgress = std::function<bool(long epoch, const engine::EpochSolution&)>;

// The streams with the run's odometer cleaning and merging parameters.
TripStreams withParameters(TripStreams streams, const io::RunParameters& params);

std::optional<TripRunReport> runTrip(const TripSetup& setup, const TripRunOptions& options,
                                     const io::RunParameters& params,
                                     const EpochProgress& progress = nullptr);

}  // namespace ommgps::pipeline
