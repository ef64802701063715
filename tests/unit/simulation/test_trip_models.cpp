// Vehicle motion, odometer, beacons, the published route line and the random streams, each
// checked against the simulator's own truth.
#include <gtest/gtest.h>

#include <cmath>

#include "ommgps/simulation/beacons.hpp"
#include "ommgps/simulation/odometer_model.hpp"
#include "ommgps/simulation/published_route.hpp"
#include "ommgps/simulation/random.hpp"
#include "ommgps/simulation/receiver_clock.hpp"
#include "ommgps/simulation/vehicle_motion.hpp"

namespace ommgps::sim {
namespace {

constexpr double kLength = 3000.0;

Trajectory trip(const VehicleOptions& o, std::vector<Halt>* halts_out = nullptr,
                uint64_t seed = 3) {
  Rng rng(seed);
  const auto halts = planHalts(o, kLength, {1200.0, 2100.0}, rng);
  if (halts_out) *halts_out = halts;
  return simulateMotion(o, halts, rng);
}

TEST(Random, SameSeedSameStreamAndForksIndependent) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
  EXPECT_NE(Rng(42).fork("odometer").next(), Rng(42).fork("canyon").next());
  EXPECT_EQ(Rng(42).fork("odometer").next(), Rng(42).fork("odometer").next());
}

TEST(Random, NormalDeviatesHaveUnitMoments) {
  Rng rng(9);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x, sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);    // 4.5 sigma of the mean
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);  // 4.7 sigma of the variance
}

// A straight 20 km centre-line along x, published with a 2 m lateral error over 200 m: the
// vertices' y is that error. Its RMS is 2 m within the sampling error of about 50
// independent stretches (25 %), and its correlation 200 m on is 1/e (0.37) within 0.15; the
// line still runs from the centre-line's first x to its last. With no error the line is the
// centre-line itself. Either way the line states its sigma as its accuracy_m.
TEST(PublishedRoute, LateralErrorHasItsSigmaAndCorrelationLength) {
  io::RouteLine centre;
  centre.vertices = {{0.0, 0.0}, {20000.0, 0.0}};
  TripGeometry g;
  EXPECT_EQ(publishedRoute(centre, g, Rng(5)).vertices, centre.vertices);
  EXPECT_EQ(publishedRoute(centre, g, Rng(5)).accuracy_m, 0.0);
  g.published_error_m = 2.0;
  g.published_error_length_m = 200.0;
  const io::RouteLine published = publishedRoute(centre, g, Rng(5));
  EXPECT_EQ(published.accuracy_m, 2.0);  // as its publisher states it
  const geo::Polyline& v = published.vertices;
  ASSERT_EQ(v.size(), 4001u);  // every 5 m
  EXPECT_DOUBLE_EQ(v.front().x(), 0.0);
  EXPECT_DOUBLE_EQ(v.back().x(), 20000.0);
  double sum2 = 0.0, lagged = 0.0;
  constexpr std::size_t kLag = 40;  // 200 m
  for (std::size_t k = 0; k < v.size(); ++k) {
    sum2 += v[k].y() * v[k].y();
    if (k + kLag < v.size()) lagged += v[k].y() * v[k + kLag].y();
  }
  const double var = sum2 / v.size();
  EXPECT_NEAR(std::sqrt(var), 2.0, 0.5);
  EXPECT_NEAR(lagged / (v.size() - kLag) / var, std::exp(-1.0), 0.15);
}

TEST(VehicleMotion, StopsDwellsAndRespectsLimits) {
  VehicleOptions o;
  std::vector<Halt> halts;
  const Trajectory t = trip(o, &halts);
  const auto& s = t.samples();
  EXPECT_NEAR(s.back().chainage_m, kLength, 1e-9);
  EXPECT_EQ(s.back().speed_mps, 0.0);
  for (size_t i = 1; i < s.size(); ++i) {
    ASSERT_GE(s[i].chainage_m, s[i - 1].chainage_m);
    const double a = (s[i].speed_mps - s[i - 1].speed_mps) / t.step();
    ASSERT_LE(a, o.acceleration_mps2 + 1e-9);
    ASSERT_GE(a, -2.0 * o.braking_mps2 - 1e-9);
  }
  int stops = 0;
  for (const Halt& h : halts) {
    if (h.kind == HaltKind::RouteEnd) continue;
    const double t0 = t.timeAtChainage(h.chainage_m);
    if (h.speed_mps == 0.0) {
      ++stops;
      // Standing at the halt for the whole dwell.
      for (double dt = 0.1; dt < h.dwell_s - 0.1; dt += 1.0) {
        EXPECT_NEAR(t.at(t0 + dt).chainage_m, h.chainage_m, 1e-9);
      }
      EXPECT_GT(t.at(t0 + h.dwell_s + 3.0).chainage_m, h.chainage_m);
    } else if (h.speed_mps < 100.0) {
      EXPECT_LE(t.at(t0).speed_mps, h.speed_mps + 0.1);  // slow through the turn
    }
  }
  EXPECT_GE(stops, 7);  // ~350 m apart over 3 km, plus red lights
}

TEST(Odometer, DistanceTimesTrueScaleIsTruthWithinQuantisation) {
  VehicleOptions v;
  const Trajectory t = trip(v);
  OdometerOptions o;
  o.scale_drift_per_hour = o.scale_load_step_sd = o.slip_fraction = 0.0;
  Rng rng(5);
  const auto samples = simulateOdometer(o, t, rng);
  ASSERT_EQ(samples.size(), static_cast<size_t>(std::floor(t.duration())) + 1);
  const double c = samples.front().true_scale;
  EXPECT_NE(c, 1.0);
  for (const auto& s : samples) {
    const double odometer_m = s.count / o.pulses_per_metre;
    const double truth = t.at(s.time_s).chainage_m;
    EXPECT_LE(odometer_m * c, truth + 1e-6);
    EXPECT_GT(odometer_m * c, truth - c / o.pulses_per_metre - 1e-6);
  }
}

TEST(Odometer, DriftingScaleStillMatchesStepByStep) {
  const Trajectory t = trip(VehicleOptions{});
  OdometerOptions o;
  o.slip_fraction = 0.0;
  Rng rng(11);
  const auto s = simulateOdometer(o, t, rng);
  double lo = 10.0, hi = 0.0, reconstructed = 0.0;
  for (size_t k = 1; k < s.size(); ++k) {
    lo = std::min(lo, s[k].true_scale), hi = std::max(hi, s[k].true_scale);
    reconstructed += (s[k].count - s[k - 1].count) / o.pulses_per_metre * s[k].true_scale;
  }
  EXPECT_GT(hi - lo, 0.003);  // it does drift ...
  EXPECT_LT(hi - lo, 0.08);   // ... by a few percent at most
  // Summed per-second products: the quantisation does not accumulate, scale changes within a
  // second do (at most the per-second change times a second's distance, summed).
  EXPECT_NEAR(reconstructed, t.samples().back().chainage_m, 2.0 / o.pulses_per_metre + 0.5);
}

TEST(Odometer, WheelSlipLosesTheBrakingShare) {
  const Trajectory t = trip(VehicleOptions{});
  OdometerOptions o;
  o.scale_drift_per_hour = o.scale_load_step_sd = o.scale_initial_sd = 0.0;
  o.slip_fraction = 0.0;
  Rng r1(2), r2(2);
  const auto clean = simulateOdometer(o, t, r1);
  o.slip_fraction = 0.1;
  const auto slipping = simulateOdometer(o, t, r2);
  double braking_m = 0.0;
  for (size_t i = 1; i < t.samples().size(); ++i) {
    if (t.samples()[i].acceleration_mps2 < -o.slip_deceleration_mps2) {
      braking_m += t.samples()[i].chainage_m - t.samples()[i - 1].chainage_m;
    }
  }
  ASSERT_GT(braking_m, 50.0);
  const double lost = (clean.back().count - slipping.back().count) / o.pulses_per_metre;
  EXPECT_NEAR(lost, 0.1 * braking_m, 1.0 / o.pulses_per_metre);
}

TEST(Odometer, MissingSamplesAtTheConfiguredRate) {
  const Trajectory t = trip(VehicleOptions{});
  OdometerOptions o;
  o.missing_probability = 0.2;
  Rng rng(4);
  const auto s = simulateOdometer(o, t, rng);
  const double missing =
      std::count_if(s.begin(), s.end(), [](const auto& x) { return !x.logged; }) /
      static_cast<double>(s.size());
  EXPECT_NEAR(missing, 0.2, 4.0 * std::sqrt(0.2 * 0.8 / s.size()));
}

TEST(Beacons, EvenlySpreadAndDetectedJustAfterPassing) {
  const Trajectory t = trip(VehicleOptions{});
  Rng rng(8);
  const auto beacons = placeBeacons(BeaconOptions{}, kLength, t, rng);
  ASSERT_EQ(beacons.size(), 13u);
  for (const auto& b : beacons) {
    EXPECT_NEAR(b.chainage_m, kLength * (b.id - 0.5) / 13.0, 1e-9);
    EXPECT_NEAR(t.at(b.passed_s).chainage_m, b.chainage_m, 0.01);
    EXPECT_LT(t.at(b.passed_s - 0.05).chainage_m, b.chainage_m);
    EXPECT_GE(b.detected_s, b.passed_s);
    EXPECT_LT(b.detected_s, b.passed_s + 1.0);
  }
}

TEST(ReceiverClock, StepsByOneMillisecondWhenTheBiasRunsOff) {
  ReceiverClockOptions o;
  o.drift_max = 1e-6;  // fast oscillators: resets within hours
  int resets = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    Rng rng(seed);
    const auto clock = simulateReceiverClock(o, 4 * 3600, rng);
    for (size_t k = 1; k < clock.size(); ++k) {
      const double step = clock[k].bias_s - clock[k - 1].bias_s;
      if (std::fabs(step) > 1e-4) {
        ++resets;
        EXPECT_NEAR(std::fabs(step), 1e-3, 2e-6);
      } else {  // between steps the bias advances by the drift, up to its 2e-10 s walk
        EXPECT_NEAR(step, clock[k - 1].drift, 1e-9);
      }
      EXPECT_LE(std::fabs(clock[k].bias_s), o.reset_threshold_s + 2e-6);
    }
  }
  EXPECT_GE(resets, 3);
}

}  // namespace
}  // namespace ommgps::sim
