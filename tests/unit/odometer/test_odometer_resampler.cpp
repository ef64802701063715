#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "cleaned_distances.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/odometer/odometer_resampler.hpp"

using namespace ommgps;
using namespace ommgps::odometer;
using ommgps::test::CleanedDistances;
using ommgps::test::cleanedDistancesAt;
using ommgps::test::RawReading;

namespace {

const GpsTime kT0(1400000000, 0.0);
const std::optional<double> kNone;

std::vector<GpsTime> epochs(int first, int last) {
  std::vector<GpsTime> t;
  for (int i = first; i <= last; ++i) t.push_back(kT0 + i);
  return t;
}

}  // namespace

TEST(OdometerResampler, ReadingsOnTheEpochsAreUsedAsTheyAre) {
  const std::vector<RawReading> r{{kT0, 0.0}, {kT0 + 1, 4.0}, {kT0 + 2, 9.0}};
  const CleanedDistances out = cleanedDistancesAt(r, epochs(0, 2));
  // dd = 4 and 5 m over the two epochs.
  EXPECT_EQ(out.at_epoch_m, (std::vector<std::optional<double>>{0.0, 4.0, 9.0}));
}

TEST(OdometerResampler, ReadingsBetweenEpochsAreInterpolated) {
  // Readings at t = 0.25, 1.25, 2.25 s with 0, 8, 20 m: the epochs at 1 and 2 s read
  // 0 + 0.75 * 8 = 6 and 8 + 0.75 * 12 = 17, dd = 11 m.
  const std::vector<RawReading> r{{kT0 + 0.25, 0.0}, {kT0 + 1.25, 8.0}, {kT0 + 2.25, 20.0}};
  const CleanedDistances out = cleanedDistancesAt(r, epochs(1, 2));
  EXPECT_DOUBLE_EQ(*out.at_epoch_m[0], 6.0);
  EXPECT_DOUBLE_EQ(*out.at_epoch_m[1], 17.0);
}

TEST(OdometerResampler, MissingReadingsLeaveAGap) {
  // Readings at 0, 1, 2, then nothing until 5, 6: 3 s apart exceeds max_interp_gap_s = 2.
  // The epochs at 3, 4 and 7 s (after the last reading) have no distance; the first
  // increment after the gap, 25 - 10 = 15 m, is what was travelled during it.
  const std::vector<RawReading> r{
      {kT0, 0.0}, {kT0 + 1, 5.0}, {kT0 + 2, 10.0}, {kT0 + 5, 25.0}, {kT0 + 6, 31.0}};
  const CleanedDistances out = cleanedDistancesAt(r, epochs(0, 7));
  EXPECT_EQ(out.at_epoch_m,
            (std::vector<std::optional<double>>{0.0, 5.0, 10.0, kNone, kNone, 25.0, 31.0, kNone}));
}

TEST(OdometerResampler, AGapOfExactlyTheLimitIsInterpolated) {
  const std::vector<RawReading> r{{kT0, 0.0}, {kT0 + 2, 10.0}};
  const CleanedDistances out = cleanedDistancesAt(r, epochs(0, 2));
  EXPECT_EQ(out.at_epoch_m, (std::vector<std::optional<double>>{0.0, 5.0, 10.0}));
}

TEST(OdometerResampler, InterpolatesTheCleanedDistanceAcrossAWrap) {
  OdometerCounterParams p;
  p.modulus_counts = 100.0;
  // 90, 95, 3, 7 counts: cleaned 0, 5, 13, 17 m (95 -> 103 -> 107).
  const std::vector<RawReading> r{
      {kT0, 90.0}, {kT0 + 0.5, 95.0}, {kT0 + 1.5, 3.0}, {kT0 + 2.5, 7.0}};
  const CleanedDistances out = cleanedDistancesAt(r, epochs(0, 2), p);
  EXPECT_DOUBLE_EQ(*out.at_epoch_m[1], 9.0);               // 5 + 0.5 * 8 at t = 1
  EXPECT_DOUBLE_EQ(*out.at_epoch_m[2], 13.0 + 0.5 * 4.0);  // at t = 2
  EXPECT_EQ(out.counts.wraps, 1);
}

TEST(OdometerResampler, ATimeWithinANanosecondOfAReadingTakesItsDistance) {
  OdometerResampler r(2.0);
  r.add({kT0, 10.0});
  r.add({kT0 + 1, 20.0});
  // Interpolated, these would be 10 + 5e-9 and 20 - 5e-9 m.
  EXPECT_EQ(r.distanceAt(kT0 + 0.5e-9), 10.0);
  EXPECT_EQ(r.distanceAt(kT0 + (1.0 - 0.5e-9)), 20.0);
  EXPECT_NEAR(*r.distanceAt(kT0 + 1e-6), 10.0 + 1e-5, 1e-12);
  EXPECT_FALSE(r.distanceAt(kT0 + 1.5).has_value());  // after the newest reading
}

TEST(OdometerResampler, OnlyTheTwoNewestReadingsAreKept) {
  OdometerResampler r(2.0);
  EXPECT_FALSE(r.reaches(kT0));
  EXPECT_FALSE(r.distanceAt(kT0).has_value());
  r.add({kT0, 0.0});
  r.add({kT0 + 1, 4.0});
  r.add({kT0 + 2, 10.0});
  EXPECT_TRUE(r.reaches(kT0 + 2));
  EXPECT_FALSE(r.reaches(kT0 + 2.1));
  EXPECT_DOUBLE_EQ(*r.distanceAt(kT0 + 1.5), 7.0);
  EXPECT_FALSE(r.distanceAt(kT0 + 0.5).has_value());  // its readings are gone: asked too late
}

TEST(OdometerResampler, UnorderedTimesAreRejected) {
  OdometerResampler r(2.0);
  r.add({kT0 + 1, 0.0});
  EXPECT_THROW(r.add({kT0 + 1, 1.0}), InputError);
  EXPECT_THROW(r.add({kT0, 1.0}), InputError);
}
