// ommgps demo: the README's main job. Simulates the bundled sample trip (a London bus in an
// urban canyon), matches it with OMMGPS, prints the paper-style tables and writes a
// GeoPackage to open in QGIS.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "ommgps/pipeline/match_report.hpp"
#include "ommgps/simulation/trip_simulator.hpp"
#include "trip_options.hpp"

namespace ommgps::cli {
namespace {

namespace fs = std::filesystem;

std::vector<OptionSpec> specs() {
  return {
      {"route", "ROUTE", "route to simulate on (default: the bundled data/sample-route.geojson)"},
      {"dtm", "DTM", "DTM of the route (default: the bundled data/sample-dtm.tif)"},
      {"out", "DIR",
       "output folder (default out/): trip files in DIR/sample-trip/, results "
       "in DIR/sample-match.gpkg and DIR/sample-report.json"},
      {"preset", "NAME", "open-sky | suburban | london-canyon (default london-canyon)"},
      {"seed", "N", "simulation seed (default 1)"},
      {"param", "NAME=VALUE", "an OMMGPS parameter for the match (see 'ommgps params')", true},
  };
}

// The sample data installed beside the executable (<prefix>/bin/ommgps and
// <prefix>/share/ommgps), wherever the package was unpacked; empty if unknown.
fs::path besideExecutable() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path().parent_path() / "share" / "ommgps";
}

// The bundled sample data: installed relative to the executable, else in the source tree of
// a build folder's executable, else under the compiled-in install prefix.
fs::path bundled(const std::string& name) {
  for (const fs::path& dir :
       {besideExecutable(), fs::path(OMMGPS_SOURCE_DATA), fs::path(OMMGPS_INSTALLED_DATA)}) {
    if (!dir.empty() && fs::exists(dir / name)) return dir / name;
  }
  return fs::path(OMMGPS_SOURCE_DATA) / name;
}

int runDemo(int argc, char** argv) {
  const auto options = specs();
  const CliArgs args(options, argc, argv);
  if (args.helpRequested()) {
    std::cout << "Usage: ommgps demo [--out DIR] [--preset NAME] [--seed N]\n\n"
              << CliArgs::describe(options);
    return 0;
  }
  const fs::path out = args.get("out").value_or("out");
  const std::string route = args.get("route").value_or(bundled("sample-route.geojson").string());
  const std::string dtm = args.get("dtm").value_or(bundled("sample-dtm.tif").string());

  auto scenario = sim::presetParameters(args.get("preset").value_or("london-canyon"));
  if (const auto seed = args.get("seed")) scenario.seed = std::stoull(*seed);
  const fs::path trip = out / "sample-trip";
  std::cout << "Simulating a " << scenario.preset << " bus trip on " << route << " (seed "
            << scenario.seed << ") into " << trip.string() << "\n";
  const auto summary = sim::simulateTrip(scenario, io::readRouteLine(route, {}), dtm, trip);
  std::cout << "  " << summary.epochs << " epochs, " << summary.route_length_m << " m, "
            << summary.bus_stops << " stops; epochs with >= 4 satellites above 15 deg: "
            << 100.0 * summary.share_epochs_4_above_15 << " %\n\n";

  io::RunParameters params;
  const io::ParameterRegistry registry;
  for (const auto& a : args.all("param")) registry.assign(params, a);
  pipeline::TripSetupOptions setup_options;
  setup_options.route = (trip / sim::TripFiles::kRoute).string();
  setup_options.dtm = (trip / sim::TripFiles::kDtm).string();
  setup_options.navigation = {(trip / sim::TripFiles::kNavigation).string()};
  const pipeline::TripSetup setup(setup_options, params.engine.route);

  pipeline::TripRunOptions run;
  run.streams.observations = (trip / sim::TripFiles::kObservations).string();
  run.streams.odometer = (trip / sim::TripFiles::kOdometer).string();
  run.streams.pulses_per_metre = scenario.odometer.pulses_per_metre;
  run.beacons = (trip / sim::TripFiles::kBeacons).string();
  run.truth = (trip / sim::TripFiles::kTruth).string();

  // Both estimators on the same trip: the paper's loop beside the tight estimator, the
  // default's outputs as sample-match.gpkg, the other's with its name.
  std::vector<std::pair<std::string, pipeline::TripRunReport>> reports;
  for (const auto kind : {engine::EstimatorKind::paper, engine::EstimatorKind::tight}) {
    io::RunParameters p = params;
    p.engine.estimator = kind;
    const std::string name(engine::estimatorName(kind));
    const bool chosen = kind == params.engine.estimator;
    run.output = (out / (chosen ? "sample-match.gpkg" : "sample-match-" + name + ".gpkg")).string();
    std::cout << "Matching with the " << name << " estimator:\n";
    reports.emplace_back(name, runWithProgress(setup, run, p, false));
    const fs::path json = out / (chosen ? "sample-report.json" : "sample-report-" + name + ".json");
    pipeline::writeReportJson(json.string(), reports.back().second, p);
    std::cout << "wrote " << run.output << " and " << json.string() << "\n\n";
  }
  std::cout << pipeline::estimatorComparison(reports);
  return 0;
}

const CommandRegistrar kRegistered{
    {"demo", "simulate the bundled sample trip, match it, print the tables", runDemo}};

}  // namespace
}  // namespace ommgps::cli
