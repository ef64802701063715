#include "ommgps/simulation/beacons.hpp"

#include <algorithm>

namespace ommgps::sim {

std::vector<BeaconPass> placeBeacons(const BeaconOptions& o, double length_m,
                                     const Trajectory& trajectory, Rng& rng) {
  std::vector<BeaconPass> out;
  const int count = static_cast<int>(o.count);
  for (int b = 1; b <= count; ++b) {
    BeaconPass p;
    p.id = b;
    p.chainage_m = length_m * (b - 0.5) / count;
    p.passed_s = trajectory.timeAtChainage(p.chainage_m);
    p.detected_s = p.passed_s + std::max(0.0, rng.normal(o.latency_s, o.latency_sd_s));
    out.push_back(p);
  }
  return out;
}

}  // namespace ommgps::sim
