#include "ommgps/simulation/vehicle_motion.hpp"

#include <algorithm>
#include <cmath>

namespace ommgps::sim {
namespace {

constexpr double kArrivalTolerance = 1e-3;  // m: closer than this to a halt counts as there
constexpr double kHaltClearance = 30.0;     // m: random lights keep this far from other halts

double positiveNormal(Rng& rng, double mean, double sd, double min) {
  return std::max(min, rng.normal(mean, sd));
}

// The speed at the end of this step that puts the bus on the braking curve to a halt d
// ahead, v'^2 = v_h^2 + 2 b (d - (v + v') dt / 2), so that it never has to brake harder.
double speedOnBrakingCurve(double v_halt, double d, double v, const VehicleOptions& o) {
  const double b = o.braking_mps2, dt = o.step_s;
  const double c = v_halt * v_halt + 2.0 * b * d - b * v * dt;
  return c <= 0.0 ? 0.0 : 0.5 * (-b * dt + std::sqrt(b * b * dt * dt + 4.0 * c));
}

bool clearOf(const std::vector<Halt>& halts, double chainage) {
  return std::none_of(halts.begin(), halts.end(), [&](const Halt& h) {
    return std::fabs(h.chainage_m - chainage) < kHaltClearance;
  });
}

Halt lightHalt(const VehicleOptions& o, double chainage, bool is_turn, Rng& rng) {
  if (rng.chance(o.light_red_probability)) {
    return {chainage, 0.0, positiveNormal(rng, o.light_red_mean_s, o.light_red_sd_s, 1.0),
            HaltKind::TrafficLight};
  }
  return {chainage, is_turn ? o.turn_speed_mps : 1e9, 0.0, HaltKind::Turn};
}

}  // namespace

std::vector<Halt> planHalts(const VehicleOptions& o, double length_m,
                            const std::vector<double>& turn_chainages_m, Rng& rng) {
  std::vector<Halt> halts;
  const double end_clear = std::min(50.0, 0.2 * length_m);
  for (double s = positiveNormal(rng, o.stop_spacing_m, o.stop_spacing_sd_m, 50.0);
       s < length_m - end_clear;
       s += positiveNormal(rng, o.stop_spacing_m, o.stop_spacing_sd_m, 50.0)) {
    halts.push_back({s, 0.0, positiveNormal(rng, o.dwell_mean_s, o.dwell_sd_s, o.dwell_min_s),
                     HaltKind::BusStop});
  }
  for (const double s : turn_chainages_m) {
    if (s > end_clear && s < length_m - end_clear) halts.push_back(lightHalt(o, s, true, rng));
  }
  for (double s = positiveNormal(rng, o.light_spacing_m, 0.3 * o.light_spacing_m, 50.0);
       s < length_m - end_clear;
       s += positiveNormal(rng, o.light_spacing_m, 0.3 * o.light_spacing_m, 50.0)) {
    if (clearOf(halts, s)) halts.push_back(lightHalt(o, s, false, rng));
  }
  halts.push_back({length_m, 0.0, 0.0, HaltKind::RouteEnd});
  std::sort(halts.begin(), halts.end(),
            [](const Halt& a, const Halt& b) { return a.chainage_m < b.chainage_m; });
  return halts;
}

Trajectory::Trajectory(double step_s, std::vector<MotionSample> samples)
    : step_(step_s), samples_(std::move(samples)) {}

MotionSample Trajectory::at(double time_s) const {
  const double x = std::clamp(time_s / step_, 0.0, static_cast<double>(samples_.size() - 1));
  const size_t i = std::min(static_cast<size_t>(x), samples_.size() - 2);
  const double u = x - static_cast<double>(i);
  const MotionSample &a = samples_[i], &b = samples_[i + 1];
  return {time_s, a.chainage_m + u * (b.chainage_m - a.chainage_m),
          a.speed_mps + u * (b.speed_mps - a.speed_mps), b.acceleration_mps2};
}

double Trajectory::timeAtChainage(double chainage_m) const {
  const auto it =
      std::lower_bound(samples_.begin(), samples_.end(), chainage_m,
                       [](const MotionSample& m, double s) { return m.chainage_m < s; });
  if (it == samples_.begin()) return samples_.front().time_s;
  if (it == samples_.end()) return samples_.back().time_s;
  const MotionSample &a = *(it - 1), &b = *it;
  return a.time_s + (chainage_m - a.chainage_m) / (b.chainage_m - a.chainage_m) * step_;
}

Trajectory simulateMotion(const VehicleOptions& o, const std::vector<Halt>& halts, Rng& rng) {
  const auto draw_cruise = [&] {
    return positiveNormal(rng, o.cruise_speed_mps, o.cruise_speed_sd_mps, o.cruise_speed_min_mps);
  };
  std::vector<MotionSample> samples{{0.0, 0.0, 0.0, 0.0}};
  double s = 0.0, v = 0.0, cruise = draw_cruise();
  long dwell_steps = std::lround(o.initial_dwell_s / o.step_s);
  size_t next = 0;
  for (long n = 1; next < halts.size(); ++n) {
    double a = 0.0;
    if (dwell_steps > 0) {
      --dwell_steps;
    } else {
      double allowed = cruise;
      for (size_t j = next; j < halts.size(); ++j) {
        const double d = std::max(0.0, halts[j].chainage_m - s);
        if (d > cruise * cruise / (2.0 * o.braking_mps2) + 1.0) break;
        allowed = std::min(allowed, speedOnBrakingCurve(halts[j].speed_mps, d, v, o));
      }
      a = std::clamp((allowed - v) / o.step_s, -2.0 * o.braking_mps2, o.acceleration_mps2);
      double v_new = std::max(0.0, v + a * o.step_s);
      s += 0.5 * (v + v_new) * o.step_s;
      const Halt& h = halts[next];
      // The braking curve reaches the halt at a crawl; the last step stops there.
      if (h.speed_mps == 0.0 && h.chainage_m - s <= kArrivalTolerance) {
        s = h.chainage_m;
        v_new = 0.0;
        a = -v / o.step_s;
        dwell_steps = std::lround(h.dwell_s / o.step_s);
        cruise = draw_cruise();
        ++next;
      } else if (h.speed_mps > 0.0 && s >= h.chainage_m) {
        ++next;
      }
      v = v_new;
    }
    samples.push_back({static_cast<double>(n) * o.step_s, s, v, a});
  }
  return Trajectory(o.step_s, std::move(samples));
}

}  // namespace ommgps::sim
