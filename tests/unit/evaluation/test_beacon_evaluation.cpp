#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/evaluation/beacon_evaluation.hpp"

using namespace ommgps;
using namespace ommgps::evaluation;

namespace {

const GpsTime kT0(1400000000, 0.0);

// The bus runs east along N = 0 with E = chainage = t^2 (t in s from kT0): accelerating, so
// interpolation errors would show. Epoch 7 is missing. Sources alternate in pairs: epochs
// 0, 1 odometer; 2, 3 GPS-anchored; 4, 5 odometer; 6 GPS; 8, 9 odometer; 10 GPS.
std::vector<TrackEpoch> track() {
  std::vector<TrackEpoch> out;
  for (int i = 0; i <= 10; ++i) {
    if (i == 7) continue;
    const double e = double(i * i);
    out.push_back({kT0 + double(i), Vec2(e, 0.0), e,
                   (i / 2) % 2 ? PositionSource::gps_anchored : PositionSource::odometer});
  }
  return out;
}

// Raw fixes 3 m north of the track, none at 3 s and 4 s.
std::vector<RawFix> raw() {
  std::vector<RawFix> out;
  for (int i = 0; i <= 10; ++i) {
    if (i != 3 && i != 4) out.push_back({kT0 + double(i), Vec2(i * i, 3.0)});
  }
  return out;
}

Beacon beacon(const std::string& id, double t, double truth_e, double truth_n) {
  return {id, kT0 + t, Vec2(truth_e, truth_n), truth_e, Vec2(1.0, 0.0)};
}

}  // namespace

TEST(BeaconEvaluation, DetectionOnAnEpochUsesThatEpoch) {
  const BeaconReport r = evaluateBeacons(track(), raw(), {beacon("b1", 3.0, 10.0, 2.0)}, {});
  const BeaconError& e = r.beacons[0];
  ASSERT_TRUE(e.estimate.has_value());
  EXPECT_EQ(*e.estimate, Vec2(9.0, 0.0));
  EXPECT_DOUBLE_EQ(e.error_m, std::sqrt(1.0 + 4.0));
  EXPECT_DOUBLE_EQ(e.along_m, -1.0);   // 1 m short of the beacon
  EXPECT_DOUBLE_EQ(*e.cross_m, -2.0);  // 2 m to the right of travel (south)
  EXPECT_EQ(e.source, EstimateSource::gps_anchored);
}

TEST(BeaconEvaluation, FractionalTimesAreInterpolatedLinearly) {
  // 4.25 s: between E = 16 and E = 25, 16 + 0.25 * 9 = 18.25 (the true t^2 is 18.0625).
  const BeaconReport r = evaluateBeacons(track(), raw(), {beacon("b", 4.25, 18.25, 0.0)}, {});
  const BeaconError& e = r.beacons[0];
  EXPECT_DOUBLE_EQ(e.estimate->x(), 18.25);
  EXPECT_DOUBLE_EQ(e.error_m, 0.0);
  EXPECT_EQ(e.source, EstimateSource::odometer);  // epochs 4 and 5 are both odometer
  // 5.5 s: epoch 5 is odometer, epoch 6 GPS-anchored.
  const BeaconReport mixed = evaluateBeacons(track(), raw(), {beacon("m", 5.5, 30.5, 0.0)}, {});
  EXPECT_EQ(mixed.beacons[0].source, EstimateSource::mixed);
  EXPECT_DOUBLE_EQ(mixed.beacons[0].estimate->x(), 30.5);
}

TEST(BeaconEvaluation, AMissingNeighbourMeansNoEstimate) {
  const std::vector<Beacon> beacons{beacon("gap", 6.5, 42.0, 0.0), beacon("on_gap", 7.0, 49, 0),
                                    beacon("early", -0.5, 0, 0), beacon("ok", 8.0, 64.0, 1.0)};
  const BeaconReport r = evaluateBeacons(track(), raw(), beacons, {});
  EXPECT_FALSE(r.beacons[0].estimate.has_value());
  EXPECT_FALSE(r.beacons[1].estimate.has_value());
  EXPECT_FALSE(r.beacons[2].estimate.has_value());
  EXPECT_TRUE(std::isnan(r.beacons[0].error_m));
  EXPECT_EQ(r.no_estimate, 3u);
  EXPECT_EQ(r.ommgps.n, 1u);
  EXPECT_DOUBLE_EQ(r.ommgps.mean, 1.0);
}

TEST(BeaconEvaluation, GpsOnlyInterpolatesThenFallsBackToTheNearestFix) {
  const std::vector<Beacon> beacons{
      beacon("interp", 1.5, 2.25, 0.0),  // Raw at 1 and 2: (1 + 0.5 * 3, 3) = (2.5, 3)
      beacon("near2", 3.4, 0.0, 0.0),    // no Raw at 3, 4: 2 is 1.4 s away, 5 is 1.6 s
      beacon("near5", 3.6, 0.0, 0.0)};   // 5 is 1.4 s away
  const BeaconReport r = evaluateBeacons(track(), raw(), beacons, {});
  EXPECT_EQ(r.beacons[0].gps_method, GpsOnlyMethod::interpolated);
  EXPECT_DOUBLE_EQ(r.beacons[0].gps_estimate->x(), 2.5);
  EXPECT_DOUBLE_EQ(r.beacons[0].gps_error_m, std::hypot(0.25, 3.0));
  EXPECT_EQ(r.beacons[1].gps_method, GpsOnlyMethod::nearest);
  EXPECT_EQ(*r.beacons[1].gps_estimate, Vec2(4.0, 3.0));
  EXPECT_EQ(*r.beacons[2].gps_estimate, Vec2(25.0, 3.0));
  EXPECT_EQ(r.gps_only.n, 3u);
  EXPECT_EQ(r.no_gps, 0u);
}

TEST(BeaconEvaluation, NoRawWithinTheGapMeansNoGps) {
  std::vector<RawFix> sparse{{kT0, Vec2(0, 0)}, {kT0 + 10.0, Vec2(100, 0)}};
  const BeaconReport r = evaluateBeacons(track(), sparse, {beacon("b", 5.0, 25.0, 0.0)}, {});
  EXPECT_EQ(r.beacons[0].gps_method, GpsOnlyMethod::none);
  EXPECT_EQ(r.no_gps, 1u);
  EXPECT_EQ(r.gps_only.n, 0u);
  EvaluationParams wide;
  wide.gps_only_max_gap_s = 5.0;  // now both fixes are 5 s away: the earlier one wins the tie
  const BeaconReport w = evaluateBeacons(track(), sparse, {beacon("b", 5.0, 25.0, 0.0)}, wide);
  EXPECT_EQ(*w.beacons[0].gps_estimate, Vec2(0.0, 0.0));
}

TEST(BeaconEvaluation, TimeOffsetAndSourceCounts) {
  EvaluationParams p;
  p.beacon_time_offset_s = 1.0;
  const std::vector<Beacon> beacons{beacon("a", 1.0, 4.0, 0.0), beacon("b", 0.0, 1.0, 0.0),
                                    beacon("c", 2.5, 0.0, 0.0)};
  const BeaconReport r = evaluateBeacons(track(), raw(), beacons, p);
  EXPECT_EQ(r.beacons[0].t, kT0 + 2.0);
  EXPECT_DOUBLE_EQ(r.beacons[0].error_m, 0.0);  // the epoch at 2 s
  EXPECT_EQ(r.from_gps, 1u);                    // 2 s
  EXPECT_EQ(r.from_odometer, 1u);               // 1 s
  EXPECT_EQ(r.from_mixed, 1u);                  // 3.5 s: epochs 3 (GPS) and 4 (odometer)
  EXPECT_EQ(r.ommgps_cutoff.rule_text, "percentile p=0.95 (type 7)");
}

TEST(BeaconEvaluation, UnorderedInputIsRejected) {
  std::vector<TrackEpoch> t = track();
  std::swap(t[2], t[3]);
  EXPECT_THROW(evaluateBeacons(t, raw(), {}, {}), InputError);
  Beacon b = beacon("b", 1.0, 0.0, 0.0);
  b.tangent = Vec2(2.0, 0.0);
  EXPECT_THROW(evaluateBeacons(track(), raw(), {b}, {}), InputError);
}

// The streaming form, fed as a trip delivers: one track epoch and its Raw at a time, the two
// series interleaved, beacons out of time order. Same hand-computed values as above.
TEST(BeaconEvaluator, InterleavedStreamGivesTheHandComputedValues) {
  const std::vector<Beacon> beacons{beacon("late", 9.5, 90.5, 0.0), beacon("b1", 3.0, 10.0, 2.0),
                                    beacon("interp", 4.25, 18.25, 0.0),
                                    beacon("near5", 3.6, 0.0, 0.0), beacon("after", 12.5, 0, 0)};
  BeaconEvaluator evaluator(beacons, {});
  const auto t = track();
  const auto f = raw();
  std::size_t j = 0;
  for (const TrackEpoch& e : t) {
    evaluator.addTrack(e);
    for (; j < f.size() && f[j].t <= e.t; ++j) evaluator.addRaw(f[j]);
  }
  for (; j < f.size(); ++j) evaluator.addRaw(f[j]);
  const BeaconReport r = evaluator.finish();
  ASSERT_EQ(r.beacons.size(), 5u);
  EXPECT_EQ(r.beacons[0].id, "late");                               // input order kept
  EXPECT_DOUBLE_EQ(r.beacons[0].estimate->x(), 81.0 + 0.5 * 19.0);  // epochs 9 and 10
  EXPECT_EQ(r.beacons[0].source, EstimateSource::mixed);
  EXPECT_EQ(*r.beacons[1].estimate, Vec2(9.0, 0.0));
  EXPECT_DOUBLE_EQ(*r.beacons[1].cross_m, -2.0);
  EXPECT_DOUBLE_EQ(r.beacons[2].estimate->x(), 18.25);
  EXPECT_EQ(*r.beacons[3].gps_estimate, Vec2(25.0, 3.0));   // nearest Raw, 1.4 s away
  EXPECT_FALSE(r.beacons[4].estimate.has_value());          // after the last epoch
  EXPECT_EQ(r.beacons[4].gps_method, GpsOnlyMethod::none);  // 2.5 s after the last Raw
  EXPECT_EQ(r.no_estimate, 1u);
  EXPECT_EQ(r.ommgps.n, 4u);
}

TEST(BeaconEvaluator, AnEpochOutOfOrderNamesItsRecord) {
  BeaconEvaluator evaluator({beacon("b", 1.0, 1.0, 0.0)}, {});
  evaluator.addTrack({kT0, Vec2::Zero(), 0.0, PositionSource::odometer});
  evaluator.addTrack({kT0 + 1.0, Vec2::Zero(), 0.0, PositionSource::odometer});
  try {
    evaluator.addTrack({kT0 + 1.0, Vec2::Zero(), 0.0, PositionSource::odometer});
    FAIL() << "a repeated time was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "output track record 2");
  }
}
