#include <gtest/gtest.h>

#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/odometer/epoch_increments.hpp"

using namespace ommgps;
using namespace ommgps::odometer;

namespace {

const GpsTime kT0(1400000000, 0.0);

std::vector<GpsTime> epochs(int first, int last) {
  std::vector<GpsTime> t;
  for (int i = first; i <= last; ++i) t.push_back(kT0 + i);
  return t;
}

}  // namespace

TEST(EpochIncrements, ReadingsOnTheEpochsAreUsedAsTheyAre) {
  const std::vector<OdometerReading> r{{kT0, 0.0}, {kT0 + 1, 4.0}, {kT0 + 2, 9.0}};
  const EpochIncrements out = incrementsAtEpochs(r, epochs(0, 2), {});
  ASSERT_EQ(out.epochs.size(), 3u);
  EXPECT_FALSE(out.epochs[0].dd_m.has_value());  // first epoch: no increment yet
  EXPECT_DOUBLE_EQ(*out.epochs[1].dd_m, 4.0);
  EXPECT_DOUBLE_EQ(*out.epochs[2].dd_m, 5.0);
  EXPECT_FALSE(out.epochs[1].interpolated);
  EXPECT_EQ(out.counts.interpolated, 0);
  EXPECT_EQ(out.counts.gaps, 0);
}

TEST(EpochIncrements, ReadingsBetweenEpochsAreInterpolated) {
  // Readings at t = 0.25, 1.25, 2.25 s with 0, 8, 20 m: the epochs at 1 and 2 s read
  // 0 + 0.75 * 8 = 6 and 8 + 0.75 * 12 = 17.
  const std::vector<OdometerReading> r{{kT0 + 0.25, 0.0}, {kT0 + 1.25, 8.0}, {kT0 + 2.25, 20.0}};
  const EpochIncrements out = incrementsAtEpochs(r, epochs(1, 2), {});
  EXPECT_DOUBLE_EQ(*out.epochs[0].cumulative_m, 6.0);
  EXPECT_DOUBLE_EQ(*out.epochs[1].cumulative_m, 17.0);
  EXPECT_DOUBLE_EQ(*out.epochs[1].dd_m, 11.0);
  EXPECT_TRUE(out.epochs[1].interpolated);
  EXPECT_EQ(out.counts.interpolated, 2);
}

TEST(EpochIncrements, MissingReadingsLeaveAGapAndTheNextIncrementSpansIt) {
  // Readings at 0, 1, 2, then nothing until 5, 6: 3 s apart exceeds max_interp_gap_s = 2.
  const std::vector<OdometerReading> r{
      {kT0, 0.0}, {kT0 + 1, 5.0}, {kT0 + 2, 10.0}, {kT0 + 5, 25.0}, {kT0 + 6, 31.0}};
  const EpochIncrements out = incrementsAtEpochs(r, epochs(0, 7), {});
  EXPECT_FALSE(out.epochs[3].cumulative_m.has_value());
  EXPECT_FALSE(out.epochs[4].dd_m.has_value());
  EXPECT_DOUBLE_EQ(*out.epochs[5].dd_m, 15.0);  // 25 - 10, travelled during the gap
  EXPECT_TRUE(out.epochs[5].after_gap);
  EXPECT_FALSE(out.epochs[6].after_gap);
  EXPECT_FALSE(out.epochs[7].cumulative_m.has_value());  // after the last reading
  EXPECT_EQ(out.counts.gaps, 3);
}

TEST(EpochIncrements, AGapOfExactlyTheLimitIsInterpolated) {
  const std::vector<OdometerReading> r{{kT0, 0.0}, {kT0 + 2, 10.0}};
  const EpochIncrements out = incrementsAtEpochs(r, epochs(0, 2), {});
  EXPECT_DOUBLE_EQ(*out.epochs[1].cumulative_m, 5.0);
  EXPECT_EQ(out.counts.gaps, 0);
}

TEST(EpochIncrements, CounterEventsLandOnTheirEpoch) {
  OdometerCounterParams p;
  p.modulus_counts = 100.0;
  const std::vector<OdometerReading> r{
      {kT0, 90.0}, {kT0 + 0.5, 95.0}, {kT0 + 1.5, 3.0}, {kT0 + 2.5, 7.0}};
  const EpochIncrements out = incrementsAtEpochs(r, epochs(0, 2), p);
  EXPECT_FALSE(out.epochs[1].events.wrap);
  EXPECT_TRUE(out.epochs[2].events.wrap);                           // the wrap happened in (1, 2]
  EXPECT_DOUBLE_EQ(*out.epochs[2].cumulative_m, 13.0 + 0.5 * 4.0);  // 95 -> 103 -> 107
  EXPECT_DOUBLE_EQ(*out.epochs[1].dd_m, 9.0);                       // 5 + 0.5 * 8 at t = 1
  EXPECT_EQ(out.counts.wraps, 1);
}

TEST(EpochIncrements, UnorderedTimesAreRejected) {
  const std::vector<OdometerReading> r{{kT0 + 1, 0.0}, {kT0 + 1, 1.0}};
  EXPECT_THROW(incrementsAtEpochs(r, epochs(0, 1), {}), InputError);
  EXPECT_THROW(incrementsAtEpochs({}, {kT0 + 1, kT0}, {}), InputError);
}
