// pipeline::SppRun, the streamed SPP of a whole RINEX file, on real static stations against their
// known coordinates (RINEX header APPROX POSITION, ../shared/data/README.md), with and
// without a DTM height aid.

#include "ommgps/pipeline/spp_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/io/dtm_geotiff_writer.hpp"
#include "test_support.hpp"

namespace ommgps::pipeline {
namespace {

const char* kGeonetObs = "static/geonet-0759-3040-2005/07590920.05o";
const char* kGeonetNav = "static/geonet-0759-3040-2005/07590920.05n";
const char* kEsbcObs = "static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_30S_MO.rnx.gz";
const char* kEsbcNav = "static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx";

SppRunOptions stationOptions(const char* obs, const char* nav) {
  SppRunOptions o;
  o.observations = (test::sharedData() / obs).string();
  o.navigation = {(test::sharedData() / nav).string()};
  o.spp.validate = true;
  return o;
}

// Errors of the solved epochs against the station: horizontal and vertical (signed), m.
struct StationErrors {
  std::vector<double> horizontal, up;
  std::vector<GpsTime> times;  // of every epoch delivered
  SppRunSummary summary;
};

StationErrors runStation(const SppRunOptions& options) {
  SppRun run(options);
  const Vec3 ref = *run.observations().header().approx_position;
  const Geodetic g = ecefToGeodetic(ref);
  const Eigen::Matrix3d r = enuRotation(g.lat, g.lon);
  StationErrors e;
  e.summary = run.run([&](const GpsTime& t, const gnss::SppSolution& s) {
    e.times.push_back(t);
    if (!s.ok()) return true;
    const Vec3 enu = r * (s.position - ref);
    e.horizontal.push_back(std::hypot(enu.x(), enu.y()));
    e.up.push_back(enu.z());
    return true;
  });
  return e;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double quantile95(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() * 95 / 100];
}

TEST(SppRun, GeonetStationEveryEpochInOrderWithinItsKnownAccuracy) {
  OMMGPS_REQUIRE_SHARED(kGeonetObs);
  const StationErrors e = runStation(stationOptions(kGeonetObs, kGeonetNav));
  ASSERT_EQ(e.summary.epochs, 120);  // 1 h at 30 s
  EXPECT_FALSE(e.summary.cancelled);
  EXPECT_EQ(e.times.front().iso(0), "2005-04-02T00:00:00");
  // 30 s apart, give or take the receiver's 1 ms clock steps (00:09:30.001 in the file).
  for (std::size_t i = 1; i < e.times.size(); ++i)
    EXPECT_NEAR(e.times[i] - e.times[i - 1], 30, 2e-3);
  EXPECT_EQ(e.times.back().iso(3), "2005-04-02T00:59:30.005");
  // rnx2rtkp on the same files: 115 solved, median 0.380 m, 95th percentile 0.717 m.
  EXPECT_GE(e.summary.solved, 110);
  EXPECT_EQ(static_cast<long>(e.horizontal.size()), e.summary.solved);
  EXPECT_LT(median(e.horizontal), 0.42);
  EXPECT_LT(quantile95(e.horizontal), 0.80);
}

TEST(SppRun, Esbc24HoursOfGpsAsAccurateAsRnx2rtkp) {
  OMMGPS_REQUIRE_SHARED(kEsbcObs);
  const StationErrors e = runStation(stationOptions(kEsbcObs, kEsbcNav));
  EXPECT_EQ(e.summary.epochs, 2880);  // 24 h at 30 s
  // rnx2rtkp on the same files: 2880 solved, median 1.120 m, 95th percentile 2.685 m.
  EXPECT_GE(e.summary.solved, 2850);
  EXPECT_LT(median(e.horizontal), 1.25);
  EXPECT_LT(quantile95(e.horizontal), 2.9);
}

TEST(SppRun, CallbackReturningFalseStopsTheRun) {
  OMMGPS_REQUIRE_SHARED(kGeonetObs);
  SppRun run(stationOptions(kGeonetObs, kGeonetNav));
  long calls = 0;
  const SppRunSummary s =
      run.run([&](const GpsTime&, const gnss::SppSolution&) { return ++calls < 10; });
  EXPECT_TRUE(s.cancelled);
  EXPECT_EQ(s.epochs, 10);
  EXPECT_EQ(calls, 10);
  EXPECT_EQ(run.observations().epochsRead(), 10);
}

// A flat DTM around the station, `height_m` everywhere, in UTM zone 54N.
std::string flatDtm(const Vec3& station, double height_m, const std::string& dir) {
  const std::string crs = "EPSG:32654";
  const Geodetic g = ecefToGeodetic(station);
  const auto en =
      geo::CrsTransform("EPSG:4326", crs).forward(Vec2(g.lon * kRadToDeg, g.lat * kRadToDeg));
  io::HeightGrid grid;
  grid.cell_m = 100.0;
  grid.columns = grid.rows = 21;
  grid.first_node = *en + Vec2(-1000.0, 1000.0);
  grid.heights.assign(21 * 21, static_cast<float>(height_m));
  grid.crs_wkt = geo::describeCrs(crs).wkt;
  const std::string path = dir + "/flat.tif";
  io::writeDtmGeoTiff(path, grid);
  return path;
}

// h_aid = DTM + geoid + antenna: with a tight sigma the solution's height follows it, so a
// DTM 2 m below the station with geoid 1.5 m and antenna 0.5 m pins the true height, and
// 20 m more of "geoid" lifts every solution by 20 m.
TEST(SppRun, DtmHeightAidPinsTheHeightToDtmPlusGeoidPlusAntenna) {
  OMMGPS_REQUIRE_SHARED(kGeonetObs);
  SppRunOptions o = stationOptions(kGeonetObs, kGeonetNav);
  const StationErrors unaided = runStation(o);
  const Vec3 station = *SppRun(o).observations().header().approx_position;
  o.dtm = flatDtm(station, ecefToGeodetic(station).h - 2.0, test::scratchDir("spp-run").string());
  o.dtm_crs = "EPSG:32654";
  o.geoid_m = 1.5;
  o.antenna_height_m = 0.5;
  o.sigma_h_m = 0.05;
  const StationErrors aided = runStation(o);
  EXPECT_EQ(aided.summary.epochs, 120);
  std::vector<double> abs_up;
  for (double u : aided.up) abs_up.push_back(std::fabs(u));
  std::vector<double> abs_up_unaided;
  for (double u : unaided.up) abs_up_unaided.push_back(std::fabs(u));
  EXPECT_LT(median(abs_up), 0.1);
  EXPECT_GT(median(abs_up_unaided), 3 * median(abs_up));
  o.geoid_m += 20.0;
  EXPECT_NEAR(median(runStation(o).up), 20.0, 0.1);
}

TEST(SppRun, MissingInputsAreInputErrorsNamingThem) {
  SppRunOptions o;
  o.observations = "/nonexistent/obs.rnx";
  EXPECT_THROW(SppRun{o}, InputError);  // no navigation file
  o.navigation = {"/nonexistent/nav.rnx"};
  try {
    SppRun run(o);
    FAIL() << "no error for a missing navigation file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/nav.rnx");
  }
}

}  // namespace
}  // namespace ommgps::pipeline
