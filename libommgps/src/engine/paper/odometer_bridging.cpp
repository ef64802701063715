#include "ommgps/engine/paper/odometer_bridging.hpp"

namespace ommgps::engine {

OdometerBridging::OdometerBridging(const geo::Route& route, Sink sink)
    : route_(route), sink_(std::move(sink)) {}

void OdometerBridging::add(const EpochSolution& e) {
  odometer_m_ += std::max(0.0, e.dd_m.value_or(0.0));
  factor_ = e.calibration.factor;
  if (!e.position) return;
  if (e.accepted && e.ref_adjusted) {
    closeBridge(*e.ref_adjusted, odometer_m_);
    sink_({e.time, *e.ref_adjusted, true});
    last_anchor_ = e.ref_adjusted;
    odometer_m_ = 0.0;
    return;
  }
  pending_.push_back({e.time, *e.position, odometer_m_});
}

// The pending epochs lie between the last anchor (odometer 0) and `end` (end_odometer_m):
// chainage is interpolated in odometer distance, so the fit closes at both ends. Before any
// anchor they are walked back from `end` with the causal factor.
void OdometerBridging::closeBridge(const geo::RoutePosition& end, double end_odometer_m) {
  for (const Pending& p : pending_) {
    double s3 = 0.0;
    if (last_anchor_ && end_odometer_m > 1e-6) {
      s3 = last_anchor_->s3 + (end.s3 - last_anchor_->s3) * (p.odometer_m / end_odometer_m);
    } else if (last_anchor_) {
      s3 = last_anchor_->s3;  // stationary between the anchors
    } else {
      s3 = end.s3 - factor_ * (end_odometer_m - p.odometer_m);
    }
    sink_({p.time, route_.atChainage3d(s3), false});
  }
  pending_.clear();
}

void OdometerBridging::finish() {
  for (const Pending& p : pending_) sink_({p.time, p.causal, false});
  pending_.clear();
}

}  // namespace ommgps::engine
