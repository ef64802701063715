#pragma once
// The paper's loop behind the estimator seam: OmmgpsEngine for each epoch, exactly as it is,
// and the forward-backward odometer bridging as its post-processed track.

#include <optional>

#include "ommgps/engine/estimator.hpp"
#include "ommgps/engine/paper/odometer_bridging.hpp"
#include "ommgps/engine/paper/ommgps_engine.hpp"

namespace ommgps::engine {

class PaperEstimator final : public Estimator {
 public:
  PaperEstimator(const TripContext& context, const EngineParameters& params, SmoothedSink smoothed);

  EpochSolution push(const EpochInput& input) override;
  void finish() override;

 private:
  OmmgpsEngine engine_;
  std::optional<OdometerBridging> bridge_;  // with a sink only
};

}  // namespace ommgps::engine
