// The OMMGPS loop, and the tight estimator, on given fixes (GPS-derived coordinates mode)
// along an L-shaped route, against the trajectory the fixes were made from.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/engine/paper/ommgps_engine.hpp"
#include "ommgps/engine/tight/tight_estimator.hpp"
#include "ommgps/geo/polyline.hpp"

using namespace ommgps;

namespace {

constexpr double kSpeed = 10.0;     // m/s along the route line
constexpr double kOdoScale = 1.05;  // the odometer reads 5 % long: C = 1 / 1.05

struct Trip {
  geo::Frames frames{"EPSG:27700"};
  geo::Polyline centre{{529000.0, 181000.0}, {529000.0, 181600.0}, {529600.0, 181600.0}};
  geo::Route centreline{centre};
  geo::Route route{geo::offsetLeft(centre, 5.0)};

  Vec2 truth(double t) const { return route.atChainage2d(kSpeed * t).point; }

  // A fix at time t: the truth plus a constant bias and a small deterministic wobble.
  gnss::PositionFix fix(double t, const Vec2& extra = Vec2::Zero()) const {
    const Vec2 en =
        truth(t) + Vec2(3.0, -2.0) + 0.3 * Vec2(std::sin(1.7 * t), std::cos(2.3 * t)) + extra;
    const Geodetic g = frames.geodetic(en);
    gnss::PositionFix f;
    f.time = GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0}) + t;
    f.lat = g.lat;
    f.lon = g.lon;
    f.nsat = 7;
    return f;
  }
};

struct TripRun {
  std::vector<engine::EpochSolution> epochs;
  std::vector<double> errors;  // Out to truth, m
};

TripRun run(const Trip& trip, double seconds, const std::function<Vec2(double)>& extra,
            const engine::EngineParameters& params = {}) {
  engine::OmmgpsEngine engine({trip.centreline, trip.route, trip.frames}, params);
  TripRun r;
  for (double t = 0.0; t <= seconds; t += 1.0) {
    const gnss::PositionFix f = trip.fix(t, extra(t));
    engine::EpochInput in;
    in.time = f.time;
    in.fix = &f;
    in.odometer_m = kOdoScale * kSpeed * t;
    r.epochs.push_back(engine.push(in));
    const auto& e = r.epochs.back();
    r.errors.push_back(e.position ? (e.position->point - trip.truth(t)).norm() : NAN);
  }
  return r;
}

Vec2 none(double) {
  return Vec2::Zero();
}

// The tight estimator on the trip's route, with its parameters as `tune` sets them.
engine::TightEstimator tightOn(const Trip& trip,
                               const std::function<void(engine::TightParameters&)>& tune) {
  engine::EngineParameters params;
  params.estimator = engine::EstimatorKind::tight;
  tune(params.tight);
  return engine::TightEstimator({trip.centreline, trip.route, trip.frames}, params, {});
}

}  // namespace

TEST(EngineFixMode, CalibratesTheOdometerAndFollowsTheRoute) {
  const Trip trip;
  const TripRun r = run(trip, 110.0, none);
  int accepted = 0;
  for (const auto& e : r.epochs) accepted += e.accepted;
  // The first two epochs cannot be accepted (no previous Raw, then a CDOP fit without dof).
  EXPECT_GE(accepted, 100);
  // dD = C dd with dd 5 % long: C = 1/1.05 to the noise of 0.3 m wobbles over 10 m steps.
  const auto& last = r.epochs.back().calibration;
  ASSERT_TRUE(last.ct);
  EXPECT_NEAR(*last.ct, 1.0 / kOdoScale, 0.01);
  EXPECT_NEAR(last.c_global, 1.0 / kOdoScale, 0.003);
  // Out stays on the route line near the truth. On the first leg the snap removes the
  // cross-track part of the (3, -2) m bias but not the along-track 2 m. Past the corner the
  // position-domain virtual DGPS correction learnt on the first leg (the east offset, now
  // along-track) carries on: the road geometry makes the whole bias observable.
  double after_corner = 0.0;
  int n = 0;
  // The position is seeded by the first accepted epoch; before it there is none.
  size_t seeded = 0;
  while (seeded < r.epochs.size() && !r.epochs[seeded].position) ++seeded;
  EXPECT_LE(seeded, 3u);
  for (size_t i = seeded; i < r.errors.size(); ++i) {
    EXPECT_LT(r.errors[i], 4.0) << "epoch " << i;
    if (i > 70) after_corner += r.errors[i], ++n;
  }
  EXPECT_LT(after_corner / n, 1.5);
}

TEST(EngineFixMode, RejectsAJumpAndBridgesItWithTheOdometer) {
  const Trip trip;
  const TripRun r = run(trip, 60.0, [](double t) {
    return t >= 30.0 && t <= 32.0 ? Vec2(25.0, 15.0) : Vec2::Zero();
  });
  for (int t = 30; t <= 33; ++t) {
    const auto& e = r.epochs[t];
    EXPECT_FALSE(e.accepted) << "t=" << t;
    EXPECT_EQ(e.source, engine::PositionSource::odometer);
    EXPECT_LT(r.errors[t], 4.0) << "t=" << t;
  }
  EXPECT_EQ(r.epochs[30].reject, matching::RejectReason::distance_error);
  // The jumped Raws stay in the 10 s CDOP window until t = 42 and spoil its fit; then the
  // fixes are trusted again.
  EXPECT_EQ(r.epochs[40].reject, matching::RejectReason::cdop_residual);
  for (int t = 44; t <= 60; ++t) EXPECT_TRUE(r.epochs[t].accepted) << "t=" << t;
}

// A reflection along the street moves Raw and Ref alike by 15 m along the road for three
// epochs: criteria 1-5 see nothing, criterion 6 (Ref step against C dd) sees the jump.
TEST(EngineFixMode, AnAlongTrackJumpIsCaughtOnlyByTheOdometerStep) {
  const Trip trip;
  const auto jump = [](double t) {
    return t >= 30.0 && t <= 32.0 ? Vec2(0.0, 15.0) : Vec2::Zero();
  };
  const TripRun r = run(trip, 40.0, jump);
  EXPECT_FALSE(r.epochs[30].accepted);
  EXPECT_EQ(r.epochs[30].reject, matching::RejectReason::odometer_step);
  EXPECT_NEAR(r.epochs[30].criteria.odometer_step.value, 15.0 - 0.5, 1.5);  // C dd = 10.5 m
  for (int t = 30; t <= 33; ++t) EXPECT_LT(r.errors[t], 4.0) << "t=" << t;

  engine::EngineParameters paper;
  paper.criteria.max_odometer_step_error_m = std::numeric_limits<double>::infinity();
  const TripRun p = run(trip, 40.0, jump, paper);
  EXPECT_TRUE(p.epochs[30].accepted);
  EXPECT_GT(p.errors[31], 10.0);  // Out walks on from the accepted, jumped Ref'
}

TEST(EngineFixMode, FarFixesAreOutsideTheGate) {
  const Trip trip;
  const TripRun r =
      run(trip, 20.0, [](double t) { return t >= 10.0 ? Vec2(150.0, 0.0) : Vec2::Zero(); });
  const auto& e = r.epochs[12];
  ASSERT_TRUE(e.raw);
  EXPECT_FALSE(e.raw->within_gate);
  EXPECT_EQ(e.reject, matching::RejectReason::no_raw);
  EXPECT_EQ(e.source, engine::PositionSource::odometer);
  EXPECT_LT(r.errors[12], 4.0);
}

TEST(EngineFixMode, AFixOffTheRoutesGridIsNoRawAndTheTripGoesOn) {
  // A wild fix (lat 5.159, lon 91: the Bay of Bengal, far outside British National Grid,
  // found by the trip fuzzer) has no grid position: that epoch has no Raw, nothing throws.
  const Trip trip;
  engine::OmmgpsEngine engine({trip.centreline, trip.route, trip.frames}, {});
  engine::EpochSolution e;
  for (int t = 0; t <= 12; ++t) {
    gnss::PositionFix f = trip.fix(t);
    if (t == 10) {
      f.lat = 5.159 * kDegToRad;
      f.lon = 91.0 * kDegToRad;
    }
    engine::EpochInput in;
    in.time = f.time;
    in.fix = &f;
    in.odometer_m = kOdoScale * kSpeed * t;
    e = engine.push(in);
    if (t == 10) {
      EXPECT_FALSE(e.raw);
      EXPECT_NE(e.no_raw_reason.find("not on the route's grid"), std::string::npos)
          << e.no_raw_reason;
      EXPECT_EQ(e.source, engine::PositionSource::odometer);
    }
  }
  ASSERT_TRUE(e.position);
  EXPECT_LT((e.position->point - trip.truth(12.0)).norm(), 5.0);
}

TEST(EngineFixMode, NonFiniteInputsAreInputErrors) {
  const Trip trip;
  engine::OmmgpsEngine engine({trip.centreline, trip.route, trip.frames}, {});
  gnss::PositionFix f = trip.fix(0.0);
  engine::EpochInput in;
  in.time = f.time;
  in.fix = &f;
  in.odometer_m = NAN;
  EXPECT_THROW(engine.push(in), InputError);
  in.odometer_m = 0.0;
  f.lat = INFINITY;
  EXPECT_THROW(engine.push(in), InputError);
}

// An AVL trip that begins off its route (a layover, a deadhead: every fix beyond the gate),
// then joins it, without an odometer. The smoothed track walks back from the filter's start
// only over the epochs since the last fix off the route: before it the vehicle was not on
// the route, and walking back at the start's speed would place it there with a bound of
// kilometres. Epochs with no fix since then are still walked back.
TEST(TightFixMode, TheSmoothedTrackDoesNotWalkBackPastAFixOffTheRoute) {
  const Trip trip;
  const auto smoothedTimes = [&](bool off_first) {
    engine::EngineParameters params;
    params.estimator = engine::EstimatorKind::tight;
    std::vector<double> times;
    const GpsTime t0 = trip.fix(0.0).time;
    engine::TightEstimator tight(
        {trip.centreline, trip.route, trip.frames}, params,
        [&](const engine::SmoothedEpoch& e) { times.push_back(e.time - t0); });
    for (double t = 0.0; t <= 80.0; t += 1.0) {
      const bool off = off_first && t < 30.0;
      const gnss::PositionFix f = trip.fix(t, off ? Vec2(150.0, 0.0) : Vec2::Zero());
      engine::EpochInput in;
      in.time = f.time;
      if (t < 30.0 || t >= 35.0) in.fix = &f;  // 30-34 s: epochs without a fix
      tight.push(in);
    }
    tight.finish();
    return times;
  };
  const auto on_route = smoothedTimes(false);
  ASSERT_FALSE(on_route.empty());
  EXPECT_EQ(on_route.front(), 0.0);  // every epoch placed
  const auto joined = smoothedTimes(true);
  ASSERT_FALSE(joined.empty());
  EXPECT_EQ(joined.front(), 30.0);  // the epochs without a fix since the last one off it
  EXPECT_EQ(joined.back(), 80.0);
}

// A bus that leaves its route (a detour: every fix 150 m west of the first leg, beyond the
// gate), without an odometer. The filter coasts on at its last speed while its chainage
// sigma stays within the reacquisition window (100 m here); past it the position is lost
// and the epochs have none, instead of a coasting one with a bound of kilometres, until a
// fix on the route starts the filter again where the bus is.
TEST(TightFixMode, OffTheRouteTheCoastingPositionIsLostThenFoundAgain) {
  const Trip trip;
  engine::TightEstimator tight = tightOn(trip, [](auto& p) { p.reacquire_window_m = 100.0; });
  std::vector<engine::EpochSolution> out;
  for (double t = 0.0; t <= 90.0; t += 1.0) {
    const bool detour = t >= 10.0 && t < 50.0;
    const gnss::PositionFix f = trip.fix(t, detour ? Vec2(-150.0, 0.0) : Vec2::Zero());
    engine::EpochInput in;
    in.time = f.time;
    in.fix = &f;
    out.push_back(tight.push(in));
  }
  tight.finish();
  int coasting = 0, lost = 0;
  for (int t = 10; t < 50; ++t) {
    if (out[t].position) {
      ++coasting;
      EXPECT_LE(out[t].estimate.sigma_along_m, 100.0) << t;
      EXPECT_EQ(lost, 0) << t;  // once lost, lost until a fix on the route
    } else {
      ++lost;
    }
  }
  EXPECT_GT(coasting, 5);
  EXPECT_GT(lost, 5);
  ASSERT_TRUE(out[50].position);
  EXPECT_EQ(out[50].source, engine::PositionSource::gps);
  EXPECT_LT((out[50].position->point - trip.truth(50.0)).norm(), 10.0);
  EXPECT_LT((out.back().position->point - trip.truth(90.0)).norm(), 10.0);
}

// A fix every 10 s and an odometer that slips 80 m ahead at 30 s (a wheel spun on ice): the
// state, sure of the odometer, votes the fixes out. Once three of them have been voted out
// over longer than their errors last (fix_correlation_s, 15 s here), they are independent
// witnesses against it, and the filter restarts at the latest: the fixes of 30, 40 and 50 s,
// 20 s from first to last, move it at 50 s (measured: 86-92 m off before, at most 6.7 m after,
// while the odometer scale is learnt again; 77-92 m on to the end without the rule).
TEST(TightFixMode, FixesThatOutvoteTheStateForLongerThanTheirErrorsLastMoveIt) {
  const Trip trip;
  engine::TightEstimator tight = tightOn(trip, [](auto& p) { p.fix_correlation_s = 15.0; });
  std::vector<double> errors;
  for (double t = 0.0; t <= 110.0; t += 1.0) {
    const gnss::PositionFix f = trip.fix(t);
    engine::EpochInput in;
    in.time = f.time;
    if (std::fmod(t, 10.0) == 0.0) in.fix = &f;
    in.odometer_m = kOdoScale * (kSpeed * t + (t >= 30.0 ? 80.0 : 0.0));
    const engine::EpochSolution e = tight.push(in);
    errors.push_back(e.position ? (e.position->point - trip.truth(t)).norm() : NAN);
  }
  for (int t = 30; t < 50; ++t) EXPECT_GT(errors[t], 80.0) << t;  // the fixes voted out
  for (int t = 50; t <= 110; ++t) EXPECT_LT(errors[t], 10.0) << t;
}
