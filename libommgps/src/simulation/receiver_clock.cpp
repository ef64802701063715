#include "ommgps/simulation/receiver_clock.hpp"

#include <cmath>

namespace ommgps::sim {

std::vector<ReceiverClockSample> simulateReceiverClock(const ReceiverClockOptions& o, int epochs,
                                                       Rng& rng) {
  std::vector<ReceiverClockSample> clock;
  double b = rng.uniform(-o.initial_bias_max_s, o.initial_bias_max_s);
  double drift = rng.uniform(-o.drift_max, o.drift_max);
  for (int k = 0; k < epochs; ++k) {
    if (std::fabs(b) > o.reset_threshold_s) b -= std::copysign(o.reset_step_s, b);
    drift += rng.normal(0.0, o.drift_walk);
    clock.push_back({b, drift});
    b += drift + rng.normal(0.0, o.bias_walk_s);
  }
  return clock;
}

}  // namespace ommgps::sim
