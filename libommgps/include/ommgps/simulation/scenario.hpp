#pragma once
// Everything that defines a simulated trip: the preset, the seed, the start time and every
// model parameter, each settable by name ("vehicle.cruise_speed_mps=8") and all of them
// recorded in scenario.json so a trip can be reproduced byte for byte.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/simulation/atmosphere_errors.hpp"
#include "ommgps/simulation/beacons.hpp"
#include "ommgps/simulation/constellation.hpp"
#include "ommgps/simulation/odometer_model.hpp"
#include "ommgps/simulation/pseudorange_model.hpp"
#include "ommgps/simulation/receiver_clock.hpp"
#include "ommgps/simulation/urban_canyon.hpp"
#include "ommgps/simulation/vehicle_motion.hpp"

namespace ommgps::sim {

struct TripGeometry {
  double antenna_height_m = 4.0;    // m, antenna above the road (double-decker roof) [R] §7.8
  double route_offset_m = 5.0;      // m, the bus line left of the centre-line [P] §1.3
  double dtm_cell_m = 5.0;          // m, node spacing of the DTM written with the trip [R]
  double dtm_margin_m = 300.0;      // m, DTM extent beyond the route's bounding box [R]
  double synthetic_relief_m = 6.0;  // m, relief of the gentle DTM made when none is given [R]
  double synthetic_base_m = 25.0;   // m, mean height of that DTM (central London ODN) [R]
  // m, sigma of the written route line's lateral error from the centre-line the bus drives
  // beside (0: the exact line), and the distance over which that error stays [D].
  double published_error_m = 0.0;
  double published_error_length_m = 200.0;
};

struct ScenarioParameters {
  std::string preset = "london-canyon";
  uint64_t seed = 1;
  GpsTime start = GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0});  // GPST [R]
  TripGeometry geometry;
  VehicleOptions vehicle;
  OdometerOptions odometer;
  BeaconOptions beacons;
  CanyonOptions canyon;
  ConstellationOptions constellation;
  ReceiverOptions receiver;
  ReceiverClockOptions clock;
  AtmosphereOptions atmosphere;
};

std::vector<std::string> presetNames();  // open-sky, suburban, london-canyon
// InputError("preset", ...) naming the presets for an unknown name.
ScenarioParameters presetParameters(const std::string& preset);

struct NamedParameter {
  std::string name;  // "group.field"
  double* value;
};
// Every numeric parameter, by name, pointing into `p`.
std::vector<NamedParameter> parameterTable(ScenarioParameters& p);
// "name=value"; InputError("--param", ...) for an unknown name or a bad number.
void setParameter(ScenarioParameters& p, const std::string& assignment);
// The preset's parameters, then the seed and start where given, then each "name=value":
// what `ommgps simulate` and the Python API's simulate() ask for.
ScenarioParameters scenarioParameters(const std::string& preset, std::optional<uint64_t> seed,
                                      std::optional<GpsTime> start,
                                      const std::vector<std::string>& assignments);

// The systems written: GPS always, then Galileo and BeiDou where switched on
// (constellation.galileo, constellation.beidou; every preset has both, "G,E,C").
std::vector<gnss::System> simulatedSystems(const ScenarioParameters& p);
std::string systemsText(const ScenarioParameters& p);  // "G,E,C"
// A comma-separated list of G, E and C that holds G ("G" for GPS only); sets the two switches.
// InputError("--systems", ...) otherwise.
void setSystems(ScenarioParameters& p, const std::string& systems);

}  // namespace ommgps::sim
