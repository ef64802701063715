#include "trip_options.hpp"

#include <iostream>
#include <optional>

#include "ommgps/pipeline/match_report.hpp"
#include "progress.hpp"

namespace ommgps::cli {

std::vector<OptionSpec> routeOptionSpecs() {
  return {
      {"route", "ROUTE",
       "route centre-line: any line layer OGR reads, or a GTFS feed (folder/zip)"},
      {"layer", "NAME", "layer of the route file, where it holds several"},
      {"shape-id", "ID", "GTFS shape_id of the route (with a GTFS --route)"},
      {"reverse", "", "travel against the digitised direction of the route"},
      {"crs", "CRS", "projected CRS for the route (EPSG:27700, WKT, 'utm' for the UTM zone)"},
      {"dtm", "DTM", "terrain raster (any GDAL format and CRS), orthometric heights"},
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
  pipeline::TripSetupOptions o;
  o.route = route_required ? args.require("route") : args.get("route").value_or("");
  o.route_options.layer = args.get("layer").value_or("");
  o.route_options.shape_id = args.get("shape-id").value_or("");
  o.route_options.reverse = args.has("reverse");
  o.route_options.crs = args.get("crs").value_or("");
  if (!o.route_options.shape_id.empty() && o.route_options.crs.empty()) o.route_options.crs = "utm";
  o.dtm = args.get("dtm").value_or("");
  if (const auto g = args.get("geoid")) o.frames.geoid = geo::GeoidModel::parse(*g);
  o.frames.search_paths = args.all("proj-path");
  return o;
}

io::RunParameters runParameters(const CliArgs& args) {
  io::RunParameters p;
  const io::ParameterRegistry registry;
  if (const auto config = args.get("config")) registry.applyConfig(p, *config);
  for (const auto& a : args.all("param")) registry.assign(p, a);
  return p;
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
