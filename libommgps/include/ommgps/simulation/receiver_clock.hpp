#pragma once
// A low-cost receiver's clock: a bias that runs off with the oscillator's frequency offset
// (itself wandering), stepped back by whole milliseconds when it grows too large, as such
// receivers do instead of steering.

#include <vector>

#include "ommgps/simulation/random.hpp"

namespace ommgps::sim {

struct ReceiverClockOptions {
  double initial_bias_max_s = 4e-4;  // s, |bias| at switch-on, uniform [R]
  double drift_max = 3e-7;           // s/s, |frequency offset| of the TCXO (0.3 ppm) [R]
  double drift_walk = 2e-10;         // s/s per sqrt(s), frequency random walk [R]
  double bias_walk_s = 2e-10;        // s per sqrt(s), phase random walk [R]
  double reset_threshold_s = 5e-4;   // s, |bias| that triggers a clock step [R]
  double reset_step_s = 1e-3;        // s, the step (1 ms, low-cost receivers) [R]
};

struct ReceiverClockSample {
  double bias_s = 0.0;  // s, receiver minus GPS time
  double drift = 0.0;   // s/s, the oscillator's frequency offset over the next second
};

// The clock at each of `epochs` epochs 1 s apart. The drift is the rate Doppler sees; the
// bias also walks (bias_walk_s) and steps (reset_step_s) beyond it.
std::vector<ReceiverClockSample> simulateReceiverClock(const ReceiverClockOptions& options,
                                                       int epochs, Rng& rng);

}  // namespace ommgps::sim
