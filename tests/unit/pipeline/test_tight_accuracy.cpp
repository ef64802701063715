// From RINEX to the truth, end to end: the tight estimator on the simulated sample canyon
// trip and on the real smartLoc Berlin drive, each scored over every epoch of its truth.
// The bounds are the measured figures with a margin: regression guards, not timings.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <string>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/io/csv_table.hpp"
#include "ommgps/pipeline/spp_run.hpp"
#include "ommgps/pipeline/trip_runner.hpp"
#include "ommgps/simulation/trip_simulator.hpp"
#include "test_support.hpp"

using namespace ommgps;
namespace fs = std::filesystem;
using Files = sim::TripFiles;

namespace {

struct Scores {
  pipeline::TripRunReport report;
  double scale_error = 0.0;  // mean |odo_scale - truth| over the trip's second half
};

io::RunParameters tight(const std::vector<std::string>& assignments = {}) {
  io::RunParameters p;
  const io::ParameterRegistry registry;
  registry.set(p, "estimator", "tight");
  for (const auto& a : assignments) registry.assign(p, a);
  return p;
}

// london-canyon on the bundled route and DTM: its files in dir, and the report of tight.
struct CanyonRun {
  sim::ScenarioParameters scenario;
  pipeline::TripRunOptions options;
  pipeline::TripRunReport report;
};

// The route, DTM and navigation of a simulated trip in dir.
pipeline::TripSetupOptions canyonSetup(const fs::path& dir) {
  pipeline::TripSetupOptions so;
  so.route = (dir / Files::kRoute).string();
  so.dtm = (dir / Files::kDtm).string();
  so.navigation = {(dir / Files::kNavigation).string()};
  return so;
}

// published_error_m: the sigma of the route line's lateral error as written (0: exact);
// assignments: tight's parameters beside the defaults.
CanyonRun runCanyon(int seed, const fs::path& dir, double published_error_m = 0.0,
                    const std::vector<std::string>& assignments = {}) {
  const fs::path data = test::sourceDir() / "data";
  CanyonRun run;
  run.scenario = sim::presetParameters("london-canyon");
  run.scenario.seed = seed;
  run.scenario.geometry.published_error_m = published_error_m;
  sim::simulateTrip(run.scenario, io::readRouteLine((data / "sample-route.geojson").string(), {}),
                    (data / "sample-dtm.tif").string(), dir);
  const io::RunParameters params = tight(assignments);
  const pipeline::TripSetup setup(canyonSetup(dir), params.engine.route);
  pipeline::TripRunOptions& o = run.options;
  o.streams.observations = (dir / Files::kObservations).string();
  o.streams.odometer = (dir / Files::kOdometer).string();
  o.streams.pulses_per_metre = run.scenario.odometer.pulses_per_metre;
  o.truth = (dir / Files::kTruth).string();
  o.output = (dir / "tight.csv").string();
  run.report = *pipeline::runTrip(setup, o, params);
  return run;
}

// The sample canyon trip (seed 1).
TEST(TightAccuracy, SampleCanyonTripAgainstTheSimulatorsTruth) {
  const fs::path dir = test::scratchDir("tight-accuracy-canyon");
  const CanyonRun run = runCanyon(1, dir);
  const auto& report = run.report;
  const auto& o = run.options;
  const auto& causal = *report.ommgps.truth;
  const auto& smoothed = *report.postprocessed.truth;
  // Measured: smoothed 0.41 m mean, causal 0.65 m, every epoch; 93.6 % within bound95_m,
  // causal and smoothed: the route file states its line's error (accuracy_m, 0 m), which
  // stands for route_sigma_m, so the bound is the filter's own (below, the same line
  // unstated: 100 %).
  EXPECT_LT(smoothed.total.mean, 0.75);
  EXPECT_LT(causal.total.mean, 1.2);
  EXPECT_GE(smoothed.matched, 0.99 * report.epochs.total);
  for (const double within : {causal.within_bound95, smoothed.within_bound95}) {
    EXPECT_GE(within, 0.90);
    EXPECT_LE(within, 0.99);
  }
  ASSERT_TRUE(report.raw_error_estimate);
  EXPECT_LT(report.raw_error_estimate->median_abs_diff_m, 0.3);  // measured 0.12 m

  // The odometer scale against the simulator's own, over the second half (the first is
  // the run-in): measured 0.21 %.
  io::CsvTable truth(o.truth), smoothed_rows((dir / "tight-postprocessed.csv").string());
  std::map<std::string, double> true_scale;
  const auto ts = truth.require("time", "time"), tk = truth.require("odometer_scale", "scale");
  while (truth.next()) true_scale[truth.field(ts)] = truth.number(tk);
  const auto st = smoothed_rows.require("time", "time");
  const auto sk = smoothed_rows.require("odo_scale", "scale");
  std::vector<double> errors;
  while (smoothed_rows.next()) {
    const auto it = true_scale.find(smoothed_rows.field(st));
    if (it != true_scale.end()) errors.push_back(std::fabs(smoothed_rows.number(sk) - it->second));
  }
  ASSERT_GT(errors.size(), 1000u);
  double sum = 0.0;
  for (std::size_t i = errors.size() / 2; i < errors.size(); ++i) sum += errors[i];
  EXPECT_LT(sum / (errors.size() - errors.size() / 2), 0.005);
}

// The smallest bound95_m of a positions table.
double smallestBound(const fs::path& csv) {
  io::CsvTable rows(csv.string());
  const auto b = rows.require("bound95_m", "the 95 % bound");
  double least = INFINITY;
  while (rows.next()) {
    if (!rows.field(b).empty()) least = std::min(least, rows.number(b));
  }
  return least;
}

// The same line read as a map that does not state its error (route_sigma_from_route=false):
// route_sigma_m's 2 m stay across it, so no epoch's bound is under 1.96 x 2 m, the 95 %
// radius of that error alone, and every epoch is within (the pseudoranges in the canyon
// cannot tell an exact line from one 2 m off). Where the file states 0 m, the filter's own
// bound is under that at most epochs. The error code's long-run level in the simulator is
// a sixteenth of smartLoc's against the same model: stated, 93.6 % causal and smoothed
// within on seed 1 (90.9-98.6 % over seeds 1-8).
TEST(TightAccuracy, CanyonTripOnALineThatDoesNotStateItsError) {
  const fs::path stated = test::scratchDir("tight-accuracy-canyon-stated");
  const fs::path unstated = test::scratchDir("tight-accuracy-canyon-unstated");
  const CanyonRun run_stated = runCanyon(1, stated);
  const CanyonRun run = runCanyon(1, unstated, 0.0, {"route_sigma_from_route=false"});
  EXPECT_GE(smallestBound(unstated / "tight.csv"), 2.0 * 1.959963);
  EXPECT_GE(smallestBound(unstated / "tight-postprocessed.csv"), 2.0 * 1.959963);
  EXPECT_LT(smallestBound(stated / "tight.csv"), 1.0);
  EXPECT_EQ(run.report.ommgps.truth->within_bound95, 1.0);
  EXPECT_EQ(run.report.postprocessed.truth->within_bound95, 1.0);
  // The positions hardly depend on it: measured 0.41 m smoothed on both.
  EXPECT_NEAR(run.report.postprocessed.truth->total.mean,
              run_stated.report.postprocessed.truth->total.mean, 0.1);
}

// The trip's own single point fixes (GPS alone, validated, as `ommgps spp` gives them) as
// the only GNSS input, as a transit agency's AVL feed has it: tight fuses them along the
// route. Seed 7's first epochs have too few satellites for a fix, and in its canyon the
// fixes are tens of metres off, some hundreds, by errors that stay for tens of seconds.
// Measured without the odometer: smoothed 12.0 m, causal 16.7 m over the 576 fix epochs, 39 %
// of the truth's 1478 (the estimator's epochs are its input's), 96-97 % within bound95_m; with
// it, 3.41 / 3.46 m over all 1478, 94 % / 98.5 % within. Taking each fix as new
// (fix_correlation_s=1): 15.7 / 24.4 m and 3.43 / 3.85 m, 79 % and 89-91 % within. At 88d52bd, with
// the odometer the estimator never started (the first epoch had no fix), and without it, once it
// had run away from the fixes (by six of their sigmas), it voted every later one out: 505 m.
TEST(TightAccuracy, CanyonTripFromItsSinglePointFixes) {
  const fs::path dir = test::scratchDir("tight-accuracy-canyon-fixes");
  const CanyonRun run = runCanyon(7, dir);
  pipeline::SppRunOptions spp;
  spp.observations = run.options.streams.observations;
  spp.navigation = {(dir / Files::kNavigation).string()};
  const fs::path fixes = dir / "fixes.csv";
  {
    std::ofstream out(fixes);
    out << "time,lat,lon\n" << std::setprecision(12);
    pipeline::SppRun(spp).run([&](const GpsTime& t, const gnss::SppSolution& s) {
      if (!s.ok()) return true;
      const Geodetic g = ecefToGeodetic(s.position);
      out << t.iso() << ',' << g.lat * kRadToDeg << ',' << g.lon * kRadToDeg << '\n';
      return true;
    });
  }
  // The line as a map that does not state its error, as an agency's GTFS shape.
  const io::RunParameters params = tight({"route_sigma_from_route=false"});
  const pipeline::TripSetup setup(canyonSetup(dir), params.engine.route);
  pipeline::TripRunOptions o = run.options;
  o.streams.observations.clear();
  o.streams.fixes = fixes.string();
  for (const bool odometer : {false, true}) {
    if (!odometer) o.streams.odometer.clear();
    if (odometer) o.streams.odometer = run.options.streams.odometer;
    o.output = (dir / (odometer ? "tight-fixes-odometer.csv" : "tight-fixes.csv")).string();
    const auto r = *pipeline::runTrip(setup, o, params);
    EXPECT_GE(r.postprocessed.truth->matched, 0.99 * r.epochs.total) << "odometer " << odometer;
    EXPECT_LT(r.postprocessed.truth->total.mean, odometer ? 5.0 : 16.0);
    EXPECT_LT(r.ommgps.truth->total.mean, odometer ? 6.0 : 25.0);
    for (const auto* truth : {&*r.ommgps.truth, &*r.postprocessed.truth}) {
      EXPECT_GE(truth->within_bound95, 0.90) << "odometer " << odometer;
      EXPECT_LE(truth->within_bound95, 0.995) << "odometer " << odometer;
    }
  }
}

// Seed 7 has a receiver clock jump of 1 ms (299.8 km in every pseudorange and carrier) while
// the bus waits at a stop: before the clocks were released at a jump, every satellite was
// voted out for five minutes and the smoothed mean was 3.8 m.
TEST(TightAccuracy, CanyonTripThroughAReceiverClockJump) {
  const CanyonRun run = runCanyon(7, test::scratchDir("tight-accuracy-canyon-7"));
  // Measured: smoothed 0.61 m, causal 0.70 m (0.93 and 0.87 m on the line unstated).
  EXPECT_LT(run.report.postprocessed.truth->total.mean, 1.0);
  EXPECT_LT(run.report.ommgps.truth->total.mean, 1.25);
  EXPECT_GE(run.report.postprocessed.truth->matched, 0.99 * run.report.epochs.total);
}

// The route line written with the 2 m lateral error the default route_sigma_m describes (a
// Gauss-Markov process over 200 m): the bound, which holds that error across the line and
// its effect at the bends along it, is calibrated. Measured on seed 1: 94.7 % causal and
// 96.1 % smoothed within bound95_m (97.1 % and 97.1 % while the bound took the code's errors
// to last a fixed 9 s); 1.84 m smoothed mean (0.41 m on the exact line), most of it the
// line's own offset across.
TEST(TightAccuracy, CanyonTripOnARouteLineTwoMetresOff) {
  const CanyonRun run = runCanyon(1, test::scratchDir("tight-accuracy-canyon-off"), 2.0);
  const auto& causal = *run.report.ommgps.truth;
  const auto& smoothed = *run.report.postprocessed.truth;
  EXPECT_LT(smoothed.total.mean, 2.5);
  for (const double within : {causal.within_bound95, smoothed.within_bound95}) {
    EXPECT_GE(within, 0.90);
    EXPECT_LE(within, 0.99);
  }
}

// smartLoc Berlin Potsdamer Platz: route = the reference path, no offset, the stand-in DTM
// from the reference heights, the real wheel odometer (tools/smartloc_convert.py).
class SmartLocTight : public ::testing::Test {
 protected:
  void SetUp() override {
    OMMGPS_REQUIRE_SHARED("smartloc-berlin-potsdamer-platz/Berlin_Potsdamer_Platz.obs");
    // ctest runs each case as a process of its own, in parallel: a folder for each.
    dir_ = test::scratchDir(std::string("tight-accuracy-smartloc-") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const std::string convert =
        "/usr/bin/python3 " + (test::sourceDir() / "tools" / "smartloc_convert.py").string() + " " +
        (test::sharedData() / kSet).string() + " " + dir_.string() + " > /dev/null";
    ASSERT_EQ(std::system(convert.c_str()), 0) << convert;
  }

  // fixes: GPS-derived fixes instead of the RINEX observations.
  pipeline::TripRunReport run(bool odometer, const std::vector<std::string>& more = {},
                              const char* route = "route.geojson",
                              const fs::path& fixes = {}) const {
    std::vector<std::string> assignments{"offset_m=0", "antenna_height_m=1.5", "systems=G,R"};
    assignments.insert(assignments.end(), more.begin(), more.end());
    const io::RunParameters params = tight(assignments);
    pipeline::TripSetupOptions so;
    so.route = (dir_ / route).string();
    so.dtm = (dir_ / "dtm.tif").string();
    so.frames.geoid = geo::GeoidModel::parse("none");
    const fs::path data = test::sharedData() / kSet;
    so.navigation = {(data / "brdc1580.16n").string(), (data / "brdc1580.16g").string()};
    const pipeline::TripSetup setup(so, params.engine.route);
    pipeline::TripRunOptions o;
    o.streams.observations = (data / "Berlin_Potsdamer_Platz.obs").string();
    if (!fixes.empty()) {
      o.streams.observations.clear();
      o.streams.fixes = fixes.string();
    }
    if (odometer) o.streams.odometer = (dir_ / "odometer.csv").string();
    o.truth = (dir_ / "truth.csv").string();
    return *pipeline::runTrip(setup, o, params);
  }

  static constexpr const char* kSet = "smartloc-berlin-potsdamer-platz";
  fs::path dir_;
};

TEST_F(SmartLocTight, WithTheWheelOdometer) {
  const auto r = run(true);
  const auto& smoothed = *r.postprocessed.truth;
  const auto& causal = *r.ommgps.truth;
  // Measured: smoothed 2.06 m mean, p95 4.71 m, 1372 of 1373 truth epochs, 97.4 % within
  // bound95_m (causal 98.5 %); causal 2.30 m; raw-fix error estimate 0.42 m from the true
  // one (median). The default route_sigma_m of 2 m describes a real map, which this route,
  // the reference path itself, is not: told so (below) it gives 1.42 m.
  EXPECT_LT(smoothed.total.mean, 2.5);
  EXPECT_LT(smoothed.p95_total_m, 6.0);
  EXPECT_GE(smoothed.matched + smoothed.unmatched, 1370u);
  EXPECT_GE(smoothed.matched, 0.99 * (smoothed.matched + smoothed.unmatched));
  EXPECT_LT(causal.total.mean, 4.0);
  EXPECT_GE(smoothed.within_bound95, 0.90);
  EXPECT_LE(smoothed.within_bound95, 0.995);
  EXPECT_GE(r.ommgps.truth->within_bound95, 0.90);
  EXPECT_LE(r.ommgps.truth->within_bound95, 0.995);
  ASSERT_TRUE(r.raw_error_estimate);
  EXPECT_GT(r.raw_error_estimate->n, 1300u);
  EXPECT_LT(r.raw_error_estimate->median_abs_diff_m, 2.0);
}

// The route is the reference path itself: told so (route_sigma_m=0), the bound is the
// filter's own with the code's measured error level. Measured 97.1 % causal and 95.0 %
// smoothed within it (93.0 % and 94.8 % with a fixed 9 s; 37 % and 38 % before the bound
// counted errors that last).
TEST_F(SmartLocTight, OnAnExactRouteTheBoundIsTheFiltersOwn) {
  const auto r = run(true, {"route_sigma_m=0"});
  for (const auto* truth : {&*r.ommgps.truth, &*r.postprocessed.truth}) {
    EXPECT_GE(truth->within_bound95, 0.90);
    EXPECT_LE(truth->within_bound95, 0.99);
  }
  EXPECT_LT(r.postprocessed.truth->total.mean, 2.5);
}

// The filter starts 10 s into the trip; the smoothed track walks the 49 epochs before it back
// from the smoothed start at the speed the range rates gave. Measured: smoothed 2.96 m mean
// (3.57 when they were walked from the causal start at its speed before its first update,
// 26 m off on those epochs), causal 3.13 m; 99.9 % within bound95_m, wider than it need be
// (98.7 % while the bound took the code's errors to last a fixed 9 s).
TEST_F(SmartLocTight, WithoutAnOdometer) {
  const auto r = run(false);
  EXPECT_LT(r.postprocessed.truth->total.mean, 3.4);
  EXPECT_LT(r.postprocessed.truth->total.mean, r.ommgps.truth->total.mean);
  EXPECT_LT(r.ommgps.truth->total.mean, 4.0);
  EXPECT_GE(r.postprocessed.truth->within_bound95, 0.90);
}

// RTKLIB's single point fixes of the same drive (the 192 that pass its RAIM, as NMEA) as the
// GNSS input, with the wheel odometer. Measured: smoothed 9.9 m over 1221 of the truth's 1372
// epochs (89 %), causal 10.0 m over the 1085 from the first fix on the route (79 %), 97.1 % causal
// and 90.7 % smoothed within bound95_m. At 88d52bd, which started only where the first epoch had a
// fix, it never started here: the odometer's readings come 12 s before the first fix.
TEST_F(SmartLocTight, FromRtklibsFixesWithTheOdometer) {
  const fs::path nmea = test::sharedData() / "nmea-samples" / "rtklib_spp_smartloc_potsdamer.nmea";
  if (!fs::exists(nmea)) GTEST_SKIP() << "absent: " << nmea;
  const auto r = run(true, {}, "route.geojson", nmea);
  EXPECT_GE(r.postprocessed.truth->matched, 1000u);
  EXPECT_LT(r.postprocessed.truth->total.mean, 12.0);
  EXPECT_LT(r.ommgps.truth->total.mean, 12.0);
  EXPECT_GE(r.ommgps.truth->within_bound95, 0.90);
  EXPECT_GE(r.postprocessed.truth->within_bound95, 0.85);
}

// The route moved 2 m to the left and simplified by 2 m (Douglas-Peucker), as a real map is
// off: the along-track error stays within 0.5 m of the unmoved route's, and the causal bound
// holds 90-99 % of the epochs. Measured: along mean causal -0.54 m against -0.52 m, smoothed
// 0.27 against 0.23 m; 94.6 % causal and 90.4 % smoothed within bound95_m (93.2 % and
// 89.7 % while the bound took the code's errors to last a fixed 9 s). Before the line's own
// along error was in the motion model: -1.40 against -0.58 m causal, 72.6 % and 83.4 %.
TEST_F(SmartLocTight, OnARouteMovedAndSimplifiedTheAlongErrorStays) {
  const auto moved = run(true, {}, "route-moved.geojson"), on = run(true);
  EXPECT_NEAR(moved.ommgps.truth->along.mean, on.ommgps.truth->along.mean, 0.5);
  EXPECT_NEAR(moved.postprocessed.truth->along.mean, on.postprocessed.truth->along.mean, 0.5);
  for (const auto* truth : {&*moved.ommgps.truth, &*moved.postprocessed.truth}) {
    EXPECT_GE(truth->within_bound95, 0.90);
    EXPECT_LE(truth->within_bound95, 0.99);
  }
}

}  // namespace
