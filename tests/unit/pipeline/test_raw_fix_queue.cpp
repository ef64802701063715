// RawFixQueue: each raw fix delivered once the smoothed position at its time is known, with
// its distance from it (a hand computation), in time order, and none held without a smoother.
#include <gtest/gtest.h>

#include <vector>

#include "ommgps/pipeline/raw_fix_queue.hpp"

namespace ommgps::pipeline {
namespace {

engine::EpochSolution withFix(double t, const Vec2& en) {
  engine::EpochSolution e;
  e.time = GpsTime(2000000000, t);
  engine::RawFix fix;
  fix.en = en;
  fix.satellites = {{gnss::System::Gps, 5}};
  e.raw = fix;
  return e;
}

struct Delivered {
  double t;
  std::optional<double> error_m;
  std::size_t satellites;
};

TEST(RawFixQueue, EachFixWaitsForTheSmoothedPositionAtItsTime) {
  std::vector<Delivered> got;
  RawFixQueue q(true, [&](engine::EpochSolution& e) {
    got.push_back({e.time.fraction(), e.raw->estimated_error_m, e.raw->satellites.size()});
  });
  q.add(withFix(0.1, {3.0, 4.0}));
  q.add(withFix(0.2, {10.0, 0.0}));
  q.add(withFix(0.3, {0.0, 0.0}));
  EXPECT_TRUE(got.empty());                          // nothing smoothed yet
  q.smoothed(GpsTime(2000000000, 0.1), {0.0, 0.0});  // 3-4-5
  ASSERT_EQ(got.size(), 1u);
  EXPECT_DOUBLE_EQ(*got[0].error_m, 5.0);
  EXPECT_EQ(got[0].satellites, 0u);  // the table reads no satellites: they are not kept
  // Smoothed at 0.3 without one at 0.2 (an epoch the smoother did not give): 0.2 goes
  // without an estimated error, 0.3 with its own.
  q.smoothed(GpsTime(2000000000, 0.3), {6.0, 8.0});
  ASSERT_EQ(got.size(), 3u);
  EXPECT_DOUBLE_EQ(got[1].t, 0.2);
  EXPECT_FALSE(got[1].error_m);
  EXPECT_DOUBLE_EQ(*got[2].error_m, 10.0);
  q.add(withFix(0.4, {1.0, 1.0}));
  q.finish();  // the trip is over: held fixes go without one
  ASSERT_EQ(got.size(), 4u);
  EXPECT_FALSE(got[3].error_m);
}

TEST(RawFixQueue, WithoutASmootherEachFixGoesAtOnce) {
  int delivered = 0;
  RawFixQueue q(false, [&](engine::EpochSolution& e) {
    ++delivered;
    EXPECT_FALSE(e.raw->estimated_error_m);
  });
  q.add(withFix(0.1, {3.0, 4.0}));
  EXPECT_EQ(delivered, 1);
  q.add(withFix(0.2, {3.0, 4.0}));
  EXPECT_EQ(delivered, 2);
}

}  // namespace
}  // namespace ommgps::pipeline
