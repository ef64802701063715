// "Simulate trip" against libommgps's simulator run directly on the same route and
// parameters (the same seed must give the same bytes), and on bad parameters.

// libommgps first: Qt's `signals` macro would rewrite a gnss member of that name.
#include "ommgps/simulation/trip_simulator.hpp"

#include <gtest/gtest.h>
#include <qgscoordinatereferencesystem.h>
#include <qgsproject.h>

#include <fstream>
#include <sstream>

#include "../../test_support.hpp"
#include "processing_harness.hpp"

namespace {

const QString kRouteWkt = "LineString(530000 180000, 530300 180000, 530300 180250)";

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class SimulateTripTest : public ::testing::Test {
 protected:
  void TearDown() override { QgsProject::instance()->removeAllMapLayers(); }

  QVariantMap parameters(const std::filesystem::path& folder) {
    QgsVectorLayer* route = ommgps::test::addMemoryLayer("LineString?crs=EPSG:27700", {kRouteWkt});
    return {{"INPUT", route->id()},
            {"PRESET", 0},  // open-sky, the quickest
            {"SEED", 7},
            {"OUTPUT_FOLDER", QString::fromStdString(folder.string())}};
  }
};

TEST_F(SimulateTripTest, WritesWhatTheSimulatorWritesForTheSameSeed) {
  const auto plugin_dir = ommgps::test::scratchDir("plugin-sim-plugin");
  const auto run = ommgps::test::runAlgorithm("simulatetrip", parameters(plugin_dir));
  ASSERT_TRUE(run.ok) << run.errors.toStdString();

  ommgps::io::RouteLine route;
  route.vertices = {{530000, 180000}, {530300, 180000}, {530300, 180250}};
  route.crs = QgsCoordinateReferenceSystem("EPSG:27700")
                  .toWkt(QgsCoordinateReferenceSystem::WKT_PREFERRED_GDAL)
                  .toStdString();
  auto p = ommgps::sim::presetParameters(ommgps::sim::presetNames().front());
  p.seed = 7;
  const auto direct_dir = ommgps::test::scratchDir("plugin-sim-direct");
  const auto summary = ommgps::sim::simulateTrip(p, route, std::nullopt, direct_dir);

  EXPECT_EQ(run.outputs["EPOCHS"].toInt(), summary.epochs);
  EXPECT_GT(summary.epochs, 0);
  EXPECT_DOUBLE_EQ(run.outputs["ROUTE_LENGTH"].toDouble(), summary.route_length_m);
  EXPECT_DOUBLE_EQ(run.outputs["DURATION"].toDouble(), summary.duration_s);
  using Files = ommgps::sim::TripFiles;
  for (const char* file : {Files::kObservations, Files::kNavigation, Files::kOdometer,
                           Files::kBeacons, Files::kTruth}) {
    EXPECT_EQ(contents(plugin_dir / file), contents(direct_dir / file)) << file;
  }
  EXPECT_EQ(run.outputs["ODOMETER"].toString().toStdString(),
            (plugin_dir / Files::kOdometer).string());
  for (const char* output :
       {"OBSERVATIONS", "NAVIGATION", "BEACONS", "TRUTH", "ROUTE", "DTM_FILE"}) {
    EXPECT_TRUE(std::filesystem::exists(run.outputs[output].toString().toStdString())) << output;
  }
}

TEST_F(SimulateTripTest, UnknownModelParameterIsNamed) {
  auto p = parameters(ommgps::test::scratchDir("plugin-sim-bad"));
  p["PARAMETERS"] = "vehicle.no_such_thing=3";
  const auto run = ommgps::test::runAlgorithm("simulatetrip", p);
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("vehicle.no_such_thing")) << run.errors.toStdString();
}

TEST_F(SimulateTripTest, MalformedStartTimeIsRefused) {
  auto p = parameters(ommgps::test::scratchDir("plugin-sim-start"));
  p["START"] = "12 March 2024";
  const auto run = ommgps::test::runAlgorithm("simulatetrip", p);
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("START")) << run.errors.toStdString();
}

}  // namespace
