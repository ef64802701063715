#pragma once
// The route-constrained tight estimator (ALGORITHMS.md 12): a bus on a known route has one
// unknown position coordinate, its chainage, so every pseudorange and Doppler of every
// system enters a filter on chainage, speed, odometer scale and clocks at every epoch, each
// satellite weighted robustly against reflections. The odometer drives the motion model
// (a constant-speed model without one); GPS-derived fixes (no RINEX) enter as along-route
// measurements. A search over the whole route starts it, and again around it after an
// outage; a block RTS smoother gives the post-processed track, and both carry a covariance
// turned into a 95 % horizontal bound.

#include <memory>

#include "ommgps/engine/estimator.hpp"

namespace ommgps::engine {

class TightEstimator final : public Estimator {
 public:
  TightEstimator(const TripContext& context, const EngineParameters& params, SmoothedSink smoothed);
  ~TightEstimator() override;

  EpochSolution push(const EpochInput& input) override;
  void finish() override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace ommgps::engine
