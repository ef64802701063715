#pragma once
// Every tunable number of the evaluations (ALGORITHMS.md 6 and 8, group "eval"), documented
// here once. Errors are horizontal 2D (error_metric = horizontal_2d [R]; the records are 2D).

#include <cstddef>

#include "ommgps/evaluation/cutoff_rule.hpp"
#include "ommgps/evaluation/error_statistics.hpp"

namespace ommgps::evaluation {

struct EvaluationParams {
  // Output epochs farther apart than this around a time are not neighbours (one is
  // missing): the time gets no estimate, s [P: "the nearest second before and after"].
  double epoch_interval_s = 1.0;
  double gps_only_max_gap_s = 2.0;    // GPS-only baseline: nearest Raw within this, s [R]
  double beacon_time_offset_s = 0.0;  // added to beacon detection times to make them GPST, s [R]
  double truth_max_gap_s = 1.0;       // truth samples farther apart are not interpolated, s [R]
  SdMode sd_mode = SdMode::sample;    // [R]
  CutoffRule cutoff;                  // the "95 %" rule [R], ambiguous in the paper
  // The truth errors' 95th percentiles come from a QuantileSketch, so that a trip's
  // evaluation keeps no per-epoch record (the paper's percentiles are over 13 beacons).
  std::size_t quantile_exact_epochs = 4096;  // exact up to this many matched epochs [R]
  double quantile_relative_accuracy = 1e-3;  // beyond, relative error bound, 1 [R]
};

}  // namespace ommgps::evaluation
