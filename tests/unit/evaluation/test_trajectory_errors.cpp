#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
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
  ASSERT_EQ(r.matched, 20u);
  TrajectoryEvaluator streaming({});
  for (const TruthSample& s : truth) streaming.addTruth(s);
  for (int i = 0; i < 3; ++i) streaming.addTrack(track[i]);
  const auto e3 = streaming.addTrack(track[3]);
  ASSERT_TRUE(e3.has_value());
  EXPECT_DOUBLE_EQ(e3->along_m, 3.0);
  EXPECT_DOUBLE_EQ(e3->cross_m, 1.0);
  EXPECT_DOUBLE_EQ(e3->total_m, std::sqrt(10.0));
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
  EXPECT_EQ(r.matched, 8u);
  EXPECT_NEAR(r.total.max, 0.0, 1e-12);
}

TEST(TrajectoryErrors, BadTangentsAreRejected) {
  std::vector<TruthSample> truth{truthAt(0)};
  truth[0].tangent = Vec2(0.0, 0.0);
  EXPECT_THROW(trajectoryErrors({}, truth, {}), InputError);
}

namespace {

// A long trip north at 10 m/s: truth every second with samples 500 and 501 of each thousand
// missing, output at the half seconds with known along and cross errors.
struct LongTrip {
  std::vector<TruthSample> truth;
  std::vector<TrackEpoch> track;
  std::vector<double> along, cross;  // the errors built in, at the matched epochs
  std::size_t unmatched = 0;
};

LongTrip longTrip(int seconds) {
  LongTrip trip;
  for (int i = 0; i < seconds; ++i) {
    if (i % 1000 != 500 && i % 1000 != 501) trip.truth.push_back(truthAt(i));
  }
  std::mt19937_64 rng(11);
  std::normal_distribution<double> along(2.0, 20.0), cross(0.0, 3.0);
  for (int i = 0; i + 1 < seconds; ++i) {
    const double t = i + 0.5, a = along(rng), c = cross(rng);
    trip.track.push_back({kT0 + t, Vec2(-c, 10.0 * t + a), 10.0 * t + a, PositionSource::odometer});
    if (i % 1000 >= 499 && i % 1000 <= 501) {  // a truth neighbour is missing
      ++trip.unmatched;
      continue;
    }
    trip.along.push_back(a);
    trip.cross.push_back(c);
  }
  return trip;
}

std::vector<double> absolute(std::vector<double> v) {
  for (double& x : v) x = std::abs(x);
  return v;
}

std::vector<double> totals(const LongTrip& trip) {
  std::vector<double> v;
  for (std::size_t i = 0; i < trip.along.size(); ++i)
    v.push_back(std::hypot(trip.along[i], trip.cross[i]));
  return v;
}

}  // namespace

// The statistics against the errors built in; the 95th percentiles, from the sketch past
// quantile_exact_epochs, within quantile_relative_accuracy of the exact type 7.
TEST(TrajectoryErrors, DayLongTripAgainstTheErrorsBuiltIn) {
  const LongTrip trip = longTrip(86400);
  const TrajectoryErrors r = trajectoryErrors(trip.track, trip.truth, {});
  EXPECT_EQ(r.unmatched, trip.unmatched);
  ASSERT_EQ(r.matched, trip.along.size());
  const ErrorStatistics along = errorStatistics(trip.along, SdMode::sample);
  const ErrorStatistics cross = errorStatistics(trip.cross, SdMode::sample);
  EXPECT_NEAR(r.along.mean, along.mean, 1e-9);
  EXPECT_NEAR(r.along.sd, along.sd, 1e-9);
  EXPECT_NEAR(r.along.max, along.max, 1e-9);
  EXPECT_NEAR(r.cross.mean, cross.mean, 1e-9);
  EXPECT_NEAR(r.cross.min, cross.min, 1e-9);
  const double accuracy = EvaluationParams{}.quantile_relative_accuracy;
  const std::pair<double, std::vector<double>> p95s[] = {{r.p95_abs_along_m, absolute(trip.along)},
                                                         {r.p95_abs_cross_m, absolute(trip.cross)},
                                                         {r.p95_total_m, totals(trip)}};
  for (const auto& [got, values] : p95s) {
    const double exact = quantileType7(values, 0.95);
    EXPECT_NEAR(got, exact, accuracy * exact + 1e-9);
  }
}

// Truth added all at once (it waits in the evaluator) or just ahead of each epoch (runTrip's
// way): the same result to the bit.
TEST(TrajectoryErrors, TruthFedAheadOrAllAtOnceGiveTheSame) {
  const LongTrip trip = longTrip(10000);
  TrajectoryEvaluator all_first({});
  for (const TruthSample& s : trip.truth) all_first.addTruth(s);
  for (const TrackEpoch& e : trip.track) all_first.addTrack(e);
  const TrajectoryErrors a = all_first.result(), b = trajectoryErrors(trip.track, trip.truth, {});
  EXPECT_EQ(a.matched, b.matched);
  EXPECT_EQ(a.unmatched, b.unmatched);
  for (const auto& [x, y] : {std::pair{a.total, b.total}, {a.along, b.along}, {a.cross, b.cross}}) {
    EXPECT_EQ(x.mean, y.mean);
    EXPECT_EQ(x.sd, y.sd);
    EXPECT_EQ(x.min, y.min);
    EXPECT_EQ(x.max, y.max);
  }
  EXPECT_EQ(a.p95_total_m, b.p95_total_m);
  EXPECT_EQ(a.p95_abs_along_m, b.p95_abs_along_m);
  EXPECT_EQ(a.p95_abs_cross_m, b.p95_abs_cross_m);
}

TEST(TrajectoryErrors, OutputOutOfOrderIsRejected) {
  TrajectoryEvaluator e({});
  e.addTrack({kT0 + 1.0, Vec2(0, 10), 10.0, PositionSource::odometer});
  EXPECT_THROW(e.addTrack({kT0 + 1.0, Vec2(0, 10), 10.0, PositionSource::odometer}), InputError);
  e.addTruth(truthAt(2));
  EXPECT_THROW(e.addTruth(truthAt(1)), InputError);
}
