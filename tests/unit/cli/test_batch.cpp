// `ommgps batch` against its peer `ommgps match`: two simulated trips of the sample route
// matched in one process give the same output files, byte for byte, and the same reports
// as matched one by one; a broken trip is reported by name and line and the others still
// run; the summary repeats the reports' numbers.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kCli = OMMGPS_CLI;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The report without its wall time, which differs from run to run.
nlohmann::json reportOf(const fs::path& p) {
  auto j = nlohmann::json::parse(slurp(p));
  j.erase("seconds");
  return j;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(Batch, MatchesEachTripAsMatchDoesAndGoesOnPastABrokenOne) {
  const fs::path dir = ommgps::test::scratchDir("cli-batch");
  const std::string data = std::string(OMMGPS_SOURCE_DIR) + "/data/";
  for (int seed : {1, 2}) {
    ASSERT_EQ(run(kCli + " simulate --route " + data + "sample-route.geojson --dtm " + data +
                  "sample-dtm.tif --seed " + std::to_string(seed) + " --out " +
                  (dir / ("trip" + std::to_string(seed))).string() + " > /dev/null"),
              0);
  }
  const fs::path t1 = dir / "trip1";
  const std::string shared = " --route " + (t1 / "route.gpkg").string() + " --dtm " +
                             (t1 / "dtm.tif").string() + " --pulses-per-metre 4 --quiet";
  std::ofstream(dir / "trips.csv")
      << "id,obs,nav,odometer,beacons,out,report\n"
         "bus-1,trip1/observations.rnx,trip1/navigation.rnx,trip1/odometer.csv,"
         "trip1/beacons.csv,out/bus-1.gpkg,out/bus-1.json\n"
         "broken,trip2/observations.rnx,trip2/navigation.rnx,trip2/missing.csv,,out/x.csv,\n"
         "bus-2,trip2/observations.rnx,trip2/navigation.rnx,trip2/odometer.csv,"
         "trip2/beacons.csv,out/bus-2.csv,out/bus-2.json\n";
  const std::string err = (dir / "batch.err").string();
  EXPECT_EQ(run(kCli + " batch --trips " + (dir / "trips.csv").string() + shared + " --summary " +
                (dir / "summary.csv").string() + " 2> " + err),
            1);  // one trip failed
  EXPECT_NE(slurp(err).find("trip 'broken' (line 3 of the list)"), std::string::npos) << slurp(err);
  EXPECT_NE(slurp(err).find("missing.csv"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(dir / "out/x.csv"));

  for (const auto& [trip, out] : {std::pair{"trip1", "bus-1.gpkg"}, {"trip2", "bus-2.csv"}}) {
    const fs::path t = dir / trip, single = dir / ("single-" + std::string(out));
    ASSERT_EQ(run(kCli + " match" + shared + " --obs " + (t / "observations.rnx").string() +
                  " --nav " + (t / "navigation.rnx").string() + " --odometer " +
                  (t / "odometer.csv").string() + " --beacons " + (t / "beacons.csv").string() +
                  " --out " + single.string() + " --report " + single.string() + ".json"),
              0);
    const fs::path batch = dir / "out" / out;
    if (batch.extension() == ".csv") {  // the positions table and its siblings
      for (const char* suffix : {"", "-raw_fixes", "-postprocessed", "-beacons"}) {
        const auto name = [&](const fs::path& p) {
          return p.parent_path() / (p.stem().string() + suffix + ".csv");
        };
        EXPECT_EQ(slurp(name(batch)), slurp(name(single))) << name(batch);
        EXPECT_FALSE(slurp(name(batch)).empty()) << name(batch);
      }
    } else {  // GeoPackages differ in their creation times: compare the layers' rows
      for (const char* layer : {"positions", "raw_fixes", "postprocessed", "beacons"}) {
        const auto dump = [&](const fs::path& p) {
          const fs::path csv = dir / (p.stem().string() + "-" + layer + ".csv");
          EXPECT_EQ(run("ogr2ogr -f CSV " + csv.string() + " " + p.string() + " " + layer +
                        " -lco GEOMETRY=AS_WKT"),
                    0);
          return slurp(csv);
        };
        const std::string rows = dump(batch);
        EXPECT_GT(std::count(rows.begin(), rows.end(), '\n'), 5) << layer;
        EXPECT_EQ(rows, dump(single)) << layer;
      }
    }
    const std::string stem = (dir / "out" / fs::path(out).stem()).string();
    EXPECT_EQ(reportOf(stem + ".json"), reportOf(single.string() + ".json")) << out;
  }

  const auto summary = lines(slurp(dir / "summary.csv"));
  ASSERT_EQ(summary.size(), 4u);
  EXPECT_EQ(summary[0].rfind("id,status,epochs,gps_pct,odometer_pct,ommgps_mean_m,", 0), 0u);
  EXPECT_EQ(summary[2].rfind("broken,failed,", 0), 0u);
  const auto report = reportOf(dir / "out/bus-2.json");
  char expected[96];
  std::snprintf(expected, sizeof expected, "bus-2,ok,%d,", report["epochs"]["total"].get<int>());
  EXPECT_EQ(summary[3].rfind(expected, 0), 0u) << summary[3];
  std::snprintf(expected, sizeof expected, ",%.2f,%.2f,", report["ommgps"]["mean"].get<double>(),
                report["gps_only"]["mean"].get<double>());
  EXPECT_NE(summary[3].find(expected), std::string::npos) << summary[3] << " vs " << expected;
}

// An AVL fleet's case: GPS-derived fixes without an odometer. The tight estimator matches
// such a trip in a batch as `ommgps match` does; the paper's loop, which needs the odometer,
// fails it by name with the reason.
TEST(Batch, RunsFixesWithoutAnOdometerUnderTheTightEstimator) {
  const fs::path dir = ommgps::test::scratchDir("cli-batch-fixes");
  const std::string data = std::string(OMMGPS_SOURCE_DIR) + "/data/";
  const fs::path trip = dir / "trip";
  ASSERT_EQ(run(kCli + " simulate --route " + data + "sample-route.geojson --dtm " + data +
                "sample-dtm.tif --seed 1 --out " + trip.string() + " > /dev/null"),
            0);
  ASSERT_EQ(run(kCli + " spp --obs " + (trip / "observations.rnx").string() + " --nav " +
                (trip / "navigation.rnx").string() + " --out " + (dir / "fixes.csv").string() +
                " > /dev/null 2>&1"),
            0);
  std::ofstream(dir / "trips.csv") << "id,fixes,out\nbus-1,fixes.csv,out/bus-1.csv\n";
  const std::string setup = " --route " + (trip / "route.gpkg").string() + " --dtm " +
                            (trip / "dtm.tif").string() + " --quiet";
  const std::string batch = kCli + " batch --trips " + (dir / "trips.csv").string() + setup;
  ASSERT_EQ(run(batch + " --param estimator=tight"), 0);
  ASSERT_EQ(run(kCli + " match" + setup + " --fixes " + (dir / "fixes.csv").string() +
                " --param estimator=tight --out " + (dir / "single.csv").string()),
            0);
  const std::string positions = slurp(dir / "out/bus-1.csv");
  EXPECT_GT(std::count(positions.begin(), positions.end(), '\n'), 100);
  EXPECT_EQ(positions, slurp(dir / "single.csv"));

  const std::string err = (dir / "paper.err").string();
  EXPECT_EQ(run(batch + " --param estimator=paper 2> " + err), 1);
  EXPECT_NE(slurp(err).find("trip 'bus-1' (line 2 of the list)"), std::string::npos) << slurp(err);
  EXPECT_NE(slurp(err).find("give an odometer file, or use estimator=tight"), std::string::npos)
      << slurp(err);
}
