// ommgps batch: match a fleet's trips, listed in one CSV file, in one process. Each trip is
// what `ommgps match` does with it (same engine, same outputs, written whole or not at all),
// but the program, the route, the DTM and the navigation data are loaded once for all the
// trips that share them, which on a fleet day is most of the cost of a short trip.
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <list>

#include "commands.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/io/atomic_output.hpp"
#include "ommgps/io/csv_text.hpp"
#include "ommgps/pipeline/match_report.hpp"
#include "ommgps/pipeline/trip_list.hpp"
#include "progress.hpp"
#include "trip_options.hpp"

namespace ommgps::cli {
namespace {

constexpr std::size_t kCachedSetups = 4;  // routes x navigation files kept loaded at once

std::vector<OptionSpec> specs() {
  auto s = routeOptionSpecs();
  const std::vector<OptionSpec> batch = {
      {"trips", "TRIPS.csv",
       "the trips, a row each: obs or fixes, odometer, out, and optionally id, nav, route, "
       "dtm, pulses_per_metre, fix_time_field, beacons, truth, report (paths relative to the "
       "file; several nav files separated by '|')"},
      {"nav", "NAV", "RINEX navigation file for the rows that name none", true},
      {"pulses-per-metre", "N", "pulses per metre of a count odometer, where a row gives none"},
      {"summary", "SUMMARY.csv", "write the per-trip summary as CSV"},
      {"no-postprocess", "", "skip the forward-backward post-processing"},
      {"quiet", "", "print nothing but errors"},
  };
  s.insert(s.end(), batch.begin(), batch.end());
  const auto p = parameterOptionSpecs();
  s.insert(s.end(), p.begin(), p.end());
  return s;
}

// The setups of the last few (route, DTM, navigation) combinations, most recent first.
class SetupCache {
 public:
  SetupCache(pipeline::TripSetupOptions defaults, const geo::RouteParameters& route)
      : defaults_(std::move(defaults)), route_(route) {}

  const pipeline::TripSetup& get(const pipeline::TripListEntry& trip) {
    pipeline::TripSetupOptions o = defaults_;
    if (!trip.route.empty()) o.route = trip.route;
    if (!trip.dtm.empty()) o.dtm = trip.dtm;
    if (!trip.navigation.empty()) o.navigation = trip.navigation;
    if (o.route.empty()) throw UsageError("trip '" + trip.id + "' has no route: give --route");
    std::string key = o.route + '\n' + o.dtm;
    for (const auto& n : o.navigation) key += '\n' + n;
    for (auto it = setups_.begin(); it != setups_.end(); ++it) {
      if (it->first == key) {
        setups_.splice(setups_.begin(), setups_, it);
        return *setups_.front().second;
      }
    }
    setups_.emplace_front(key, std::make_unique<pipeline::TripSetup>(o, route_));
    if (setups_.size() > kCachedSetups) setups_.pop_back();
    return *setups_.front().second;
  }

 private:
  pipeline::TripSetupOptions defaults_;
  geo::RouteParameters route_;
  std::list<std::pair<std::string, std::unique_ptr<pipeline::TripSetup>>> setups_;
};

struct TripOutcome {
  std::string id;
  std::optional<pipeline::TripRunReport> report;
  std::string error;
  double cpu_s = 0.0;
};

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

const char kSummaryHeader[] =
    "id,status,epochs,gps_pct,odometer_pct,ommgps_mean_m,gps_only_mean_m,truth_mean_m,"
    "truth_p95_m,cpu_s,error";

std::string summaryRow(const TripOutcome& t) {
  std::string row = io::csvField(t.id) + "," + (t.report ? "ok" : "failed");
  if (t.report) {
    const auto& r = *t.report;
    const double n = static_cast<double>(std::max(1L, r.epochs.total));
    const auto& b = r.ommgps.beacons;
    const auto& truth = r.ommgps.truth;
    row += "," + std::to_string(r.epochs.total) + "," + fixed(100.0 * r.epochs.gps / n, 1) + "," +
           fixed(100.0 * r.epochs.odometer / n, 1) + "," + (b ? fixed(b->ommgps.mean, 2) : "") +
           "," + (b ? fixed(b->gps_only.mean, 2) : "") + "," +
           (truth ? fixed(truth->total.mean, 2) : "") + "," +
           (truth ? fixed(truth->p95_total_m, 2) : "");
  } else {
    row += ",,,,,,,";
  }
  return row + "," + fixed(t.cpu_s, 3) + "," + io::csvField(t.error);
}

void writeSummary(const std::string& path, const std::vector<TripOutcome>& trips) {
  io::AtomicOutput output(path);
  std::ofstream out(output.tempPath());
  out << kSummaryHeader << "\n";
  for (const auto& t : trips) out << summaryRow(t) << "\n";
  out.close();
  if (!out) throw InputError(path, "writing the summary failed");
  output.commit();
}

TripOutcome runOne(const pipeline::TripListEntry& trip, SetupCache& setups, const CliArgs& args,
                   const io::RunParameters& params) {
  TripOutcome outcome{trip.id, std::nullopt, "", 0.0};
  const double start = cpuSeconds();
  try {
    pipeline::TripRunOptions run = trip.run;
    if (run.streams.pulses_per_metre == 0.0) {
      run.streams.pulses_per_metre = args.number("pulses-per-metre", 0.0);
    }
    run.postprocess = !args.has("no-postprocess");
    outcome.report = pipeline::runTrip(setups.get(trip), run, params);
    if (!trip.report.empty()) pipeline::writeReportJson(trip.report, *outcome.report, params);
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {  // one bad trip does not stop the fleet
    outcome.report.reset();
    outcome.error = e.what();
    std::cerr << "ommgps batch: trip '" << trip.id << "' (line " << trip.line
              << " of the list): " << e.what() << "\n";
  }
  outcome.cpu_s = cpuSeconds() - start;
  return outcome;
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
  const io::RunParameters params = runParameters(args);
  pipeline::TripSetupOptions defaults = setupOptions(args, false);
  defaults.navigation = args.all("nav");
  SetupCache setups(defaults, params.engine.route);
  std::vector<TripOutcome> outcomes;
  {
    Progress line(args.has("quiet"));
    for (const auto& trip : trips) {
      line.bar(static_cast<long>(outcomes.size()), static_cast<long>(trips.size()), trip.id);
      outcomes.push_back(runOne(trip, setups, args, params));
    }
  }
  if (const auto path = args.get("summary")) writeSummary(*path, outcomes);
  const auto failed = std::count_if(outcomes.begin(), outcomes.end(),
                                    [](const TripOutcome& t) { return !t.report; });
  if (!args.has("quiet")) {
    std::cout << kSummaryHeader << "\n";
    for (const auto& t : outcomes) std::cout << summaryRow(t) << "\n";
    std::cout << outcomes.size() - failed << " of " << outcomes.size() << " trips matched\n";
  }
  return failed ? 1 : 0;
}

const CommandRegistrar kRegistered{
    {"batch", "match the trips of a list (a fleet) in one process", runBatch}};

}  // namespace
}  // namespace ommgps::cli
