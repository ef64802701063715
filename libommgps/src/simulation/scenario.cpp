#include "ommgps/simulation/scenario.hpp"

#include <algorithm>
#include <cstdlib>

#include "ommgps/core/input_error.hpp"

namespace ommgps::sim {
namespace {

void openSky(ScenarioParameters& p) {
  p.canyon.wall_height_mean_m = p.canyon.wall_height_sd_m = p.canyon.wall_height_min_m = 0.0;
  p.canyon.street_height_sd_m = 0.0;
  p.receiver.multipath_los_m = 0.5;
}

void suburban(ScenarioParameters& p) {
  CanyonOptions& c = p.canyon;
  c.wall_height_mean_m = 9.0, c.wall_height_sd_m = 2.0, c.wall_height_min_m = 4.0;
  c.street_height_sd_m = 2.0, c.street_setback_sd_m = 2.0;
  c.setback_mean_m = 15.0, c.setback_sd_m = 2.0, c.setback_min_m = 8.0;
  c.block_length_mean_m = 35.0, c.block_length_sd_m = 15.0;
  c.side_street_probability = 0.6, c.junction_gap_m = 10.0;
  p.receiver.multipath_los_m = 1.2;
  p.receiver.nlos_diffuse_mean_m = 5.0;
}

}  // namespace

std::vector<std::string> presetNames() {
  return {"open-sky", "suburban", "london-canyon"};
}

ScenarioParameters presetParameters(const std::string& preset) {
  ScenarioParameters p;
  p.preset = preset;
  if (preset == "open-sky") {
    openSky(p);
  } else if (preset == "suburban") {
    suburban(p);
  } else if (preset != "london-canyon") {
    throw InputError(
        "preset", "unknown preset '" + preset + "': expected open-sky, suburban or london-canyon");
  }
  return p;
}

#define OMMGPS_PARAM(group, field)    \
  NamedParameter {                    \
#group "." #field, &p.group.field \
  }

std::vector<NamedParameter> parameterTable(ScenarioParameters& p) {
  return {
      OMMGPS_PARAM(geometry, antenna_height_m),
      OMMGPS_PARAM(geometry, route_offset_m),
      OMMGPS_PARAM(geometry, dtm_cell_m),
      OMMGPS_PARAM(geometry, dtm_margin_m),
      OMMGPS_PARAM(geometry, synthetic_relief_m),
      OMMGPS_PARAM(geometry, synthetic_base_m),
      OMMGPS_PARAM(geometry, published_error_m),
      OMMGPS_PARAM(geometry, published_error_length_m),
      OMMGPS_PARAM(vehicle, cruise_speed_mps),
      OMMGPS_PARAM(vehicle, cruise_speed_sd_mps),
      OMMGPS_PARAM(vehicle, cruise_speed_min_mps),
      OMMGPS_PARAM(vehicle, acceleration_mps2),
      OMMGPS_PARAM(vehicle, braking_mps2),
      OMMGPS_PARAM(vehicle, stop_spacing_m),
      OMMGPS_PARAM(vehicle, stop_spacing_sd_m),
      OMMGPS_PARAM(vehicle, dwell_mean_s),
      OMMGPS_PARAM(vehicle, dwell_sd_s),
      OMMGPS_PARAM(vehicle, dwell_min_s),
      OMMGPS_PARAM(vehicle, light_spacing_m),
      OMMGPS_PARAM(vehicle, light_red_probability),
      OMMGPS_PARAM(vehicle, light_red_mean_s),
      OMMGPS_PARAM(vehicle, light_red_sd_s),
      OMMGPS_PARAM(vehicle, turn_angle_deg),
      OMMGPS_PARAM(vehicle, turn_speed_mps),
      OMMGPS_PARAM(vehicle, initial_dwell_s),
      OMMGPS_PARAM(vehicle, step_s),
      OMMGPS_PARAM(odometer, pulses_per_metre),
      OMMGPS_PARAM(odometer, scale_initial),
      OMMGPS_PARAM(odometer, scale_initial_sd),
      OMMGPS_PARAM(odometer, scale_drift_per_hour),
      OMMGPS_PARAM(odometer, scale_load_step_sd),
      OMMGPS_PARAM(odometer, slip_deceleration_mps2),
      OMMGPS_PARAM(odometer, slip_fraction),
      OMMGPS_PARAM(odometer, missing_probability),
      OMMGPS_PARAM(beacons, count),
      OMMGPS_PARAM(beacons, latency_s),
      OMMGPS_PARAM(beacons, latency_sd_s),
      OMMGPS_PARAM(canyon, wall_height_mean_m),
      OMMGPS_PARAM(canyon, wall_height_sd_m),
      OMMGPS_PARAM(canyon, wall_height_min_m),
      OMMGPS_PARAM(canyon, setback_mean_m),
      OMMGPS_PARAM(canyon, setback_sd_m),
      OMMGPS_PARAM(canyon, setback_min_m),
      OMMGPS_PARAM(canyon, block_length_mean_m),
      OMMGPS_PARAM(canyon, block_length_sd_m),
      OMMGPS_PARAM(canyon, block_length_min_m),
      OMMGPS_PARAM(canyon, side_street_probability),
      OMMGPS_PARAM(canyon, junction_gap_m),
      OMMGPS_PARAM(canyon, reflections),
      OMMGPS_PARAM(canyon, street_height_sd_m),
      OMMGPS_PARAM(canyon, street_setback_sd_m),
      OMMGPS_PARAM(constellation, gps_satellites),
      OMMGPS_PARAM(constellation, gps_interval_s),
      OMMGPS_PARAM(constellation, galileo),
      OMMGPS_PARAM(constellation, galileo_satellites),
      OMMGPS_PARAM(constellation, galileo_interval_s),
      OMMGPS_PARAM(constellation, beidou),
      OMMGPS_PARAM(constellation, beidou_satellites),
      OMMGPS_PARAM(constellation, beidou_interval_s),
      OMMGPS_PARAM(constellation, clock_bias_max_s),
      OMMGPS_PARAM(constellation, clock_drift_max),
      OMMGPS_PARAM(constellation, group_delay_max_s),
      OMMGPS_PARAM(constellation, accuracy_m),
      OMMGPS_PARAM(receiver, elevation_min_deg),
      OMMGPS_PARAM(receiver, cn0_zenith_dbhz),
      OMMGPS_PARAM(receiver, cn0_horizon_dbhz),
      OMMGPS_PARAM(receiver, cn0_nlos_loss_db),
      OMMGPS_PARAM(receiver, cn0_sd_db),
      OMMGPS_PARAM(receiver, cn0_track_min_dbhz),
      OMMGPS_PARAM(receiver, code_sigma_45dbhz_m),
      OMMGPS_PARAM(receiver, multipath_los_m),
      OMMGPS_PARAM(receiver, multipath_time_s),
      OMMGPS_PARAM(receiver, nlos_diffuse_mean_m),
      OMMGPS_PARAM(receiver, doppler_sigma_45dbhz_mps),
      OMMGPS_PARAM(receiver, doppler_nlos_sigma_mps),
      OMMGPS_PARAM(receiver, phase_sigma_45dbhz_m),
      OMMGPS_PARAM(clock, initial_bias_max_s),
      OMMGPS_PARAM(clock, drift_max),
      OMMGPS_PARAM(clock, drift_walk),
      OMMGPS_PARAM(clock, bias_walk_s),
      OMMGPS_PARAM(clock, reset_threshold_s),
      OMMGPS_PARAM(clock, reset_step_s),
      OMMGPS_PARAM(atmosphere, iono_scale_mean),
      OMMGPS_PARAM(atmosphere, iono_scale_sd),
      OMMGPS_PARAM(atmosphere, iono_residual_sd_m),
      OMMGPS_PARAM(atmosphere, iono_residual_time_s),
      OMMGPS_PARAM(atmosphere, humidity_min),
      OMMGPS_PARAM(atmosphere, humidity_max),
      OMMGPS_PARAM(atmosphere, tropo_scale_sd),
  };
}

#undef OMMGPS_PARAM

void setParameter(ScenarioParameters& p, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) {
    throw InputError("--param", "'" + assignment + "': expected name=value");
  }
  const std::string name = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') {
    throw InputError("--param", "'" + assignment + "': the value is not a number");
  }
  for (const auto& entry : parameterTable(p)) {
    if (entry.name == name) {
      *entry.value = value;
      return;
    }
  }
  throw InputError("--param",
                   "unknown parameter '" + name + "' (ommgps simulate --help lists them)");
}

std::vector<gnss::System> simulatedSystems(const ScenarioParameters& p) {
  std::vector<gnss::System> systems{gnss::System::Gps};
  if (p.constellation.galileo > 0.5) systems.push_back(gnss::System::Galileo);
  if (p.constellation.beidou > 0.5) systems.push_back(gnss::System::Beidou);
  return systems;
}

std::string systemsText(const ScenarioParameters& p) {
  std::string text;
  for (const gnss::System s : simulatedSystems(p)) {
    text += (text.empty() ? "" : ",") + std::string(1, static_cast<char>(s));
  }
  return text;
}

void setSystems(ScenarioParameters& p, const std::string& systems) {
  bool gps = false, galileo = false, beidou = false;
  for (size_t at = 0; at <= systems.size();) {
    const size_t comma = std::min(systems.find(',', at), systems.size());
    const std::string item = systems.substr(at, comma - at);
    bool* flag = item == "G" ? &gps : item == "E" ? &galileo : item == "C" ? &beidou : nullptr;
    if (!flag || *flag) {
      throw InputError("--systems", "'" + systems +
                                        "': expected a list of G, E and C, each once, with G "
                                        "(e.g. G,E,C or G)");
    }
    *flag = true;
    at = comma + 1;
  }
  if (!gps) throw InputError("--systems", "'" + systems + "': GPS (G) is always simulated");
  p.constellation.galileo = galileo ? 1.0 : 0.0;
  p.constellation.beidou = beidou ? 1.0 : 0.0;
}

ScenarioParameters scenarioParameters(const std::string& preset, std::optional<uint64_t> seed,
                                      std::optional<GpsTime> start,
                                      const std::vector<std::string>& assignments) {
  ScenarioParameters p = presetParameters(preset);
  if (seed) p.seed = *seed;
  if (start) p.start = *start;
  for (const auto& assignment : assignments) setParameter(p, assignment);
  return p;
}

}  // namespace ommgps::sim
