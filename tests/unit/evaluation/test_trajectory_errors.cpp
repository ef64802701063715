#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/evaluation/trajectory_errors.hpp"

using namespace ommgps;
using namespace ommgps::evaluation;

namespace {

const GpsTime kT0(1400000000, 0.0);

// Truth runs north along E = 0 at 10 m/s; chainage = N.
TruthSample truthAt(double t) {
  return {kT0 + t, Vec2(0.0, 10.0 * t), 10.0 * t, Vec2(0, 1)};
}

}  // namespace

TEST(TrajectoryErrors, AlongCrossAndTotalPerEpoch) {
  std::vector<TruthSample> truth;
  std::vector<TrackEpoch> track;
  for (int i = 0; i < 20; ++i) {
    truth.push_back(truthAt(i));
    // i m ahead and 1 m west (left of travel north).
    track.push_back(
        {kT0 + double(i), Vec2(-1.0, 10.0 * i + i), 10.0 * i + i, PositionSource::odometer});
  }
  const TrajectoryErrors r = trajectoryErrors(track, truth, {});
  ASSERT_EQ(r.epochs.size(), 20u);
  EXPECT_DOUBLE_EQ(r.epochs[3].along_m, 3.0);
  EXPECT_DOUBLE_EQ(r.epochs[3].cross_m, 1.0);
  EXPECT_DOUBLE_EQ(r.epochs[3].total_m, std::sqrt(10.0));
  EXPECT_DOUBLE_EQ(r.along.mean, 9.5);
  EXPECT_DOUBLE_EQ(r.cross.mean, 1.0);
  EXPECT_NEAR(r.p95_abs_along_m, 18.05, 1e-12);              // type 7 on 0..19: h = 18.05
  EXPECT_NEAR(r.p95_total_m, std::hypot(1.0, 18.05), 2e-3);  // between hypot(1,18), (1,19)
  EXPECT_DOUBLE_EQ(r.p95_abs_cross_m, 1.0);
  EXPECT_EQ(r.unmatched, 0u);
}

TEST(TrajectoryErrors, TruthIsInterpolatedAndGapsAreCounted) {
  // Truth every 2 s; the output at odd seconds sits on the interpolated truth. The output at
  // 11 s is past the truth, and 6 s ... 8 s has no truth sample at 6 s.
  std::vector<TruthSample> truth;
  for (int i : {0, 2, 4, 8, 10}) truth.push_back(truthAt(i));
  EvaluationParams p;
  p.truth_max_gap_s = 2.0;
  std::vector<TrackEpoch> track;
  for (int i = 0; i <= 11; ++i) {
    track.push_back({kT0 + double(i), Vec2(0.0, 10.0 * i), 10.0 * i, PositionSource::odometer});
  }
  const TrajectoryErrors r = trajectoryErrors(track, truth, p);
  EXPECT_EQ(r.unmatched, 4u);  // 5, 6, 7 (4 -> 8 is 4 s) and 11
  EXPECT_EQ(r.epochs.size(), 8u);
  EXPECT_NEAR(r.total.max, 0.0, 1e-12);
}

TEST(TrajectoryErrors, BadTangentsAreRejected) {
  std::vector<TruthSample> truth{truthAt(0)};
  truth[0].tangent = Vec2(0.0, 0.0);
  EXPECT_THROW(trajectoryErrors({}, truth, {}), InputError);
}
