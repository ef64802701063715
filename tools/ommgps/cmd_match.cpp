// ommgps match: map-matched GPS accuracy and odometer positioning of one trip (OMMGPS).
#include <iostream>

#include "commands.hpp"
#include "ommgps/pipeline/match_report.hpp"
#include "trip_options.hpp"

namespace ommgps::cli {
namespace {

std::vector<OptionSpec> specs() {
  auto s = routeOptionSpecs();
  const std::vector<OptionSpec> trip = {
      {"obs", "OBS", "RINEX observation file (2.x/3.x, .gz, Hatanaka)"},
      {"nav", "NAV", "RINEX navigation file", true},
      {"fixes", "FIXES",
       "GPS-derived fixes instead of RINEX: NMEA, CSV (time,lat,lon) or a point layer"},
      {"fix-time-field", "NAME",
       "time field of a fixes point layer (default time): date-time, ISO text or POSIX seconds"},
      {"odometer", "ODO.csv", "odometer: time plus distance_m (metres) or count (pulses)"},
      {"pulses-per-metre", "N", "pulses per metre of a count odometer"},
      {"beacons", "BEACONS.csv", "beacons id,time,x,y (route CRS): accuracy at the beacons"},
      {"truth", "TRUTH.csv", "truth trajectory time,x,y[,z] (route CRS): per-epoch errors"},
      {"out", "OUT",
       "output .gpkg (positions, raw_fixes, postprocessed, beacons, satellites) or .csv"},
      {"report", "REPORT.json", "write the statistics as JSON"},
      {"no-postprocess", "", "skip the post-processing (tight's smoother, the paper's bridging)"},
      {"quiet", "", "print nothing but errors"},
  };
  s.insert(s.end(), trip.begin(), trip.end());
  const auto p = parameterOptionSpecs();
  s.insert(s.end(), p.begin(), p.end());
  return s;
}

int runMatch(int argc, char** argv) {
  const auto options = specs();
  const CliArgs args(options, argc, argv);
  if (args.helpRequested()) {
    std::cout << "Usage: ommgps match --route ROUTE [--shape-id ID] [--dtm DTM] (--obs OBS --nav "
                 "NAV... | --fixes FIXES) [--odometer ODO.csv] [--beacons BEACONS.csv] [--truth "
                 "TRUTH.csv] "
                 "[--config FILE] [--param name=value...] --out OUT.gpkg|OUT.csv "
                 "[--report REPORT.json]\n\n"
                 "Positions the vehicle on the route every epoch from GPS and its odometer, and "
                 "tells which GPS fixes were accurate (Taylor et al. 2006). The paper's loop "
                 "needs the odometer; the tight estimator (--param estimator=tight) runs "
                 "without one.\n\n"
              << CliArgs::describe(options);
    return 0;
  }
  const bool rinex = args.has("obs");
  if (rinex == args.has("fixes")) throw UsageError("give either --obs with --nav, or --fixes");
  if (rinex && !args.has("nav")) throw UsageError("--obs needs at least one --nav");
  const io::RunParameters params = runParameters(args);
  pipeline::TripSetupOptions setup_options = setupOptions(args);
  const pipeline::TripSetup setup(setup_options, params.engine.route);

  pipeline::TripRunOptions run;
  run.streams.observations = args.get("obs").value_or("");
  run.streams.fixes = args.get("fixes").value_or("");
  run.streams.fix_time_field = args.get("fix-time-field").value_or("time");
  run.streams.odometer = args.get("odometer").value_or("");
  run.streams.pulses_per_metre = args.number("pulses-per-metre", 0.0);
  run.beacons = args.get("beacons").value_or("");
  run.truth = args.get("truth").value_or("");
  run.output = args.require("out");
  run.postprocess = !args.has("no-postprocess");
  const pipeline::TripRunReport report = runWithProgress(setup, run, params, args.has("quiet"));
  if (const auto path = args.get("report")) pipeline::writeReportJson(*path, report, params);
  if (!args.has("quiet")) std::cout << "wrote " << run.output << "\n";
  return 0;
}

const CommandRegistrar kRegistered{{"match", "match a trip to its route (OMMGPS)", runMatch}};

}  // namespace
}  // namespace ommgps::cli
