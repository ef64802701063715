#pragma once
// Post-processing mode, beyond the paper: once a trip is over, every stretch between two
// trusted GPS anchors (accepted epochs) is known at both ends, so the odometer distance in
// between is rescaled to close at both anchors (a forward-backward fit) instead of drifting
// from the first one with the causal factor. Before the first anchor the track is walked
// backwards from it; after the last one the causal positions stand.
//
// Streaming: epochs are buffered only between anchors, so memory is bounded by the longest
// GPS outage, not the trip.

#include <functional>
#include <optional>
#include <vector>

#include "ommgps/engine/epoch_solution.hpp"
#include "ommgps/geo/route.hpp"

namespace ommgps::engine {

struct BridgedPosition {
  GpsTime time;
  geo::RoutePosition position;
  bool anchor = false;  // an accepted epoch: the causal Ref'
};

class OdometerBridging {
 public:
  using Sink = std::function<void(const BridgedPosition&)>;
  // sink receives every epoch with a position, in time order, once its bridge is closed.
  OdometerBridging(const geo::Route& route, Sink sink);

  void add(const EpochSolution& epoch);
  void finish();  // flushes the epochs after the last anchor (their causal positions)

 private:
  struct Pending {
    GpsTime time;
    geo::RoutePosition causal;
    double odometer_m;  // cumulative since the last anchor
  };
  void closeBridge(const geo::RoutePosition& end, double end_odometer_m);

  const geo::Route& route_;
  Sink sink_;
  std::optional<geo::RoutePosition> last_anchor_;
  std::vector<Pending> pending_;  // cleared per bridge, its capacity kept: no allocation per epoch
  double odometer_m_ = 0.0;       // since the last anchor
  double factor_ = 1.0;           // last causal factor, for the stretch before the first anchor
};

}  // namespace ommgps::engine
