// The post-processing bridge on a straight 2D route, against chainages computed by hand.
#include <gtest/gtest.h>

#include <vector>

#include "ommgps/engine/paper/odometer_bridging.hpp"

using namespace ommgps;

namespace {

const geo::Route& straightRoute() {
  static const geo::Route route(geo::Polyline{{0.0, 0.0}, {0.0, 1000.0}});  // s = N
  return route;
}

GpsTime at(double t) {
  return GpsTime(1400000000, 0.0) + t;
}

// An epoch at time t with odometer step dd: an anchor (accepted, Ref' at s_ref) or an
// odometer epoch whose causal position is at s_causal.
engine::EpochSolution epoch(double t, double dd, double s, bool anchor, double factor = 1.0) {
  engine::EpochSolution e;
  e.time = at(t);
  e.dd_m = dd;
  e.calibration.factor = factor;
  e.position = straightRoute().atChainage3d(s);
  e.accepted = anchor;
  if (anchor) e.ref_adjusted = e.position;
  return e;
}

struct Received {
  double t;
  double s3;
  bool anchor;
};

}  // namespace

// Before the first anchor: walked back with the causal factor 0.9. Between anchors at 100 m
// and 150 m with 40 m of odometer, the epoch without a position's 10 m included:
// 100 + 50 * (20, 20, 30) / 40. After the last anchor: the causal position.
TEST(OdometerBridging, ClosesEachBridgeAtBothAnchors) {
  std::vector<Received> got;
  engine::OdometerBridging bridge(straightRoute(), [&](const engine::BridgedPosition& b) {
    got.push_back({b.time - at(0), b.position.s3, b.anchor});
  });
  bridge.add(epoch(0, 0.0, 70.0, false, 0.9));
  bridge.add(epoch(1, 20.0, 95.0, false, 0.9));
  bridge.add(epoch(2, 10.0, 100.0, true, 0.9));  // 30 m of odometer since t = 0
  engine::EpochSolution no_position = epoch(3, 10.0, 0.0, false);
  no_position.position.reset();  // counted in the odometer, never given out
  bridge.add(no_position);
  bridge.add(epoch(4, 10.0, 118.0, false));
  bridge.add(epoch(5, -3.0, 118.0, false));  // a negative step counts as 0
  bridge.add(epoch(6, 10.0, 129.0, false));
  bridge.add(epoch(7, 10.0, 150.0, true));
  bridge.add(epoch(8, 10.0, 161.0, false));
  EXPECT_EQ(got.size(), 7u);  // the last epoch waits for an anchor or finish()
  bridge.finish();

  const std::vector<Received> want = {{0, 100.0 - 0.9 * 30.0, false},
                                      {1, 100.0 - 0.9 * 10.0, false},
                                      {2, 100.0, true},
                                      {4, 125.0, false},
                                      {5, 125.0, false},
                                      {6, 137.5, false},
                                      {7, 150.0, true},
                                      {8, 161.0, false}};
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_DOUBLE_EQ(got[i].t, want[i].t) << i;
    EXPECT_NEAR(got[i].s3, want[i].s3, 1e-9) << i;
    EXPECT_EQ(got[i].anchor, want[i].anchor) << i;
  }
}
