#include "ommgps/simulation/odometer_model.hpp"

#include <cmath>

namespace ommgps::sim {

std::vector<OdometerSample> simulateOdometer(const OdometerOptions& o, const Trajectory& trajectory,
                                             Rng& rng) {
  const auto& steps = trajectory.samples();
  const long per_second = std::lround(1.0 / trajectory.step());
  double scale = rng.normal(o.scale_initial, o.scale_initial_sd);
  double pulses = 0.0;
  std::vector<OdometerSample> out{{0.0, 0, scale, !rng.chance(o.missing_probability)}};
  for (size_t i = 1; i < steps.size(); ++i) {
    const MotionSample &prev = steps[i - 1], &cur = steps[i];
    if (prev.speed_mps == 0.0 && cur.speed_mps > 0.0)
      scale += rng.normal(0.0, o.scale_load_step_sd);
    scale += o.scale_drift_per_hour * trajectory.step() / 3600.0;
    const bool slipping = cur.acceleration_mps2 < -o.slip_deceleration_mps2;
    const double seen =
        (cur.chainage_m - prev.chainage_m) * (slipping ? 1.0 - o.slip_fraction : 1.0);
    pulses += o.pulses_per_metre * seen / scale;
    if (static_cast<long>(i) % per_second == 0) {
      out.push_back({cur.time_s, static_cast<int64_t>(std::floor(pulses)), scale,
                     !rng.chance(o.missing_probability)});
    }
  }
  return out;
}

}  // namespace ommgps::sim
