// Doppler velocity against an independent construction: a receiver moving at a known
// velocity with a drifting clock, its Doppler built as minus the time derivative of the
// exact pseudorange (central difference of synthetic_sky's fixed-point pseudorange over
// +-0.5 s, so every term, satellite motion and clock drift, Earth rotation, comes from the
// pseudorange physics and none from the velocity model), then solved back.

#include <gtest/gtest.h>

#include "ommgps/gnss/measurement_model.hpp"
#include "ommgps/gnss/spp_solver.hpp"
#include "ommgps/gnss/spp_velocity.hpp"
#include "synthetic_sky.hpp"

namespace ommgps::gnss {
namespace {

using test::epochTime;

constexpr double kHalfStepS = 0.5;

struct MovingReceiver {
  Vec3 position, velocity;  // m, m/s ECEF at epochTime()
  double clock_m = 0.0, drift_mps = 0.0;

  test::Truth at(double dt) const {
    test::Truth t;
    t.position = position + velocity * dt;
    t.clock_m = {{System::Gps, clock_m + drift_mps * dt},
                 {System::Galileo, clock_m + 7.0 + drift_mps * dt}};
    return t;
  }
};

class SppVelocityTest : public ::testing::Test {
 protected:
  SppVelocityTest() {
    NavigationData data;
    for (System s : {System::Gps, System::Galileo}) {
      for (const auto& e : test::constellation(s, epochTime() - 600.0)) {
        data.kepler.push_back(e);
        sats_.push_back(e.sat);
      }
    }
    nav_.add(data);
    rx_.position = geodeticToEcef({52.5 * kDegToRad, 13.4 * kDegToRad, 80.0});
    rx_.velocity = Vec3(12.3, -4.5, 8.9);  // m/s, a car at 16 m/s
    rx_.clock_m = 12345.6;
    rx_.drift_mps = 55.5;  // m/s, 185 ns/s
    options_.use_ionosphere = options_.use_troposphere = false;
  }

  // The epoch at epochTime() with D1C = -(dP/dt) / lambda on every satellite.
  ObservationEpoch observeWithDoppler() const {
    const GpsTime t = epochTime();
    ObservationEpoch epoch = test::observe(nav_, sats_, t, rx_.at(0.0));
    for (auto& obs : epoch.sats) {
      const double before = test::pseudorange(nav_, obs.sat, t - kHalfStepS, rx_.at(-kHalfStepS));
      const double after = test::pseudorange(nav_, obs.sat, t + kHalfStepS, rx_.at(kHalfStepS));
      const auto sat = satelliteAtTransmission(nav_, obs.sat, t, obs.signals[0].value);
      Signal d;
      d.code[0] = 'D', d.code[1] = '1', d.code[2] = 'C';
      d.value = -(after - before) / (2 * kHalfStepS) * carrierHz(*sat) / kSpeedOfLight;
      obs.signals.push_back(d);
    }
    return epoch;
  }

  NavigationStore nav_;
  std::vector<SatId> sats_;
  MovingReceiver rx_;
  SppOptions options_;
};

TEST_F(SppVelocityTest, RecoversVelocityAndClockDrift) {
  options_.systems = {System::Gps, System::Galileo};
  const ObservationEpoch epoch = observeWithDoppler();
  ASSERT_GE(epoch.sats.size(), 8u);
  const SppSolution fix = SppSolver(options_).solve(epoch, nav_);
  ASSERT_TRUE(fix.ok()) << fix.reason;
  const auto v = solveVelocity(epoch, fix, nav_, options_);
  ASSERT_TRUE(v);
  // 3.4 um/s measured, the central difference's O(dt^2) term; with RTKLIB's Sagnac-rate
  // sign and without the 1 - Pdot/c scale of the satellite terms it was 6.6 mm/s.
  EXPECT_LT((v->velocity - rx_.velocity).norm(), 1e-5);
  EXPECT_NEAR(v->clock_drift_mps, rx_.drift_mps, 1e-5);
  EXPECT_EQ(v->nsat, fix.nsat);
}

TEST_F(SppVelocityTest, ABadDopplerIsExcludedAndTooFewGiveNone) {
  ObservationEpoch epoch = observeWithDoppler();
  const SppSolution fix = SppSolver(options_).solve(epoch, nav_);
  ASSERT_TRUE(fix.ok()) << fix.reason;
  ASSERT_GE(fix.nsat, 6);
  epoch.sats[0].signals[1].value += 50.0;  // Hz: ~9.5 m/s on one range rate
  const auto v = solveVelocity(epoch, fix, nav_, options_);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->nsat, fix.nsat - 1);
  EXPECT_LT((v->velocity - rx_.velocity).norm(), 1e-5);
  for (std::size_t i = 3; i < epoch.sats.size(); ++i) epoch.sats[i].signals.resize(1);
  EXPECT_FALSE(solveVelocity(epoch, fix, nav_, options_));  // 3 Doppler left (one bad)
}

}  // namespace
}  // namespace ommgps::gnss
