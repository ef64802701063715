// How TripEpochSource merges the GNSS and odometer streams: hand-built files whose epochs
// and interpolated distances are known.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "ommgps/pipeline/trip_epoch_source.hpp"
#include "test_support.hpp"

using namespace ommgps;

namespace {

std::string stamp(double t) {  // seconds after 09:00:00 as an ISO time
  char buf[40];
  std::snprintf(buf, sizeof buf, "2024-03-12T09:%02d:%06.3f", static_cast<int>(t / 60),
                t - 60 * static_cast<int>(t / 60));
  return buf;
}

struct Epoch {
  double t;
  bool gnss;
  double odometer_m;
};

// Fixes at the given seconds and odometer readings of 10 m per second at the others; the
// cleaned distance counts from the first reading.
std::vector<Epoch> epochsOf(const std::vector<double>& fixes, const std::vector<double>& readings) {
  // A folder per test: ctest runs the cases as parallel processes.
  const auto dir =
      test::scratchDir(std::string("trip-epoch-source-") +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::ofstream f(dir / "fixes.csv"), o(dir / "odometer.csv");
  f << "time,lat,lon\n";
  for (double t : fixes) f << stamp(t) << ",51.5,-0.12\n";
  o << "time,distance_m\n";
  for (double t : readings) o << stamp(t) << "," << 10.0 * t << "\n";
  f.close();
  o.close();
  pipeline::TripStreams streams;
  streams.fixes = (dir / "fixes.csv").string();
  streams.odometer = (dir / "odometer.csv").string();
  pipeline::TripEpochSource source(streams);
  const GpsTime t0 = *GpsTime::parseIso("2024-03-12T09:00:00");
  std::vector<Epoch> out;
  for (engine::EpochInput e; source.next(e);) {
    out.push_back({e.time - t0, e.fix != nullptr, e.odometer_m.value_or(-1.0)});
  }
  return out;
}

}  // namespace

TEST(TripEpochSource, AnOdometerOffTheGnssSecondsIsInterpolatedOntoThem) {
  // Readings at .3 s past the fixes: every epoch is a GNSS epoch with 10 m/s interpolated;
  // the reading before the first fix and after the last one are within 0.5 s: merged too.
  const auto e = epochsOf({1, 2, 3, 4}, {0.7, 1.7, 2.7, 3.7, 4.3});
  ASSERT_EQ(e.size(), 4u);
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_TRUE(e[i].gnss);
    EXPECT_NEAR(e[i].t, i + 1.0, 1e-9);
    EXPECT_NEAR(e[i].odometer_m, 10.0 * (i + 1.0 - 0.7), 1e-9);
  }
}

TEST(TripEpochSource, ReadingsInAGnssOutageAreEpochsOfTheirOwn) {
  // Fixes at 1-2 and 8-9 s, readings every second at .3: 0.3 s and 3.3 to 7.3 s are
  // odometer-only epochs (0.7 s or more from any fix), the others are merged into the fixes.
  const auto e = epochsOf({1, 2, 8, 9}, {0.3, 1.3, 2.3, 3.3, 4.3, 5.3, 6.3, 7.3, 8.3, 9.3});
  std::vector<double> times, distances;
  std::vector<bool> gnss;
  for (const auto& x : e) {
    times.push_back(x.t);
    gnss.push_back(x.gnss);
    distances.push_back(x.odometer_m);
  }
  const std::vector<double> want = {0.3, 1, 2, 3.3, 4.3, 5.3, 6.3, 7.3, 8, 9};
  ASSERT_EQ(times.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(times[i], want[i], 1e-9) << i;
    EXPECT_NEAR(distances[i], 10.0 * (want[i] - 0.3), 1e-9) << i;
    EXPECT_EQ(gnss[i], want[i] == std::floor(want[i])) << i;
  }
}

TEST(TripEpochSource, ASynchronousOdometerGivesOneEpochPerSecond) {
  const auto e = epochsOf({1, 2, 3}, {1, 2, 3, 4});
  ASSERT_EQ(e.size(), 4u);  // 4 s: the odometer alone, the vehicle still positioned
  EXPECT_TRUE(e[0].gnss && e[1].gnss && e[2].gnss);
  EXPECT_FALSE(e[3].gnss);
  EXPECT_NEAR(e[3].odometer_m, 30.0, 1e-9);
}
