#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/odometer/odometer_counter.hpp"

using namespace ommgps::odometer;

namespace {

struct Fed {
  std::vector<double> dd;
  std::vector<CounterEvents> events;
};

Fed feed(OdometerCounter& c, const std::vector<double>& readings) {
  Fed f;
  for (double r : readings) {
    const CounterStep s = c.next(r);
    if (!s.valid) continue;
    f.dd.push_back(s.dd_m);
    f.events.push_back(s.events);
  }
  return f;
}

OdometerCounter counterWithModulus(double modulus, double metres_per_count = 1.0) {
  OdometerCounterParams p;
  p.modulus_counts = modulus;
  p.metres_per_count = metres_per_count;
  return OdometerCounter(p);
}

void expectSteps(const Fed& f, const std::vector<double>& want) {
  ASSERT_EQ(f.dd.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(f.dd[i], want[i], 1e-9) << i;
}

}  // namespace

TEST(OdometerCounter, MetresPassThroughAsDifferences) {
  OdometerCounter c{OdometerCounterParams{}};
  EXPECT_FALSE(c.next(1000.0).valid);  // nothing to difference against yet
  expectSteps(feed(c, {1005.0, 1012.5, 1020.0}), {5.0, 7.5, 7.5});
  EXPECT_DOUBLE_EQ(c.distance(), 20.0);
}

TEST(OdometerCounter, SixteenBitPulseCounterWraps) {
  OdometerCounter c = counterWithModulus(65536.0, 0.1);
  const Fed f = feed(c, {65500.0, 65530.0, 20.0, 60.0});
  expectSteps(f, {3.0, 2.6, 4.0});  // 30, 26 (= 6 + 20 across the wrap) and 40 pulses
  EXPECT_TRUE(f.events[1].wrap);
  EXPECT_FALSE(f.events[0].wrap || f.events[2].wrap);
  EXPECT_EQ(c.counts().wraps, 1);
}

TEST(OdometerCounter, ThirtyTwoBitCounterWraps) {
  OdometerCounter c = counterWithModulus(4294967296.0);
  expectSteps(feed(c, {4294967290.0, 5.0}), {11.0});
  EXPECT_EQ(c.counts().wraps, 1);
}

// Wrap is tested first: near the top of the counter a restart from 0 reads as a roll-over.
TEST(OdometerCounter, DropNearTheModulusIsAWrapNotAReset) {
  OdometerCounter c = counterWithModulus(65536.0);
  expectSteps(feed(c, {65000.0, 3.0}), {539.0});
  EXPECT_EQ(c.counts().resets, 0);
}

TEST(OdometerCounter, ResetMidTripRestartsFromTheNewReading) {
  OdometerCounter c{OdometerCounterParams{}};
  const Fed f = feed(c, {4990.0, 5000.0, 3.0, 8.0});
  expectSteps(f, {10.0, 3.0, 5.0});  // the restarted counter counted 3 m since 0
  EXPECT_TRUE(f.events[1].reset);
  EXPECT_EQ(c.counts().resets, 1);
  EXPECT_EQ(c.counts().reversals, 0);
  EXPECT_DOUBLE_EQ(c.distance(), 18.0);
}

TEST(OdometerCounter, SmallDropIsBackwardsNotAReset) {
  OdometerCounter c{OdometerCounterParams{}};
  const Fed f = feed(c, {50.0, 3.0});  // 47 m is less than reset_min_drop_m
  expectSteps(f, {0.0});
  EXPECT_TRUE(f.events[0].reversed);
  EXPECT_EQ(c.counts().resets, 0);
}

TEST(OdometerCounter, BackwardsIsClampedAgainstTheHighestReading) {
  OdometerCounter c{OdometerCounterParams{}};
  const Fed f = feed(c, {100.0, 100.2, 100.1, 100.3});
  expectSteps(f, {0.2, 0.0, 0.1});  // 100.3 - 100.2: the jitter adds nothing
  EXPECT_TRUE(f.events[1].reversed);
  EXPECT_EQ(c.counts().reversals, 1);
  EXPECT_NEAR(c.distance(), 0.3, 1e-12);
}

TEST(OdometerCounter, ReverseIsKeptWhenAllowed) {
  OdometerCounterParams p;
  p.allow_reverse = true;
  OdometerCounter c(p);
  const Fed f = feed(c, {100.0, 100.2, 100.1, 100.3});
  expectSteps(f, {0.2, -0.1, 0.2});
  EXPECT_TRUE(f.events[1].reversed);
  EXPECT_NEAR(c.distance(), 0.3, 1e-12);
}

TEST(OdometerCounter, BadReadingsNameTheirIndex) {
  OdometerCounter c = counterWithModulus(65536.0);
  c.next(1.0);
  try {
    c.next(65536.0);
    FAIL() << "a reading at the modulus must be rejected";
  } catch (const ommgps::InputError& e) {
    EXPECT_EQ(e.source(), "odometer reading 1");
  }
  EXPECT_THROW(c.next(std::nan("")), ommgps::InputError);
  EXPECT_THROW(counterWithModulus(0.0, 0.0), ommgps::InputError);
}
