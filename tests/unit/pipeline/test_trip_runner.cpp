// runTrip's evaluations stream (nothing per epoch is kept) and give what the batch
// evaluations give over the whole tracks, collected here through runTrip's callbacks. The
// simulated trip runs out and back along one street, so that a beacon between the two legs
// must be located on the leg the bus was on at its detection time.

#include <gtest/gtest.h>
#include <algorithm>

#include <cmath>
#include <fstream>
#include <string>

#include <unistd.h>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/truth_csv_reader.hpp"
#include "ommgps/pipeline/trip_runner.hpp"
#include "ommgps/simulation/trip_simulator.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::evaluation;
namespace fs = std::filesystem;
using Files = sim::TripFiles;

namespace {

// East 800 m, 18 m south, back west: the offset lines (5 m left) are 28 m apart, and a
// point 15 m south of the outbound one is nearer to the return one.
const char* kRouteJson = R"({"type": "FeatureCollection",
 "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::27700"}},
 "features": [{"type": "Feature", "properties": {},
  "geometry": {"type": "LineString", "coordinates": [[528000, 181000], [528800, 181000],
    [528800, 180982], [528000, 180982]]}}]})";
const Vec2 kBetweenLegs(528400.0, 180990.0);

struct TripResult {
  std::vector<TrackEpoch> ommgps, postprocessed;
  std::vector<RawFix> raw;
  pipeline::TripRunReport report;
};

bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

void expectSameStatistics(const ErrorStatistics& a, const ErrorStatistics& b, const char* what) {
  EXPECT_EQ(a.n, b.n) << what;
  for (const auto& [x, y] :
       {std::pair{a.mean, b.mean}, {a.sd, b.sd}, {a.min, b.min}, {a.max, b.max}}) {
    EXPECT_TRUE(same(x, y)) << what << ": " << x << " vs " << y;
  }
}

// sources: false for the post-processed track, whose callback does not say them.
void expectSameBeacons(const BeaconReport& streamed, const BeaconReport& batch, bool sources) {
  ASSERT_EQ(streamed.beacons.size(), batch.beacons.size());
  for (std::size_t i = 0; i < batch.beacons.size(); ++i) {
    const BeaconError &a = streamed.beacons[i], &b = batch.beacons[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_TRUE(same(a.error_m, b.error_m)) << a.id;
    EXPECT_TRUE(same(a.along_m, b.along_m)) << a.id;
    EXPECT_TRUE(same(a.cross_m.value_or(NAN), b.cross_m.value_or(NAN))) << a.id;
    EXPECT_TRUE(same(a.gps_error_m, b.gps_error_m)) << a.id;
    if (sources) {
      EXPECT_EQ(a.source, b.source) << a.id;
    }
  }
  expectSameStatistics(streamed.ommgps, batch.ommgps, "ommgps");
  expectSameStatistics(streamed.ommgps_cutoff.kept, batch.ommgps_cutoff.kept, "cut-off");
  expectSameStatistics(streamed.gps_only, batch.gps_only, "gps only");
  EXPECT_EQ(streamed.no_estimate, batch.no_estimate);
  EXPECT_EQ(streamed.no_gps, batch.no_gps);
  if (sources) {
    EXPECT_EQ(streamed.from_gps, batch.from_gps);
  }
}

void expectSameTruth(const TrajectoryErrors& streamed, const TrajectoryErrors& batch) {
  EXPECT_EQ(streamed.matched, batch.matched);
  EXPECT_EQ(streamed.unmatched, batch.unmatched);
  expectSameStatistics(streamed.total, batch.total, "total");
  expectSameStatistics(streamed.along, batch.along, "along");
  expectSameStatistics(streamed.cross, batch.cross, "cross");
  EXPECT_EQ(streamed.p95_total_m, batch.p95_total_m);
  EXPECT_EQ(streamed.p95_abs_along_m, batch.p95_abs_along_m);
  EXPECT_EQ(streamed.p95_abs_cross_m, batch.p95_abs_cross_m);
}

class TripRunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each case as its own process, in parallel: a folder for each.
    dir_ = new fs::path(test::scratchDir("trip-runner-" + std::to_string(::getpid())));
    const fs::path route = *dir_ / "route.geojson";
    std::ofstream(route) << kRouteJson;
    auto p = sim::presetParameters("suburban");
    p.seed = 5;
    sim::simulateTrip(p, io::readRouteLine(route.string(), {}), std::nullopt, *dir_);
    pipeline::TripSetupOptions so;
    so.route = route.string();
    so.dtm = (*dir_ / Files::kDtm).string();
    so.navigation = {(*dir_ / Files::kNavigation).string()};
    setup_ = new pipeline::TripSetup(so, io::RunParameters{}.engine.route);
    truth_ = new std::vector<TruthSample>(snappedTruth());
  }
  static void TearDownTestSuite() {
    delete truth_;
    delete setup_;
    fs::remove_all(*dir_);
    delete dir_;
  }

  // The truth as the batch evaluation takes it: each sample snapped near the previous one.
  static std::vector<TruthSample> snappedTruth() {
    const auto& rp = io::RunParameters{}.engine.route;
    io::TruthCsvReader reader((*dir_ / Files::kTruth).string());
    std::vector<TruthSample> out;
    std::optional<double> s_pred;
    for (io::TruthSample s; reader.next(s);) {
      const geo::Snap snap = setup_->route().snap(
          s.position, s_pred ? rp.windowAround(*s_pred) : geo::ChainageWindow{}, s_pred);
      s_pred = snap.at.s2;
      out.push_back({s.time, s.position, snap.at.s2, snap.tangent});
    }
    return out;
  }

  // The first truth sample after `after` on the given leg (eastbound or not) past x.
  static const TruthSample& passing(double x, bool eastbound, const GpsTime& after) {
    for (const TruthSample& s : *truth_) {
      if (s.t > after && (s.tangent.x() > 0.5) == eastbound &&
          (eastbound ? s.en.x() >= x : s.en.x() <= x)) {
        return s;
      }
    }
    throw std::runtime_error("the simulated bus never passes there");
  }

  static std::string beacons(const std::string& name, const std::string& rows) {
    const fs::path path = *dir_ / name;
    std::ofstream(path) << "id,time,x,y\n" << rows;
    return path.string();
  }
  static std::string row(const char* id, const GpsTime& t, const Vec2& p) {
    return std::string(id) + "," + t.iso() + "," + std::to_string(p.x()) + "," +
           std::to_string(p.y()) + "\n";
  }

  static TripResult run(const std::string& beacons_csv, const io::RunParameters& params = {},
                        const fs::path& truth = *dir_ / Files::kTruth) {
    pipeline::TripRunOptions o;
    o.streams.observations = (*dir_ / Files::kObservations).string();
    o.streams.odometer = (*dir_ / Files::kOdometer).string();
    o.streams.pulses_per_metre = 4.0;  // the simulator's odometer
    o.beacons = beacons_csv;
    o.truth = truth.string();
    TripResult r;
    o.on_postprocessed = [&](const engine::SmoothedEpoch& s, auto) {
      r.postprocessed.push_back(
          {s.time, s.position.point, s.position.s2, PositionSource::odometer});
    };
    r.report = *pipeline::runTrip(*setup_, o, params, [&](long, const engine::EpochSolution& e) {
      const auto source = e.source == engine::PositionSource::gps ? PositionSource::gps_anchored
                                                                  : PositionSource::odometer;
      if (e.position) r.ommgps.push_back({e.time, e.position->point, e.position->s2, source});
      if (e.raw) r.raw.push_back({e.time, e.raw->en});
      return true;
    });
    return r;
  }

  static fs::path* dir_;
  static pipeline::TripSetup* setup_;
  static std::vector<TruthSample>* truth_;
};
fs::path* TripRunnerTest::dir_ = nullptr;
pipeline::TripSetup* TripRunnerTest::setup_ = nullptr;
std::vector<TruthSample>* TripRunnerTest::truth_ = nullptr;

}  // namespace

TEST_F(TripRunnerTest, StreamedEvaluationsEqualTheBatchOnes) {
  const TripResult r = run((*dir_ / Files::kBeacons).string());
  ASSERT_GT(r.ommgps.size(), 100u);
  ASSERT_FALSE(r.report.beacons.empty());
  const EvaluationParams p;
  expectSameBeacons(*r.report.ommgps.beacons, evaluateBeacons(r.ommgps, r.raw, r.report.beacons, p),
                    true);
  expectSameBeacons(*r.report.postprocessed.beacons,
                    evaluateBeacons(r.postprocessed, r.raw, r.report.beacons, p), false);
  expectSameTruth(*r.report.ommgps.truth, trajectoryErrors(r.ommgps, *truth_, p));
  expectSameTruth(*r.report.postprocessed.truth, trajectoryErrors(r.postprocessed, *truth_, p));
  EXPECT_GT(r.report.ommgps.truth->matched, 100u);
}

// Past quantile_exact_epochs the p95s come from the sketch, within its relative accuracy;
// everything else stays to the bit.
TEST_F(TripRunnerTest, SketchedPercentilesWithinTheirAccuracy) {
  const std::string csv = (*dir_ / Files::kBeacons).string();
  io::RunParameters sketched;
  sketched.evaluation.quantile_exact_epochs = 0;
  const TripResult exact = run(csv), approx = run(csv, sketched);
  const double a = sketched.evaluation.quantile_relative_accuracy;
  for (auto track : {&pipeline::TripRunReport::ommgps, &pipeline::TripRunReport::postprocessed}) {
    const TrajectoryErrors &x = *(exact.report.*track).truth, &y = *(approx.report.*track).truth;
    expectSameStatistics(x.total, y.total, "total");
    EXPECT_NEAR(y.p95_total_m, x.p95_total_m, a * x.p95_total_m);
    EXPECT_NEAR(y.p95_abs_along_m, x.p95_abs_along_m, a * x.p95_abs_along_m);
    EXPECT_NEAR(y.p95_abs_cross_m, x.p95_abs_cross_m, a * x.p95_abs_cross_m + 1e-6);
  }
}

// One place between the legs, detected on the way out and on the way back: each is located
// on the leg the bus was on (the nearest leg, the return one, would put the outbound
// detection 800 m off), at the chainage the bus had then.
TEST_F(TripRunnerTest, BeaconsAreLocatedOnTheLegTheBusWasOn) {
  const TruthSample& out = passing(kBetweenLegs.x(), true, truth_->front().t);
  const TruthSample& back = passing(kBetweenLegs.x(), false, out.t);
  const TripResult r =
      run(beacons("legs.csv", row("OUT", out.t, kBetweenLegs) + row("BACK", back.t, kBetweenLegs)));
  ASSERT_EQ(r.report.beacons.size(), 2u);
  const Beacon &b_out = r.report.beacons[0], &b_back = r.report.beacons[1];
  EXPECT_NEAR(b_out.chainage_m, out.chainage_m, 20.0);
  EXPECT_NEAR(b_back.chainage_m, back.chainage_m, 20.0);
  EXPECT_NEAR(b_out.truth.y(), 181005.0, 0.5);   // outbound offset line
  EXPECT_NEAR(b_back.truth.y(), 180977.0, 0.5);  // return offset line
  EXPECT_NEAR(b_out.truth.x(), kBetweenLegs.x(), 0.5);
}

TEST_F(TripRunnerTest, ABeaconFarFromTheRouteIsAnInputError) {
  const std::string csv =
      beacons("far.csv", row("NEAR", truth_->front().t + 60.0, kBetweenLegs) +
                             row("FAR", truth_->front().t + 90.0, Vec2(528400.0, 181300.0)));
  try {
    run(csv);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), csv);
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.problem().rfind("beacon 'FAR' is 295.", 0), 0u) << e.problem();
    EXPECT_NE(e.problem().find(" m from the route line: expected at most 50.000000 m (wrong CRS "
                               "or route?)"),
              std::string::npos)
        << e.problem();
  }
}

// The truth written 15 m south: along the outbound leg it is then nearer the return line
// (13 m) than its own (15 m). Its first sample goes on the leg its travel follows, east, so
// the along errors stay the bus's on its leg, not the route's length between the two legs,
// and across every epoch is 15 m off.
TEST_F(TripRunnerTest, TheTruthStartsOnTheLegItTravels) {
  const fs::path south = *dir_ / "truth-south.csv";
  {
    io::TruthCsvReader reader((*dir_ / Files::kTruth).string());
    std::ofstream out(south);
    out << std::fixed << "time,x,y\n";
    for (io::TruthSample s; reader.next(s);) {
      out << s.time.iso() << "," << s.position.x() << "," << s.position.y() - 15.0 << "\n";
    }
  }
  const TripResult r = run((*dir_ / Files::kBeacons).string(), {}, south);
  const TrajectoryErrors& truth = *r.report.ommgps.truth;
  EXPECT_GT(truth.matched, 100u);
  EXPECT_LT(truth.p95_abs_along_m, 10.0);
  EXPECT_GT(truth.p95_abs_cross_m, 14.0);
  EXPECT_LT(truth.p95_abs_cross_m, 17.0);
}

// The fraction done is the odometer file's share read: it rises with each epoch and is the
// whole file, 1, once the last epoch is out; it is reported once per epoch.
TEST_F(TripRunnerTest, TheFractionDoneRisesToOneOverTheOdometerFile) {
  pipeline::TripRunOptions o;
  o.streams.observations = (*dir_ / Files::kObservations).string();
  o.streams.odometer = (*dir_ / Files::kOdometer).string();
  o.streams.pulses_per_metre = 4.0;
  std::vector<double> fractions;
  o.on_fraction = [&](double f) { fractions.push_back(f); };
  long epochs = 0;
  pipeline::runTrip(*setup_, o, {}, [&](long n, const engine::EpochSolution&) {
    epochs = n;
    EXPECT_EQ(fractions.size(), static_cast<size_t>(n));  // reported before each epoch's call
    return true;
  });
  ASSERT_GT(epochs, 100);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_GT(fractions.front(), 0.0);
  EXPECT_LT(fractions[fractions.size() / 2], 0.6);
  EXPECT_GT(fractions[fractions.size() / 2], 0.4);  // about half the readings at half the epochs
  EXPECT_EQ(fractions.back(), 1.0);
}
