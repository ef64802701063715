// ommgps batch: match a fleet's trips, listed in one CSV file, in one process. Each trip is
// what `ommgps match` does with it (same engine, same outputs, written whole or not at all),
// but the program, the route, the DTM and the navigation data are loaded once for all the
// trips that share them, which on a fleet day is most of the cost of a short trip.
#include <iostream>

#include "commands.hpp"
#include "ommgps/pipeline/trip_batch.hpp"
#include "progress.hpp"
#include "trip_options.hpp"

namespace ommgps::cli {
namespace {

std::vector<OptionSpec> specs() {
  auto s = routeOptionSpecs();
  const std::vector<OptionSpec> batch = {
      {"trips", "TRIPS.csv",
       "the trips, a row each: obs or fixes, out, and optionally odometer (the paper's loop "
       "needs one), id, nav, route, shape_id, dtm, pulses_per_metre, fix_time_field, beacons, "
       "truth, report (paths relative to the file; several nav files separated by '|')"},
      {"nav", "NAV", "RINEX navigation file for the rows that name none", true},
      {"pulses-per-metre", "N", "pulses per metre of a count odometer, where a row gives none"},
      {"summary", "SUMMARY.csv", "write the per-trip summary as CSV"},
      {"no-postprocess", "", "skip the post-processing (tight's smoother, the paper's bridging)"},
      {"quiet", "", "print nothing but errors"},
  };
  s.insert(s.end(), batch.begin(), batch.end());
  const auto p = parameterOptionSpecs();
  s.insert(s.end(), p.begin(), p.end());
  return s;
}

// Every trip must have a route, its own or --route: checked before the first trip runs.
void requireRoutes(const std::vector<pipeline::TripListEntry>& trips,
                   const pipeline::TripSetupOptions& defaults) {
  for (const auto& trip : trips) {
    if (pipeline::setupOptionsOf(trip, defaults).route.empty())
      throw UsageError("trip '" + trip.id + "' has no route: give --route");
  }
}

int runBatch(int argc, char** argv) {
  const auto options = specs();
  const CliArgs args(options, argc, argv);
  if (args.helpRequested()) {
    std::cout << "Usage: ommgps batch --trips TRIPS.csv [--route ROUTE] [--dtm DTM] [--nav "
                 "NAV...] [--config FILE] [--param name=value...] [--summary SUMMARY.csv]\n\n"
                 "Matches every trip of the list as 'ommgps match' would, in one process: the "
                 "route, DTM and navigation data are loaded once for the trips that share them. "
                 "A trip that fails is reported and the others go on; the exit status is 1 if "
                 "any failed.\n\n"
              << CliArgs::describe(options);
    return 0;
  }
  const auto trips = pipeline::readTripList(args.require("trips"));
  pipeline::TripBatchOptions batch_options;
  batch_options.defaults = setupOptions(args, false);
  batch_options.pulses_per_metre = args.number("pulses-per-metre", 0.0);
  batch_options.postprocess = !args.has("no-postprocess");
  requireRoutes(trips, batch_options.defaults);
  pipeline::TripBatch batch(batch_options, runParameters(args));
  std::vector<std::string> rows;
  long failed = 0;
  {
    Progress line(args.has("quiet"));
    for (const auto& trip : trips) {
      line.bar(static_cast<long>(rows.size()), static_cast<long>(trips.size()), trip.id);
      const pipeline::TripOutcome outcome = batch.run(trip);
      if (!outcome.report) {
        ++failed;
        std::cerr << "ommgps batch: trip '" << trip.id << "' (line " << trip.line
                  << " of the list): " << outcome.error << "\n";
      }
      rows.push_back(pipeline::summaryRow(outcome));
    }
  }
  if (const auto path = args.get("summary")) pipeline::writeSummary(*path, rows);
  if (!args.has("quiet")) {
    std::cout << pipeline::summaryHeader() << "\n";
    for (const auto& row : rows) std::cout << row << "\n";
    std::cout << trips.size() - failed << " of " << trips.size() << " trips matched\n";
  }
  return failed ? 1 : 0;
}

const CommandRegistrar kRegistered{
    {"batch", "match the trips of a list (a fleet) in one process", runBatch}};

}  // namespace
}  // namespace ommgps::cli
