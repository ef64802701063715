#include "trip_options.hpp"

#include <iostream>
#include <optional>

#include "ommgps/pipeline/match_report.hpp"
#include "ommgps/pipeline/trip_request.hpp"
#include "progress.hpp"

namespace ommgps::cli {

std::vector<OptionSpec> routeOptionSpecs() {
  return {
      {"route", "ROUTE",
       "route centre-line: any line layer OGR reads, or a GTFS feed (folder/zip)"},
      {"layer", "NAME", "layer of the route file, where it holds several"},
      {"shape-id", "ID", "GTFS shape_id of the route (needed where the feed has more than one)"},
      {"reverse", "", "travel against the digitised direction of the route"},
      {"crs", "CRS", "projected CRS for the route (EPSG:27700, WKT, 'utm' for the UTM zone)"},
      {"dtm", "DTM", "terrain raster (any GDAL format and CRS), orthometric heights; optional"},
      {"geoid", "MODEL", "auto | none | a constant N in m | a grid (uk_os_OSGM15_GB.tif ...)"},
      {"proj-path", "DIR", "extra folder where PROJ looks for geoid and datum grids", true},
  };
}

std::vector<OptionSpec> parameterOptionSpecs() {
  return {
      {"config", "FILE", "JSON object of parameter: value pairs (see 'ommgps params')"},
      {"param", "NAME=VALUE", "set one parameter (after --config; see 'ommgps params')", true},
  };
}

pipeline::TripSetupOptions setupOptions(const CliArgs& args, bool route_required) {
  pipeline::RouteRequest r;
  r.route = route_required ? args.require("route") : args.get("route").value_or("");
  r.layer = args.get("layer").value_or("");
  r.shape_id = args.get("shape-id").value_or("");
  r.reverse = args.has("reverse");
  r.crs = args.get("crs").value_or("");
  r.dtm = args.get("dtm").value_or("");
  r.geoid = args.get("geoid").value_or("");
  r.proj_paths = args.all("proj-path");
  r.navigation = args.all("nav");
  return pipeline::setupOptions(r);
}

io::RunParameters runParameters(const CliArgs& args) {
  return pipeline::runParameters(args.get("config").value_or(""), args.all("param"));
}

pipeline::TripRunReport runWithProgress(const pipeline::TripSetup& setup,
                                        const pipeline::TripRunOptions& options,
                                        const io::RunParameters& params, bool quiet) {
  std::optional<pipeline::TripRunReport> report;
  {
    Progress line(quiet);
    const auto progress = [&](long n, const engine::EpochSolution& e) {
      if (n % Progress::kCountStep == 0) {
        line.count(n, e.time.iso(0) + "  " + std::string(engine::sourceName(e.source)));
      }
      return true;
    };
    report = pipeline::runTrip(setup, options, params, progress);
  }
  if (!quiet) {
    for (const auto& note : report->notes) std::cout << "note: " << note << "\n";
    if (!report->defects.empty()) std::cout << "skipped: " << report->defects.summary() << "\n";
    std::cout << pipeline::paperTables(*report);
  }
  return *report;
}

}  // namespace ommgps::cli
