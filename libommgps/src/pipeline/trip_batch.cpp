#include "ommgps/pipeline/trip_batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/atomic_output.hpp"
#include "ommgps/io/csv_text.hpp"
#include "ommgps/io/match_output.hpp"
#include "ommgps/pipeline/match_report.hpp"

namespace ommgps::pipeline {
namespace {

constexpr std::size_t kCachedSetups = 4;  // routes x navigation files kept loaded at once

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

}  // namespace

TripSetupOptions setupOptionsOf(const TripListEntry& trip, const TripSetupOptions& defaults) {
  TripSetupOptions o = defaults;
  if (!trip.route.empty()) o.route = trip.route;
  if (!trip.shape_id.empty()) o.route_options.shape_id = trip.shape_id;
  if (!trip.dtm.empty()) o.dtm = trip.dtm;
  if (!trip.navigation.empty()) o.navigation = trip.navigation;
  return o;
}

std::string setupKey(const TripSetupOptions& o) {
  std::string key =
      o.route + '\n' + o.route_options.shape_id + '\n' + o.route_options.crs + '\n' + o.dtm;
  for (const auto& n : o.navigation) key += '\n' + n;
  return key;
}

TripBatch::TripBatch(TripBatchOptions options, io::RunParameters params)
    : options_(std::move(options)), params_(std::move(params)) {}

TripBatch::~TripBatch() = default;

const TripSetup& TripBatch::setup(const TripListEntry& trip) {
  const TripSetupOptions o = setupOptionsOf(trip, options_.defaults);
  const std::string key = setupKey(o);
  for (auto it = setups_.begin(); it != setups_.end(); ++it) {
    if (it->first == key) {
      setups_.splice(setups_.begin(), setups_, it);
      return *setups_.front().second;
    }
  }
  setups_.emplace_front(key, std::make_unique<TripSetup>(o, params_.engine.route));
  if (setups_.size() > kCachedSetups) setups_.pop_back();
  return *setups_.front().second;
}

TripOutcome TripBatch::run(const TripListEntry& trip) {
  TripOutcome outcome{trip.id, trip.line, std::nullopt, "", 0.0};
  const double start = cpuSeconds();
  try {
    TripRunOptions run = trip.run;
    if (run.streams.pulses_per_metre == 0.0)
      run.streams.pulses_per_metre = options_.pulses_per_metre;
    run.postprocess = options_.postprocess;
    outcome.report = runTrip(setup(trip), run, params_);
    if (!trip.report.empty()) writeReportJson(trip.report, *outcome.report, params_);
  } catch (const std::exception& e) {  // one bad trip does not stop the fleet
    outcome.report.reset();
    outcome.error = e.what();
  }
  outcome.cpu_s = cpuSeconds() - start;
  return outcome;
}

int removeStrayOutputs(const TripListEntry& trip) {
  std::vector<std::string> files = io::MatchOutput::files(trip.run.output);
  if (!trip.report.empty()) files.push_back(trip.report);
  int removed = 0;
  for (const auto& f : files) removed += io::AtomicOutput::removeStrayTemporaries(f);
  return removed;
}

const std::string& summaryHeader() {
  static const std::string header =
      "id,status,epochs,gps_pct,odometer_pct,ommgps_mean_m,gps_only_mean_m,truth_mean_m,"
      "truth_p95_m,cpu_s,error";
  return header;
}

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

void writeSummary(const std::string& path, const std::vector<std::string>& rows) {
  io::AtomicOutput output(path);
  std::ofstream out(output.tempPath());
  out << summaryHeader() << "\n";
  for (const auto& row : rows) out << row << "\n";
  out.close();
  if (!out) throw InputError(path, "writing the summary failed");
  output.commit();
}

}  // namespace ommgps::pipeline
