// ommgps simulate: a bus trip on a route, written as the files a real bus would give.
#include <cstdio>
#include <iostream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "ommgps/io/route_source.hpp"
#include "ommgps/simulation/trip_simulator.hpp"

namespace ommgps::cli {
namespace {

std::vector<OptionSpec> specs() {
  return {
      {"route", "ROUTE", "route centre-line: a line layer OGR reads (travel order), projected CRS"},
      {"out", "DIR", "folder for the trip files (created if needed)"},
      {"preset", "NAME", "open-sky | suburban | london-canyon (default london-canyon)"},
      {"seed", "N", "random seed, a non-negative integer (default 1); same seed, same bytes"},
      {"systems", "LIST", "systems written: G, E, C with G (default G,E,C; G for GPS only)"},
      {"start", "ISO8601", "first epoch; without a zone GPS time (default 2024-03-12T09:00:00)"},
      {"dtm", "FILE", "DTM to sample onto the trip's grid (default: a gentle synthetic one)"},
      {"param", "NAME=VALUE", "set one model parameter (names listed below)", true},
  };
}

std::string parameterHelp() {
  sim::ScenarioParameters defaults = sim::presetParameters("london-canyon");
  std::string text =
      "Parameters (--param NAME=VALUE; london-canyon defaults, see scenario.json):\n";
  for (const auto& entry : sim::parameterTable(defaults)) {
    char line[120];
    std::snprintf(line, sizeof line, "  %-40s %g\n", entry.name.c_str(), *entry.value);
    text += line;
  }
  return text;
}

uint64_t parseSeed(const std::string& text) {
  char* end = nullptr;
  const unsigned long long seed = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0') {
    throw UsageError("--seed expects a non-negative integer, got '" + text + "'");
  }
  return seed;
}

sim::ScenarioParameters scenarioFrom(const CliArgs& args) {
  std::optional<uint64_t> seed;
  if (const auto text = args.get("seed")) seed = parseSeed(*text);
  std::optional<GpsTime> start;
  if (const auto text = args.get("start")) {
    start = GpsTime::parseIso(*text);
    if (!start)
      throw UsageError("--start expects ISO 8601 (YYYY-MM-DDThh:mm:ss), got '" + *text + "'");
  }
  auto p = sim::scenarioParameters(args.get("preset").value_or("london-canyon"), seed, start,
                                   args.all("param"));
  if (const auto systems = args.get("systems")) sim::setSystems(p, *systems);
  return p;
}

int runSimulate(int argc, char** argv) {
  const auto options = specs();
  const CliArgs args(options, argc, argv);
  if (args.helpRequested()) {
    std::cout
        << "Usage: ommgps simulate --route ROUTE --out DIR [--preset open-sky|suburban|"
           "london-canyon] [--seed N] [--systems G,E,C] [--start ISO8601] [--dtm FILE] [--param "
           "name=value...]\n\n"
           "Writes into DIR: route.gpkg, dtm.tif (route CRS), observations.rnx (code, phase with\n"
           "loss-of-lock flags, Doppler and C/N0 of GPS L1 C/A, Galileo E1 and BeiDou B1I) and\n"
           "navigation.rnx (RINEX 3.04), odometer.csv (time,count), beacons.csv\n"
           "(id,time,x,y), truth.csv (time,x,y,z,chainage_m,speed_mps,odometer_scale) and\n"
           "scenario.json (every parameter, the seed, a summary).\n\n"
        << CliArgs::describe(options) << "\n"
        << parameterHelp();
    return 0;
  }
  const auto p = scenarioFrom(args);
  const io::RouteLine route = io::readRouteLine(args.require("route"), {});
  const std::string out = args.require("out");
  const auto s = sim::simulateTrip(p, route, args.get("dtm"), out);
  std::string by_system;
  for (const auto& [system, mean] : s.mean_tracked_above_15_by_system) {
    char item[24];
    std::snprintf(item, sizeof item, "%s%c %.1f", by_system.empty() ? "" : ", ",
                  static_cast<char>(system), mean);
    by_system += item;
  }
  std::printf(
      "%s: %d epochs (%.0f s), route %.0f m, %d stops, %d red lights; >= 4 satellites above "
      "15 deg in %.1f %% of epochs (mean %.1f: %s; %.1f %% NLOS; %.1f %% of line of sight "
      "within 30 deg of the street); odometer scale %.4f .. %.4f\n",
      out.c_str(), s.epochs, s.duration_s, s.route_length_m, s.bus_stops, s.red_lights,
      100.0 * s.share_epochs_4_above_15, s.mean_tracked_above_15, by_system.c_str(),
      100.0 * s.share_nlos_above_15, 100.0 * s.share_los_along_street_above_15,
      s.odometer_scale_min, s.odometer_scale_max);
  return 0;
}

const CommandRegistrar kRegistered{{"simulate", "simulate a bus trip on a route", runSimulate}};

}  // namespace
}  // namespace ommgps::cli
