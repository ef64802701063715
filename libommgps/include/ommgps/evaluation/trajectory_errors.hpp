#pragma once
// Per-epoch errors of OMMGPS's output against a truth trajectory (a simulation's, or a
// reference receiver's mapped onto the route), split along and across the route.

#include <deque>
#include <optional>
#include <vector>

#include "ommgps/evaluation/evaluation_params.hpp"
#include "ommgps/evaluation/quantile_sketch.hpp"
#include "ommgps/evaluation/track_epoch.hpp"

namespace ommgps::evaluation {

struct TruthSample {
  GpsTime t;
  Vec2 en = Vec2::Zero();     // true position, m
  double chainage_m = 0.0;    // its chainage on the route line R, m
  Vec2 tangent = Vec2(0, 1);  // unit route direction there
};

struct EpochError {
  GpsTime t;
  double along_m = 0.0;  // s(Out) - s(truth), positive ahead
  double cross_m = 0.0;  // tangent x (Out - truth), positive left of travel
  double total_m = 0.0;  // |Out - truth|, 2D
};

struct TrajectoryErrors {
  std::size_t matched = 0;              // output epochs that have a truth around them
  std::size_t unmatched = 0;            // output epochs without truth around them
  ErrorStatistics total, along, cross;  // along and cross signed: their means are biases
  // Type-7 95th percentiles: exact up to quantile_exact_epochs matched epochs, within
  // quantile_relative_accuracy beyond (QuantileSketch).
  double p95_total_m = ErrorStatistics::kNaN;
  double p95_abs_along_m = ErrorStatistics::kNaN;
  double p95_abs_cross_m = ErrorStatistics::kNaN;
  // Of the matched epochs that carry a 95 % bound, how many, and the share truly within it.
  std::size_t bounded = 0;
  double within_bound95 = ErrorStatistics::kNaN;
};

// The errors as the two series stream by, in memory flat in their length. Truth is
// interpolated linearly at each output epoch (tangent renormalised) when samples around it
// are at most truth_max_gap_s apart.
class TrajectoryEvaluator {
 public:
  explicit TrajectoryEvaluator(const EvaluationParams& p);

  // Truth in time order with unit tangents (InputError otherwise). Feed it while
  // needsTruthAfter(t) holds for the next output epoch's t: the samples past it wait here.
  void addTruth(const TruthSample& s);
  bool needsTruthAfter(const GpsTime& t) const;
  // Output epochs in time order (InputError otherwise), each judged on the truth added so
  // far: its error, or none (unmatched) when no truth is around it.
  std::optional<EpochError> addTrack(const TrackEpoch& e);
  TrajectoryErrors result() const;

 private:
  EvaluationParams p_;
  std::deque<TruthSample> truth_;  // from the last at or before the latest output epoch on
  std::size_t truth_count_ = 0, track_count_ = 0;
  std::optional<GpsTime> last_epoch_;
  std::size_t unmatched_ = 0;
  RunningStatistics total_, along_, cross_;
  QuantileSketch total_q_, abs_along_q_, abs_cross_q_;
  std::size_t bounded_ = 0, within_bound_ = 0;
};

// The same over whole series, both time-ordered.
TrajectoryErrors trajectoryErrors(const std::vector<TrackEpoch>& track,
                                  const std::vector<TruthSample>& truth, const EvaluationParams& p);

}  // namespace ommgps::evaluation
