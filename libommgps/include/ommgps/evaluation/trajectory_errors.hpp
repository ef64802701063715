#pragma once
// Per-epoch errors of OMMGPS's output against a truth trajectory (a simulation's, or a
// reference receiver's mapped onto the route), split along and across the route.

#include <vector>

#include "ommgps/evaluation/evaluation_params.hpp"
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
  std::vector<EpochError> epochs;              // the output epochs that have a truth
  std::size_t unmatched = 0;                   // output epochs without truth around them
  ErrorStatistics total, along, cross;         // along and cross signed: their means are biases
  double p95_total_m = ErrorStatistics::kNaN;  // type-7 95th percentiles
  double p95_abs_along_m = ErrorStatistics::kNaN;
  double p95_abs_cross_m = ErrorStatistics::kNaN;
};

// Truth is interpolated linearly at each output epoch (tangent renormalised) when samples
// around it are at most truth_max_gap_s apart. Both series must be time-ordered and the
// tangents unit vectors (InputError otherwise).
TrajectoryErrors trajectoryErrors(const std::vector<TrackEpoch>& track,
                                  const std::vector<TruthSample>& truth, const EvaluationParams& p);

}  // namespace ommgps::evaluation
