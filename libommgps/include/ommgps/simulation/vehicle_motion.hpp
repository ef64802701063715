#pragma once
// The bus along its route, as chainage against time: bus stops with dwell, traffic-light
// halts, slow turns, and acceleration and braking limits. Positions come later from the
// route line; this part is one-dimensional.

#include <vector>

#include "ommgps/simulation/random.hpp"

namespace ommgps::sim {

struct VehicleOptions {
  double cruise_speed_mps = 9.0;       // m/s, mean free speed between halts (32 km/h) [R]
  double cruise_speed_sd_mps = 1.5;    // m/s, spread of that speed from stretch to stretch [R]
  double cruise_speed_min_mps = 4.0;   // m/s, slowest free speed (queueing traffic) [R]
  double acceleration_mps2 = 1.0;      // m/s^2, pulling away (laden double-decker) [R]
  double braking_mps2 = 1.3;           // m/s^2, service braking [R]
  double stop_spacing_m = 350.0;       // m, mean distance between bus stops [R]
  double stop_spacing_sd_m = 60.0;     // m [R]
  double dwell_mean_s = 25.0;          // s, mean dwell at a stop [R]
  double dwell_sd_s = 10.0;            // s [R]
  double dwell_min_s = 8.0;            // s [R]
  double light_spacing_m = 280.0;      // m, mean distance between signalled junctions [R]
  double light_red_probability = 0.5;  // chance that a light halts the bus [R]
  double light_red_mean_s = 25.0;      // s, mean wait at a red light [R]
  double light_red_sd_s = 12.0;        // s [R]
  double turn_angle_deg = 45.0;        // deg, heading change that makes a vertex a turn [R]
  double turn_speed_mps = 4.0;         // m/s, speed through such a turn [R]
  double initial_dwell_s = 10.0;       // s, standing at the first stop before departure [R]
  double step_s = 0.05;                // s, integration step (divides 1 s) [R]
};

enum class HaltKind { BusStop, TrafficLight, Turn, RouteEnd };

// A point of the route where the bus must be at or below a speed, and may wait there.
struct Halt {
  double chainage_m = 0.0;
  double speed_mps = 0.0;  // the speed to be at or below when passing
  double dwell_s = 0.0;    // stationary wait (speed 0 only)
  HaltKind kind = HaltKind::BusStop;
};

struct MotionSample {
  double time_s = 0.0;  // since the start of the trip
  double chainage_m = 0.0;
  double speed_mps = 0.0;
  double acceleration_mps2 = 0.0;
};

// Bus stops, lights and turns along [0, length_m], sorted by chainage. turn_chainages_m
// are the route vertices sharper than turn_angle_deg (signalled junctions).
std::vector<Halt> planHalts(const VehicleOptions& options, double length_m,
                            const std::vector<double>& turn_chainages_m, Rng& rng);

// The motion sampled every step_s, from standing at chainage 0 to standing at length_m.
class Trajectory {
 public:
  Trajectory(double step_s, std::vector<MotionSample> samples);

  double duration() const { return samples_.back().time_s; }
  double step() const { return step_; }
  const std::vector<MotionSample>& samples() const { return samples_; }
  MotionSample at(double time_s) const;            // linear between steps, clamped to the trip
  double timeAtChainage(double chainage_m) const;  // first time the bus reaches it

 private:
  double step_;
  std::vector<MotionSample> samples_;
};

// The halts must end with the RouteEnd that planHalts puts last.
Trajectory simulateMotion(const VehicleOptions& options, const std::vector<Halt>& halts, Rng& rng);

}  // namespace ommgps::sim
