#pragma once
// A trip's route and parameters as a caller names them (the command line's --route, --layer,
// --shape-id ... --config, --param; the Python API's keywords), turned into the options of
// TripSetup and a run's parameters: one translation for every front end.

#include <string>
#include <vector>

#include "ommgps/io/run_parameters.hpp"
#include "ommgps/pipeline/trip_setup.hpp"

namespace ommgps::pipeline {

struct RouteRequest {
  std::string route;     // any line layer OGR reads, or a GTFS feed
  std::string layer;     // layer of the route file, where it holds several
  std::string shape_id;  // GTFS shape_id (implies crs "utm" unless crs is given)
  bool reverse = false;  // travel against the digitised direction
  std::string crs;       // projected CRS for the route, or "utm"; empty: the route's own
  std::string dtm;       // terrain raster, optional
  std::string geoid;     // auto | none | a constant N in m | a grid; empty: auto
  std::vector<std::string> proj_paths;  // extra folders where PROJ looks for grids
  std::vector<std::string> navigation;  // RINEX navigation files (RINEX mode)
};

// InputError for a geoid model that cannot be parsed.
TripSetupOptions setupOptions(const RouteRequest& request);

// The defaults, then the JSON config file (if any), then each "name=value" in order.
// InputError naming the parameter or the file for a bad one.
io::RunParameters runParameters(const std::string& config,
                                const std::vector<std::string>& assignments);

}  // namespace ommgps::pipeline
