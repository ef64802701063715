// The trip list of `ommgps batch`: columns by name, paths relative to the list, defaults,
// and every bad row named by file and line.
#include <gtest/gtest.h>

#include <fstream>

#include "ommgps/core/input_error.hpp"
#include "ommgps/pipeline/trip_batch.hpp"
#include "ommgps/pipeline/trip_list.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::pipeline;

namespace {

std::string writeList(const std::string& name, const std::string& text) {
  const auto path = test::scratchDir("trip-list-" + name) / "trips.csv";
  std::ofstream(path) << text;
  return path.string();
}

void expectError(const std::string& path, long line, const std::string& problem) {
  try {
    readTripList(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(TripList, ReadsColumnsByNameAndResolvesPathsAgainstTheList) {
  const auto path = writeList("good",
                              "Out,odometer,OBS,nav,id,pulses_per_metre,beacons,report\n"
                              "a.gpkg,odo1.csv,day/obs1.rnx,n1.rnx|/abs/n2.rnx,bus-1,4,,r1.json\n"
                              "\n"
                              "/abs/b.csv,odo2.csv,obs2.rnx,,,,b.csv,\n");
  const auto dir = std::filesystem::path(path).parent_path();
  const auto trips = readTripList(path);
  ASSERT_EQ(trips.size(), 2u);
  const auto& a = trips[0];
  EXPECT_EQ(a.id, "bus-1");
  EXPECT_EQ(a.line, 2);
  EXPECT_EQ(a.run.output, (dir / "a.gpkg").string());
  EXPECT_EQ(a.run.streams.observations, (dir / "day/obs1.rnx").string());
  EXPECT_EQ(a.run.streams.odometer, (dir / "odo1.csv").string());
  EXPECT_EQ(a.run.streams.pulses_per_metre, 4.0);
  EXPECT_EQ(a.navigation, (std::vector<std::string>{(dir / "n1.rnx").string(), "/abs/n2.rnx"}));
  EXPECT_EQ(a.run.beacons, "");
  EXPECT_EQ(a.report, (dir / "r1.json").string());
  EXPECT_EQ(a.route, "");  // the caller's default
  const auto& b = trips[1];
  EXPECT_EQ(b.id, "line 4");  // no id: named by its line (the blank line counts)
  EXPECT_EQ(b.run.output, "/abs/b.csv");
  EXPECT_TRUE(b.navigation.empty());
  EXPECT_EQ(b.run.streams.pulses_per_metre, 0.0);
  EXPECT_EQ(b.run.beacons, (dir / "b.csv").string());
}

TEST(TripList, TheOdometerIsOptionalAsTheTightEstimatorRunsWithoutOne) {
  const auto trips = readTripList(writeList("no-odometer", "fixes,out\nf.nmea,a.csv\n"));
  ASSERT_EQ(trips.size(), 1u);
  EXPECT_EQ(trips[0].run.streams.odometer, "");
  const auto blank = readTripList(writeList("blank-odometer", "obs,odometer,out\nx.rnx,,a.csv\n"));
  EXPECT_EQ(blank[0].run.streams.odometer, "");
}

// A GTFS feed serves a fleet: each row names its trip's shape, which picks the route line
// (projected to its UTM zone by the route reader) and so the setup the trips of that shape
// share.
TEST(TripList, ARowsShapeIdPicksItsLineOfTheGtfsRoute) {
  const auto trips = readTripList(writeList("shapes",
                                            "fixes,shape_id,out\n"
                                            "a.csv,C53:51,a.gpkg\n"
                                            "b.csv,,b.gpkg\n"
                                            "c.csv,C53:51,c.gpkg\n"));
  ASSERT_EQ(trips.size(), 3u);
  TripSetupOptions defaults;
  defaults.route = "feed.zip";
  defaults.route_options.shape_id = "D40:05";
  const auto a = setupOptionsOf(trips[0], defaults), b = setupOptionsOf(trips[1], defaults);
  EXPECT_EQ(a.route, "feed.zip");
  EXPECT_EQ(a.route_options.shape_id, "C53:51");
  EXPECT_EQ(b.route_options.shape_id, "D40:05");  // the caller's
  EXPECT_NE(setupKey(a), setupKey(b));
  EXPECT_EQ(setupKey(a), setupKey(setupOptionsOf(trips[2], defaults)));
}

TEST(TripList, BadListsAreNamedByFileAndLine) {
  expectError(writeList("no-out", "obs,odometer\nx.rnx,o.csv\n"), 1, "expected the columns");
  expectError(writeList("empty", "obs,odometer,out\n"), 0, "no trip rows");
  expectError(writeList("both", "obs,fixes,odometer,out\nx.rnx,f.nmea,o.csv,a.csv\n"), 2,
              "either obs or fixes");
  expectError(writeList("neither", "obs,odometer,out\nx.rnx,o.csv,a.csv\n,o.csv,b.csv\n"), 3,
              "either obs or fixes");
  expectError(writeList("no-output", "fixes,odometer,out\nf.nmea,o.csv,\n"), 2, "no out");
  expectError(writeList("rate", "obs,odometer,out,pulses_per_metre\nx.rnx,o.csv,a.csv,four\n"), 2,
              "pulses_per_metre");
}
