#include "ommgps/engine/paper/paper_estimator.hpp"

namespace ommgps::engine {

PaperEstimator::PaperEstimator(const TripContext& context, const EngineParameters& params,
                               SmoothedSink smoothed)
    : engine_(context, params) {
  if (!smoothed) return;
  bridge_.emplace(context.route, [sink = std::move(smoothed)](const BridgedPosition& b) {
    sink({b.time, b.position, b.anchor ? PositionSource::gps : PositionSource::odometer, {}});
  });
}

EpochSolution PaperEstimator::push(const EpochInput& input) {
  EpochSolution e = engine_.push(input);
  if (bridge_) bridge_->add(e);
  return e;
}

void PaperEstimator::finish() {
  if (bridge_) bridge_->finish();
}

}  // namespace ommgps::engine
