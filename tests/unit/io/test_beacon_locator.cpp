// io::BeaconLocator on a hand-built out-and-back route: the leg the track was on at each
// detection time, the whole-route fallback, and the error for a beacon off the route. The
// expected foot points, chainages and tangents are worked out by hand below.

#include "ommgps/io/beacon_locator.hpp"

#include <gtest/gtest.h>

#include "ommgps/core/input_error.hpp"

using namespace ommgps;

namespace {

// R: east 800 m along y = 0, 18 m south, back west along y = -18. Chainage: 0-800 out,
// 800-818 the turn, 818-1618 back; x = 400 is at s = 400 out and s = 1218 back.
const geo::Route kOutAndBack(geo::Polyline{{0, 0}, {800, 0}, {800, -18}, {0, -18}});
// 6 m south of the outbound leg, 12 m north of the return one: the nearest point of R is on
// the way out.
const Vec2 kBetweenLegs(400, -6);
const GpsTime kStart = GpsTime::fromWeekTow(2300, 0.0);

// The bus at 10 m/s along R from t = 0 to 161 s (the whole route), one epoch a second.
void driveAlongR(io::BeaconLocator& locator) {
  for (int t = 0; t <= 161; ++t) locator.add({kStart + t, Vec2::Zero(), 10.0 * t, {}});
}

void expectLocated(const evaluation::Beacon& b, const Vec2& truth, double s, const Vec2& tangent) {
  EXPECT_NEAR((b.truth - truth).norm(), 0.0, 1e-9) << b.id;
  EXPECT_NEAR(b.chainage_m, s, 1e-9) << b.id;
  ASSERT_TRUE(b.tangent) << b.id;
  EXPECT_NEAR((*b.tangent - tangent).norm(), 0.0, 1e-12) << b.id;
}

// The same point detected on the way back (at 121.8 s the bus passes x = 400 westbound; at
// 122 s the track is at s = 1220, whose window [1170, 1420] holds only the return leg), on
// the way out (40 s: s = 400) and after the track (500 s: no prediction, the whole route).
// Given out of time order: the locator sorts them by time, the output keeps their order.
TEST(BeaconLocator, TakesTheLegTheTrackWasOnAtTheDetectionTime) {
  io::BeaconLocator locator({{"back", kStart + 122.0, kBetweenLegs, 2},
                             {"out", kStart + 40.0, kBetweenLegs, 3},
                             {"late", kStart + 500.0, kBetweenLegs, 4}},
                            "beacons.csv");
  driveAlongR(locator);
  const auto b = locator.locate(kOutAndBack, geo::RouteParameters{});
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].id, "back");
  expectLocated(b[0], {400, -18}, 1218.0, {-1, 0});
  EXPECT_EQ(b[1].id, "out");
  expectLocated(b[1], {400, 0}, 400.0, {1, 0});
  EXPECT_EQ(b[2].id, "late");
  expectLocated(b[2], {400, 0}, 400.0, {1, 0});
  EXPECT_EQ(b[0].t, kStart + 122.0);

  const auto unlocated = locator.detections();  // ids and times only, in input order
  ASSERT_EQ(unlocated.size(), 3u);
  EXPECT_EQ(unlocated[1].id, "out");
  EXPECT_EQ(unlocated[1].t, kStart + 40.0);
}

// With the beacon limit at 10 m, the return leg (12 m) is too far: the track is taken to be
// far off, and the whole route's nearest point (6 m, outbound) is the truth.
TEST(BeaconLocator, FallsBackToTheWholeRouteWhenTheWindowedFootIsTooFar) {
  io::BeaconLocator locator({{"back", kStart + 122.0, kBetweenLegs, 2}}, "beacons.csv");
  driveAlongR(locator);
  geo::RouteParameters rp;
  rp.beacon_max_offset_m = 10.0;
  const auto b = locator.locate(kOutAndBack, rp);
  ASSERT_EQ(b.size(), 1u);
  expectLocated(b[0], {400, 0}, 400.0, {1, 0});
}

// 100 m north of the outbound leg: farther than the 50 m limit anywhere on R.
TEST(BeaconLocator, ABeaconOffTheRouteIsAnInputErrorNamingItsLine) {
  io::BeaconLocator locator(
      {{"ok", kStart + 40.0, kBetweenLegs, 2}, {"far", kStart + 60.0, {600, 100}, 3}},
      "layer 'beacons'");
  driveAlongR(locator);
  try {
    locator.locate(kOutAndBack, geo::RouteParameters{});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "layer 'beacons'");
    EXPECT_EQ(e.line(), 3);
    EXPECT_STREQ(e.what(),
                 "layer 'beacons':3: beacon 'far' is 100.000000 m from the route line: expected "
                 "at most 50.000000 m (wrong CRS or route?)");
  }
}

}  // namespace
