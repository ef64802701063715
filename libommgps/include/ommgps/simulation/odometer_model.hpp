#pragma once
// The bus's odometer: a cumulative pulse count logged at 1 Hz. The pulses per metre are a
// fixed constant, but the true scale C (truth metres per odometer metre, the factor
// OMMGPS calibrates) drifts during the trip with tyre load and wear; the wheel slips under
// hard braking; the count is quantised; samples may be missing.

#include <cstdint>
#include <vector>

#include "ommgps/simulation/random.hpp"
#include "ommgps/simulation/vehicle_motion.hpp"

namespace ommgps::sim {

struct OdometerOptions {
  double pulses_per_metre = 4.0;        // pulses/m, the sender's constant (scenario.json) [R]
  double scale_initial = 1.0;           // true C at departure [R]
  double scale_initial_sd = 0.01;       // spread of that C between trips (tyre pressure) [R]
  double scale_drift_per_hour = 0.03;   // change of C per hour of driving (tyres warming) [R]
  double scale_load_step_sd = 0.003;    // change of C at each standstill (passenger load) [R]
  double slip_deceleration_mps2 = 1.0;  // m/s^2, braking harder than this slips the wheel [R]
  double slip_fraction = 0.04;          // share of the distance the wheel misses while slipping [R]
  double missing_probability = 0.0;     // chance that a 1 Hz sample is not logged [R]
};

struct OdometerSample {
  double time_s = 0.0;      // since the trip start, whole seconds
  int64_t count = 0;        // cumulative pulses
  double true_scale = 1.0;  // C at this time
  bool logged = true;       // false where the sample is missing from the log
};

// One sample per whole second of the trajectory.
std::vector<OdometerSample> simulateOdometer(const OdometerOptions& options,
                                             const Trajectory& trajectory, Rng& rng);

}  // namespace ommgps::sim
