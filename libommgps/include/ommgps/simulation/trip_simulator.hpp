#pragma once
// A whole simulated trip on a route, written as the files a real bus would give: the route
// (GeoPackage), the DTM used (GeoTIFF, route CRS), RINEX 3 observations and navigation, the
// odometer, beacons and truth CSVs, and scenario.json with every parameter and the seed.

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "ommgps/io/route_source.hpp"
#include "ommgps/simulation/scenario.hpp"

namespace ommgps::sim {

struct TripFiles {
  static constexpr const char* kRoute = "route.gpkg";
  static constexpr const char* kDtm = "dtm.tif";
  static constexpr const char* kObservations = "observations.rnx";
  static constexpr const char* kNavigation = "navigation.rnx";
  static constexpr const char* kOdometer = "odometer.csv";
  static constexpr const char* kBeacons = "beacons.csv";
  static constexpr const char* kTruth = "truth.csv";
  static constexpr const char* kScenario = "scenario.json";
};

// What the trip was like, from the simulator's own truth (also in scenario.json).
struct TripSummary {
  int epochs = 0;
  double route_length_m = 0.0;  // offset route line, 3D
  double duration_s = 0.0;
  int bus_stops = 0, red_lights = 0;
  double share_epochs_4_above_15 = 0.0;  // epochs with >= 4 tracked satellites above 15 deg
  double mean_tracked_above_15 = 0.0;
  std::map<gnss::System, double> mean_tracked_above_15_by_system;  // every system written
  double share_nlos_above_15 = 0.0;  // of the tracked satellites above 15 deg
  // Of the line-of-sight satellites above 15 deg, those within 30 deg of the street's axis
  // (either way): a third in an open sky, more where the walls leave the street open.
  double share_los_along_street_above_15 = 0.0;
  double odometer_scale_min = 0.0, odometer_scale_max = 0.0;
};

// dtm: a DTM to sample onto the trip's grid (any CRS GDAL and PROJ read); without one a
// gentle synthetic DTM is made. Throws InputError for bad inputs.
TripSummary simulateTrip(const ScenarioParameters& parameters, const io::RouteLine& route,
                         const std::optional<std::string>& dtm, const std::filesystem::path& out);

}  // namespace ommgps::sim
