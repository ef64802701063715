#pragma once
// The seam between a trip's epochs and what positions them. Every estimator is streaming:
// push() takes one epoch and returns that epoch's causal solution, final when it returns, as
// a live feed needs. A smoother may deliver each epoch again later, improved by the epochs
// after it, to the sink given at construction, in time order and with memory bounded in the
// trip's length; finish() delivers what is still held once the trip is over.
//
//   paper  the OMMGPS loop of Taylor et al. (2006), with the forward-backward odometer
//          bridging as its post-processing (engine/paper/)
//   tight  a route-constrained filter on every satellite and epoch, with a fixed-lag
//          smoother (engine/tight/, ALGORITHMS.md 12)

#include <functional>
#include <memory>
#include <optional>
#include <string_view>

#include "ommgps/engine/engine_parameters.hpp"
#include "ommgps/engine/epoch_input.hpp"
#include "ommgps/engine/epoch_solution.hpp"
#include "ommgps/engine/trip_context.hpp"

namespace ommgps::engine {

// A post-processed (smoothed) epoch.
struct SmoothedEpoch {
  GpsTime time;
  geo::RoutePosition position;
  PositionSource source = PositionSource::odometer;  // gps: GNSS measurements used there
  EstimateState estimate;                            // the smoother's own accuracy
};
using SmoothedSink = std::function<void(const SmoothedEpoch&)>;

class Estimator {
 public:
  virtual ~Estimator() = default;
  // Epochs in increasing time (InputError otherwise).
  virtual EpochSolution push(const EpochInput& input) = 0;
  // The trip is over: the smoother delivers the epochs it still holds.
  virtual void finish() = 0;
};

std::string_view estimatorName(EstimatorKind kind);

// The estimator params.estimator names. smoothed may be empty: no post-processing then.
// InputError when a parameter is out of range.
std::unique_ptr<Estimator> makeEstimator(const TripContext& context, const EngineParameters& params,
                                         SmoothedSink smoothed);

}  // namespace ommgps::engine
