#pragma once
// Roadside beacons: evenly spread along the route line, each detected when the bus passes
// it, a little late (detection latency).

#include <vector>

#include "ommgps/simulation/random.hpp"
#include "ommgps/simulation/vehicle_motion.hpp"

namespace ommgps::sim {

struct BeaconOptions {
  double count = 13;          // beacons on the route [P]
  double latency_s = 0.3;     // s, mean delay from passing to the logged detection [R]
  double latency_sd_s = 0.1;  // s, its spread (never negative) [R]
};

struct BeaconPass {
  int id = 0;               // 1..count along the route
  double chainage_m = 0.0;  // on the offset route line
  double passed_s = 0.0;    // true passing time since the trip start
  double detected_s = 0.0;  // logged detection time
};

// Beacon b (1-based) at chainage length_m * (b - 0.5) / count.
std::vector<BeaconPass> placeBeacons(const BeaconOptions& options, double length_m,
                                     const Trajectory& trajectory, Rng& rng);

}  // namespace ommgps::sim
