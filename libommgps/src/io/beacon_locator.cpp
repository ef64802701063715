#include "ommgps/io/beacon_locator.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

#include "ommgps/core/input_error.hpp"

namespace ommgps::io {

BeaconLocator::BeaconLocator(std::vector<BeaconDetection> detections, std::string source)
    : source_(std::move(source)),
      detections_(std::move(detections)),
      s_pred_(detections_.size()),
      order_(detections_.size()) {
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return detections_[a].time < detections_[b].time;
  });
}

void BeaconLocator::add(const evaluation::TrackEpoch& e) {
  for (; next_ < order_.size() && !(e.t < detections_[order_[next_]].time); ++next_) {
    s_pred_[order_[next_]] = e.chainage_m;
  }
}

std::vector<evaluation::Beacon> BeaconLocator::detections() const {
  std::vector<evaluation::Beacon> out;
  for (const auto& b : detections_) out.push_back({b.id, b.time, Vec2::Zero(), 0.0, {}});
  return out;
}

std::vector<evaluation::Beacon> BeaconLocator::locate(const geo::Route& route,
                                                      const geo::RouteParameters& rp) const {
  std::vector<evaluation::Beacon> out;
  for (std::size_t i = 0; i < detections_.size(); ++i) {
    const BeaconDetection& b = detections_[i];
    const auto& s_pred = s_pred_[i];
    geo::Snap snap =
        route.snap(b.position, s_pred ? rp.windowAround(*s_pred) : geo::ChainageWindow{}, s_pred);
    if (snap.distance > rp.beacon_max_offset_m) snap = route.snap(b.position);  // track far off
    if (snap.distance > rp.beacon_max_offset_m) {
      throw InputError(source_, b.line,
                       "beacon '" + b.id + "' is " + std::to_string(snap.distance) +
                           " m from the route line: expected at most " +
                           std::to_string(rp.beacon_max_offset_m) + " m (wrong CRS or route?)");
    }
    out.push_back({b.id, b.time, snap.at.point, snap.at.s2, snap.tangent});
  }
  return out;
}

}  // namespace ommgps::io
