#include "ommgps/engine/estimator.hpp"

#include "ommgps/engine/paper/paper_estimator.hpp"
#include "ommgps/engine/tight/tight_estimator.hpp"

namespace ommgps::engine {

std::string_view estimatorName(EstimatorKind kind) {
  return kind == EstimatorKind::tight ? "tight" : "paper";
}

std::unique_ptr<Estimator> makeEstimator(const TripContext& context, const EngineParameters& params,
                                         SmoothedSink smoothed) {
  if (params.estimator == EstimatorKind::tight) {
    return std::make_unique<TightEstimator>(context, params, std::move(smoothed));
  }
  return std::make_unique<PaperEstimator>(context, params, std::move(smoothed));
}

}  // namespace ommgps::engine
