#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ommgps/matching/criteria.hpp"

using namespace ommgps;
using namespace ommgps::matching;

namespace {

std::vector<gnss::SatId> sats(std::initializer_list<int> prns) {
  std::vector<gnss::SatId> s;
  for (int prn : prns) s.push_back({gnss::System::Gps, prn});
  return s;
}

// Heading north at 10 m/s, Raw 5 m east of Ref, both epochs alike: everything passes. No
// odometer unless a test gives one, so criterion 6 stays out of the other criteria's tests.
struct Scenario {
  MatchedFix prev{{105.0, 200.0}, {100.0, 200.0}, 5.0, sats({1, 2, 3, 5}), std::nullopt};
  MatchedFix cur{{105.0, 210.0}, {100.0, 210.0}, 5.0, sats({1, 2, 3, 5}), std::nullopt};
  CdopResult cdop;
  MatchingCriteriaParams p;
  Scenario() {
    cdop.rank = 2;
    cdop.dof = 8;
    cdop.sigma0 = 1.0;
    cdop.current_residual = 0.5;
  }
  CriteriaResult run() const { return evaluateCriteria(p, cur, prev, cdop); }
  // Moves the current Raw to a step of the given length and bearing from the previous Raw.
  void rawStep(double length, double bearing_deg) {
    const double b = bearing_deg * kDegToRad;
    cur.raw = prev.raw + length * Vec2(std::sin(b), std::cos(b));
  }
};

}  // namespace

TEST(MatchingCriteria, ReasonNamesAreStable) {
  EXPECT_EQ(reasonName(RejectReason::none), "none");
  EXPECT_EQ(reasonName(RejectReason::no_previous_raw), "no_previous_raw");
  EXPECT_EQ(reasonName(RejectReason::distance_error), "distance_error");
  EXPECT_EQ(reasonName(RejectReason::bearing_error), "bearing_error");
  EXPECT_EQ(reasonName(RejectReason::cdop_residual), "cdop_residual");
  EXPECT_EQ(reasonName(RejectReason::cdop_insufficient), "cdop_insufficient");
  EXPECT_EQ(reasonName(RejectReason::centreline_distance), "centreline_distance");
  EXPECT_EQ(reasonName(RejectReason::satellite_count), "satellite_count");
  EXPECT_EQ(reasonName(RejectReason::satellite_set), "satellite_set");
  EXPECT_EQ(reasonName(RejectReason::odometer_step), "odometer_step");
}

TEST(MatchingCriteria, ConsistentEpochsAreAccepted) {
  const CriteriaResult r = Scenario{}.run();
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(r.reason, RejectReason::none);
  EXPECT_DOUBLE_EQ(r.distance_error.value, 0.0);
  EXPECT_DOUBLE_EQ(r.bearing_error.value, 0.0);
  EXPECT_DOUBLE_EQ(r.cdop_residual.value, 1.0);
  EXPECT_DOUBLE_EQ(r.centreline_distance.value, 5.0);
}

TEST(MatchingCriteria, FirstEpochOfARunIsRejected) {
  Scenario s;
  const CriteriaResult r = evaluateCriteria(s.p, s.cur, std::nullopt, s.cdop);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.reason, RejectReason::no_previous_raw);
  EXPECT_TRUE(r.centreline_distance.evaluated);  // what can be checked still is
  EXPECT_FALSE(r.distance_error.evaluated);
  EXPECT_EQ(evaluateCriteria(s.p, std::nullopt, s.prev, s.cdop).reason, RejectReason::no_raw);
}

// Raw steps 15 m north while Ref steps 10 m: |15 - 10| = 5 is the maximum itself and passes.
TEST(MatchingCriteria, DistanceErrorAloneAndItsBoundary) {
  Scenario s;
  s.rawStep(15.0, 0.0);
  CriteriaResult r = s.run();
  EXPECT_TRUE(r.accepted);
  EXPECT_DOUBLE_EQ(r.distance_error.value, 5.0);
  s.rawStep(15.001, 0.0);
  r = s.run();
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.reason, RejectReason::distance_error);
  EXPECT_TRUE(r.bearing_error.pass);
}

TEST(MatchingCriteria, BearingErrorAloneAndItsBoundary) {
  Scenario s;
  s.rawStep(10.0, 40.0);
  CriteriaResult r = s.run();
  EXPECT_EQ(r.reason, RejectReason::bearing_error);
  EXPECT_NEAR(r.bearing_error.value, 40.0 * kDegToRad, 1e-12);
  EXPECT_NEAR(r.distance_error.value, 0.0, 1e-12);
  s.rawStep(10.0, 30.0 - 1e-7);
  EXPECT_TRUE(s.run().accepted);
  s.rawStep(10.0, 30.0 + 1e-7);
  EXPECT_EQ(s.run().reason, RejectReason::bearing_error);
}

TEST(MatchingCriteria, BearingWrapsAcrossSouth) {
  Scenario s;
  s.cur.ref = s.prev.ref + 10.0 * Vec2(std::sin(-179 * kDegToRad), std::cos(-179 * kDegToRad));
  s.rawStep(10.0, 179.0);
  const CriteriaResult r = s.run();
  EXPECT_NEAR(r.bearing_error.value, 2.0 * kDegToRad, 1e-9);
  EXPECT_TRUE(r.accepted);
}

TEST(MatchingCriteria, BearingIsSkippedWhenTheBusBarelyMoves) {
  Scenario s;
  s.cur.ref = s.prev.ref + Vec2(0.0, 1.5);
  s.rawStep(1.5, 90.0);  // east instead of north, but only 1.5 m
  CriteriaResult r = s.run();
  EXPECT_TRUE(r.accepted);
  EXPECT_TRUE(r.bearing_skipped);
  EXPECT_FALSE(r.bearing_error.evaluated);
  s.p.bearing_undefined_policy = UndefinedBearingPolicy::fail;
  EXPECT_EQ(s.run().reason, RejectReason::bearing_undefined);
  // Exactly min_disp_for_bearing_m has a bearing, and 90 deg fails it.
  s.p.bearing_undefined_policy = UndefinedBearingPolicy::skip;
  s.cur.ref = s.prev.ref + Vec2(0.0, 2.0);
  s.rawStep(2.0, 90.0);
  r = s.run();
  EXPECT_FALSE(r.bearing_skipped);
  EXPECT_EQ(r.reason, RejectReason::bearing_error);
}

TEST(MatchingCriteria, CdopResidualAloneAndItsBoundary) {
  Scenario s;
  s.cdop.sigma0 = 5.0;
  EXPECT_TRUE(s.run().accepted);
  s.cdop.sigma0 = 5.5;
  EXPECT_EQ(s.run().reason, RejectReason::cdop_residual);
  // The current-epoch statistic looks at |r_t| instead.
  s.cdop.sigma0 = 1.0;
  s.cdop.current_residual = -6.0;
  EXPECT_TRUE(s.run().accepted);
  s.p.cdop_resid_stat = CdopResidualStat::current;
  const CriteriaResult r = s.run();
  EXPECT_EQ(r.reason, RejectReason::cdop_residual);
  EXPECT_DOUBLE_EQ(r.cdop_residual.value, 6.0);
}

TEST(MatchingCriteria, CdopWithoutDegreesOfFreedomFollowsThePolicy) {
  Scenario s;
  s.cdop.sigma0.reset();
  s.cdop.dof = 0;
  EXPECT_EQ(s.run().reason, RejectReason::cdop_insufficient);
  s.p.cdop_insufficient_policy = InsufficientPolicy::pass;
  EXPECT_TRUE(s.run().accepted);
}

TEST(MatchingCriteria, CentrelineDistanceAloneAndTheGate) {
  Scenario s;
  s.cur.centreline_distance_m = 100.0;
  EXPECT_TRUE(s.run().accepted);
  s.cur.centreline_distance_m = 100.5;
  EXPECT_EQ(s.run().reason, RejectReason::centreline_distance);
  EXPECT_TRUE(withinGate(s.p, 100.0));
  EXPECT_FALSE(withinGate(s.p, 100.01));
}

TEST(MatchingCriteria, SatelliteCountAndSet) {
  Scenario s;
  s.cur.satellites = sats({1, 2, 3});
  CriteriaResult r = s.run();
  EXPECT_EQ(r.reason, RejectReason::satellite_count);
  EXPECT_DOUBLE_EQ(r.satellite_count.value, 1.0);
  s.p.require_same_nsat = false;
  EXPECT_TRUE(s.run().accepted);
  // Same count, one satellite swapped: passes by default, fails with require_same_satset.
  s.p.require_same_nsat = true;
  s.cur.satellites = sats({7, 1, 2, 3});
  EXPECT_TRUE(s.run().accepted);
  s.p.require_same_satset = true;
  r = s.run();
  EXPECT_EQ(r.reason, RejectReason::satellite_set);
  EXPECT_DOUBLE_EQ(r.satellite_set.value, 2.0);  // G05 gone, G07 new
}

// Criterion 6: Raw and Ref agree (a reflection along the street moves both), but the Ref
// step of 10 m disagrees with the calibrated odometer's; a value equal to its maximum passes.
TEST(MatchingCriteria, OdometerStepAloneAndItsBoundary) {
  Scenario s;
  s.cur.odometer_step_m = 8.0;
  s.p.max_odometer_step_error_m = 2.0;
  CriteriaResult r = s.run();
  EXPECT_TRUE(r.accepted);
  EXPECT_TRUE(r.odometer_step.evaluated);
  EXPECT_DOUBLE_EQ(r.odometer_step.value, 2.0);
  s.cur.odometer_step_m = 7.5;
  r = s.run();
  EXPECT_EQ(r.reason, RejectReason::odometer_step);
  EXPECT_DOUBLE_EQ(r.odometer_step.value, 2.5);
  EXPECT_TRUE(r.distance_error.pass && r.bearing_error.pass && r.cdop_residual.pass);
  // Infinity switches it off (the paper's five criteria) but keeps the value.
  s.p.max_odometer_step_error_m = std::numeric_limits<double>::infinity();
  r = s.run();
  EXPECT_TRUE(r.accepted);
  EXPECT_FALSE(r.odometer_step.evaluated);
  EXPECT_DOUBLE_EQ(r.odometer_step.value, 2.5);
  // Stopped: a 0.3 m Ref step against a 0 m odometer step passes, bearing or not.
  s.p.max_odometer_step_error_m = 2.0;
  s.cur.ref = s.prev.ref + Vec2(0.0, 0.3);
  s.rawStep(0.3, 0.0);
  s.cur.odometer_step_m = 0.0;
  r = s.run();
  EXPECT_TRUE(r.accepted);
  EXPECT_NEAR(r.odometer_step.value, 0.3, 1e-12);
}

TEST(MatchingCriteria, TheFirstFailureNamesTheRejectionAndAllValuesAreKept) {
  Scenario s;
  s.rawStep(20.0, 0.0);
  s.cur.satellites = sats({1, 2});
  s.cur.centreline_distance_m = 150.0;
  const CriteriaResult r = s.run();
  EXPECT_EQ(r.reason, RejectReason::distance_error);
  EXPECT_FALSE(r.centreline_distance.pass);
  EXPECT_FALSE(r.satellite_count.pass);
  EXPECT_DOUBLE_EQ(r.satellite_count.value, 2.0);
}
