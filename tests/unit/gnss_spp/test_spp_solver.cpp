// The solver against exact synthetic truth: error-free pseudoranges built from the same
// physics must give back the position and clocks, aided, unaided, multi-system, with
// corrections and with a faulty satellite.

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "ommgps/gnss/measurement_model.hpp"
#include "ommgps/gnss/spp_correction.hpp"
#include "ommgps/gnss/spp_solver.hpp"
#include "ommgps/gnss/spp_validation.hpp"
#include "synthetic_sky.hpp"

namespace ommgps::gnss {
namespace {

using test::epochTime;

class SppSolverTest : public ::testing::Test {
 protected:
  SppSolverTest() {
    NavigationData data;
    for (System s : {System::Gps, System::Galileo}) {
      for (const auto& e : test::constellation(s, epochTime() - 600.0)) {
        data.kepler.push_back(e);
        sats_.push_back(e.sat);
      }
    }
    data.klobuchar = test::berlinKlobuchar();
    nav_.add(data);
    truth_.position = geodeticToEcef({52.5 * kDegToRad, 13.4 * kDegToRad, 80.0});
    truth_.clock_m = {{System::Gps, 12345.6}, {System::Galileo, 12360.1}};
  }

  std::vector<SatId> gps() const {
    std::vector<SatId> out;
    for (const auto& s : sats_) {
      if (s.system == System::Gps) out.push_back(s);
    }
    return out;
  }

  SppAiding apriori(double offset_m = 30.0) const {
    SppAiding a;
    a.apriori_ecef = truth_.position + Vec3(offset_m, -offset_m, offset_m / 2);
    return a;
  }

  NavigationStore nav_;
  std::vector<SatId> sats_;
  test::Truth truth_;
};

TEST_F(SppSolverTest, RecoversTruthWithoutAtmosphereFromEarthCentre) {
  SppOptions o;
  o.use_ionosphere = o.use_troposphere = false;
  const auto epoch = test::observe(nav_, gps(), epochTime(), truth_);
  ASSERT_GE(epoch.sats.size(), 5u);
  const SppSolution s = SppSolver(o).solve(epoch, nav_);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_LT((s.position - truth_.position).norm(), 1e-3);
  EXPECT_NEAR(s.receiver_clock_m.at(System::Gps), 12345.6, 1e-3);
  EXPECT_EQ(s.nsat, static_cast<int>(epoch.sats.size()));
  EXPECT_EQ(s.dof, s.nsat - 4);
  for (const auto& u : s.satellites) EXPECT_NEAR(u.residual_m, 0.0, 1e-3) << u.sat.str();
  EXPECT_TRUE(std::isfinite(s.dop.pdop));
  EXPECT_GT(s.dop.gdop, s.dop.pdop);
  EXPECT_TRUE(std::isnan(s.aided_dop.pdop));  // not aided
}

TEST_F(SppSolverTest, KlobucharAndSaastamoinenAreRemovedExactly) {
  truth_.atmosphere = true;
  const auto epoch = test::observe(nav_, gps(), epochTime(), truth_);
  const SppAiding a = apriori();
  const SppSolution s = SppSolver().solve(epoch, nav_, &a);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_LT((s.position - truth_.position).norm(), 1e-3);
  for (const auto& u : s.satellites) {
    EXPECT_GT(u.iono_m, 0.5);   // daytime Berlin: metres of delay
    EXPECT_GT(u.tropo_m, 2.3);  // at least the zenith delay
    // The model-corrected pseudorange is the Sagnac range plus the receiver clock.
    EXPECT_NEAR(u.corrected_pseudorange_m, sagnacRange(u.position, truth_.position) + 12345.6,
                1e-3);
  }
  // Without the models the same data is biased by metres, mostly upward.
  SppOptions off;
  off.use_ionosphere = off.use_troposphere = false;
  const SppSolution biased = SppSolver(off).solve(epoch, nav_, &a);
  EXPECT_GT((biased.position - truth_.position).norm(), 1.0);
}

// The models a caller evaluated at the a priori (the tight estimator's, shared with its
// ranges) give the very fix the solver's own evaluation gives, and the same truth.
TEST_F(SppSolverTest, CallersModelsAtTheAprioriGiveTheSameFix) {
  truth_.atmosphere = true;
  const auto epoch = test::observe(nav_, sats_, epochTime(), truth_);
  const SppOptions o;
  const auto candidates = MeasurementModel(o, nav_).candidates(epoch);
  SppAiding a = apriori();
  const SppSolution own = SppSolver(o).solve(epochTime(), candidates, nav_, &a);
  const auto models =
      MeasurementModel(o, nav_).evaluateAll(candidates, epochTime(), a.apriori_ecef);
  a.apriori_models = &models;
  const SppSolution shared = SppSolver(o).solve(epochTime(), candidates, nav_, &a);
  ASSERT_TRUE(own.ok()) << own.reason;
  ASSERT_TRUE(shared.ok()) << shared.reason;
  EXPECT_EQ(shared.position, own.position);
  EXPECT_EQ(shared.iterations, own.iterations);
  EXPECT_LT((shared.position - truth_.position).norm(), 1e-3);
}

// Within their radius the caller's models serve every iterate: the fix then keeps the
// atmosphere of the a priori, 7.5 m from the truth, which moves it by millimetres (at most
// about 1 mm of slant troposphere per metre, at 15 deg). Beyond the radius the solver evaluates
// its own, as at radius 0.
TEST_F(SppSolverTest, CallersModelsServeTheIteratesWithinTheirRadius) {
  truth_.atmosphere = true;
  const auto epoch = test::observe(nav_, sats_, epochTime(), truth_);
  const SppOptions o;
  const auto candidates = MeasurementModel(o, nav_).candidates(epoch);
  SppAiding a = apriori(5.0);
  const SppSolution own = SppSolver(o).solve(epochTime(), candidates, nav_, &a);
  const auto models =
      MeasurementModel(o, nav_).evaluateAll(candidates, epochTime(), a.apriori_ecef);
  a.apriori_models = &models;
  a.apriori_models_radius_m = 10.0;
  const SppSolution kept = SppSolver(o).solve(epochTime(), candidates, nav_, &a);
  ASSERT_TRUE(own.ok()) << own.reason;
  ASSERT_TRUE(kept.ok()) << kept.reason;
  ASSERT_EQ(kept.satellites.size(), models.size());
  for (std::size_t i = 0; i < models.size(); ++i) {
    EXPECT_EQ(kept.satellites[i].tropo_m, models[i].tropo_m) << models[i].sat.str();
    EXPECT_EQ(kept.satellites[i].iono_m, models[i].iono_m) << models[i].sat.str();
  }
  const double lag = (kept.position - truth_.position).norm();
  EXPECT_GT(lag, 1e-4);  // 3.1 mm measured
  EXPECT_LT(lag, 0.01);

  a.apriori_models_radius_m = 5.0;  // the fix is 7.5 m from the a priori
  const SppSolution beyond = SppSolver(o).solve(epochTime(), candidates, nav_, &a);
  ASSERT_TRUE(beyond.ok()) << beyond.reason;
  EXPECT_EQ(beyond.position, own.position);
  EXPECT_EQ(beyond.iterations, own.iterations);
}

TEST_F(SppSolverTest, HeightAidingWithThreeSatellitesIsExact) {
  SppOptions o;
  o.use_ionosphere = o.use_troposphere = false;
  o.max_satellites = 3;
  const auto epoch = test::observe(nav_, gps(), epochTime(), truth_);
  SppAiding a = apriori(50.0);
  a.height_m = 80.0;
  const SppSolution s = SppSolver(o).solve(epoch, nav_, &a);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_EQ(s.nsat, 3);
  EXPECT_EQ(s.dof, 0);
  EXPECT_TRUE(s.height_aided);
  EXPECT_LT((s.position - truth_.position).norm(), 1e-3);
  EXPECT_NEAR(ecefToGeodetic(s.position).h, 80.0, 1e-4);  // zero dof: h equals h_aid
  EXPECT_TRUE(std::isnan(s.dop.pdop));                    // < 4 satellites
  EXPECT_TRUE(std::isfinite(s.aided_dop.pdop));
  EXPECT_TRUE(std::isnan(s.sigma0));
  // The three highest satellites are kept.
  double lowest_kept = 90.0;
  for (const auto& u : s.satellites) lowest_kept = std::min(lowest_kept, u.azel.elevation);
  const SppSolution all = SppSolver().solve(epoch, nav_, &a);
  int higher = 0;
  for (const auto& u : all.satellites) higher += u.azel.elevation > lowest_kept + 1e-4;
  EXPECT_EQ(higher, 2);

  a.height_m = NAN;  // the same three satellites cannot be solved without the height
  const SppSolution unaided = SppSolver(o).solve(epoch, nav_, &a);
  EXPECT_EQ(unaided.status, SppStatus::TooFewObservations);
  EXPECT_NE(unaided.reason.find("3 observations for 4 unknowns"), std::string::npos);
}

TEST_F(SppSolverTest, OneClockPerSystemRecoversTheIntersystemBias) {
  SppOptions o;
  o.systems = {System::Gps, System::Galileo};
  o.use_ionosphere = o.use_troposphere = false;
  const auto epoch = test::observe(nav_, sats_, epochTime(), truth_);
  const SppSolution s = SppSolver(o).solve(epoch, nav_);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_LT((s.position - truth_.position).norm(), 1e-3);
  ASSERT_EQ(s.receiver_clock_m.size(), 2u);
  EXPECT_NEAR(s.receiver_clock_m.at(System::Galileo) - s.receiver_clock_m.at(System::Gps), 14.5,
              1e-3);
  EXPECT_EQ(s.covariance.rows(), 5);
  EXPECT_EQ(s.dof, s.nsat - 5);
}

TEST_F(SppSolverTest, CorrectionsAreAddedAndSatellitesWithoutOneAreDropped) {
  SppOptions o;
  o.use_ionosphere = o.use_troposphere = false;
  auto epoch = test::observe(nav_, gps(), epochTime(), truth_);
  epoch.sats[0].signals[0].value += 25.0;  // a 25 m error the correction removes
  PseudorangeCorrections prc;
  for (std::size_t i = 0; i + 1 < epoch.sats.size(); ++i) prc[epoch.sats[i].sat] = 0.0;
  prc[epoch.sats[0].sat] = -25.0;
  const SppAiding a = apriori();
  const SppSolution s = SppSolver(o).solve(epoch, nav_, &a, &prc);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_EQ(s.nsat, static_cast<int>(epoch.sats.size()) - 1);
  EXPECT_LT((s.position - truth_.position).norm(), 1e-3);
  EXPECT_DOUBLE_EQ(s.satellites[0].correction_m, -25.0);
}

TEST_F(SppSolverTest, PositionDomainShortcutEqualsTheReSolve) {
  // Two systems (two clock columns), atmosphere on, height-aided: corrections of metres
  // moved through H'W and the covariance give what iterating the re-solve gives.
  SppOptions o;
  o.systems = {System::Gps, System::Galileo};
  const auto epoch = test::observe(nav_, sats_, epochTime(), truth_);
  SppAiding a = apriori();
  a.height_m = 80.0;
  const SppSolver solver(o);
  const SppSolution raw = solver.solve(epoch, nav_, &a);
  ASSERT_TRUE(raw.ok()) << raw.reason;
  ASSERT_EQ(raw.receiver_clock_m.size(), 2u);
  PseudorangeCorrections prc;
  double v = 4.0;
  for (const auto& u : raw.satellites) {
    prc[u.sat] = v;
    v = -0.7 * v + 1.3;  // metres, no common pattern the clocks would absorb
  }
  a.apriori_ecef = raw.position;
  const SppSolution resolved = solver.solve(epoch, nav_, &a, &prc);
  ASSERT_TRUE(resolved.ok()) << resolved.reason;
  const auto shortcut = correctedPosition(raw, prc);
  ASSERT_TRUE(shortcut);
  EXPECT_GT((resolved.position - raw.position).norm(), 0.5);  // the corrections matter
  EXPECT_LT((*shortcut - resolved.position).norm(), 1e-3);

  prc.erase(raw.satellites[1].sat);  // one satellite uncorrected: re-solve instead
  EXPECT_FALSE(correctedPosition(raw, prc));
}

TEST_F(SppSolverTest, RaimExcludesTheFaultySatellite) {
  SppOptions o;
  o.use_ionosphere = o.use_troposphere = false;
  auto epoch = test::observe(nav_, gps(), epochTime(), truth_);
  ASSERT_GE(epoch.sats.size(), 6u);
  epoch.sats[2].signals[0].value += 80.0;
  const SppAiding a = apriori();
  const SppSolution flagged = SppSolver(o).solve(epoch, nav_, &a);
  EXPECT_EQ(flagged.status, SppStatus::ValidationFailed);
  EXPECT_NE(flagged.reason.find("chi-square"), std::string::npos);
  o.raim_fde = true;
  const SppSolution s = SppSolver(o).solve(epoch, nav_, &a);
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_EQ(s.excluded.size(), 1u);
  EXPECT_EQ(s.excluded[0], epoch.sats[2].sat);
  EXPECT_LT((s.position - truth_.position).norm(), 1e-3);
  // The default validates (issue 15): flagged as above, not passed on as ok.
  EXPECT_EQ(SppSolver().solve(epoch, nav_, &a).status, SppStatus::ValidationFailed);
  // Without validation the fault goes into the solution.
  o.validate = o.raim_fde = false;
  const SppSolution plain = SppSolver(o).solve(epoch, nav_, &a);
  EXPECT_TRUE(plain.ok());
  EXPECT_GT((plain.position - truth_.position).norm(), 5.0);
}

// ALGORITHMS.md 7.7 by hand, without atmosphere (no iono or tropo variance): 1/w =
// a^2 + (b/sin el)^2 + URA^2 + cb^2, and a^2 + b^2/sin el for the RTKLIB 2.4.2 form; the
// synthetic records' accuracy 2.0 m is URA index 0, 2.4 m.
TEST_F(SppSolverTest, ElevationWeightsByHand) {
  SppOptions o;
  o.use_ionosphere = o.use_troposphere = false;
  o.weighting = SppWeighting::Elevation;
  const auto epoch = test::observe(nav_, gps(), epochTime(), truth_);
  const Geodetic geo = ecefToGeodetic(truth_.position);
  const auto candidates = MeasurementModel(o, nav_).candidates(epoch);
  ASSERT_GE(candidates.size(), 5u);
  for (const SppCandidate& c : candidates) {
    SppSatellite squared, linear;
    MeasurementModel(o, nav_).evaluate(c, epochTime(), truth_.position, geo, false, squared);
    SppOptions lin = o;
    lin.weighting = SppWeighting::ElevationLinear;
    MeasurementModel(lin, nav_).evaluate(c, epochTime(), truth_.position, geo, false, linear);
    const double s = std::sin(squared.azel.elevation);
    EXPECT_NEAR(1.0 / squared.weight, 0.09 + 0.09 / (s * s) + 2.4 * 2.4 + 0.09, 1e-12);
    EXPECT_NEAR(1.0 / linear.weight, 0.09 + 0.09 / s + 2.4 * 2.4 + 0.09, 1e-12);
  }
}

// The default form (a^2 + b^2 / sin el): the URA term scaled by broadcast_variance_factor,
// the code terms by the C/N0 factor 10^((ref - C/N0)/10) below cn0_ref_dbhz (35 dB-Hz
// against 45 is a factor 10) and, for GLONASS, by glonass_code_factor^2 = 2.25.
TEST_F(SppSolverTest, BroadcastVarianceFactorCn0AndGlonassWeightsByHand) {
  SppOptions o;
  o.use_ionosphere = o.use_troposphere = false;
  o.broadcast_variance_factor = 0.5;
  o.cn0_ref_dbhz = 45.0;
  const auto epoch = test::observe(nav_, gps(), epochTime(), truth_);
  const Geodetic geo = ecefToGeodetic(truth_.position);
  for (SppCandidate c : MeasurementModel(o, nav_).candidates(epoch)) {
    SppSatellite u;
    for (const double cn0 : {0.0, 50.0, 35.0}) {  // none in the file, strong, weak
      c.snr_dbhz = cn0;
      MeasurementModel(o, nav_).evaluate(c, epochTime(), truth_.position, geo, false, u);
      const double s = std::sin(u.azel.elevation), factor = cn0 == 35.0 ? 10.0 : 1.0;
      EXPECT_NEAR(1.0 / u.weight, (0.09 + 0.09 / s) * factor + 0.5 * 2.4 * 2.4 + 0.09, 1e-12);
    }
    c.sat.sat.system = System::Glonass;  // the same state, weighed as GLONASS
    c.snr_dbhz = 0.0;
    MeasurementModel(o, nav_).evaluate(c, epochTime(), truth_.position, geo, false, u);
    const double s = std::sin(u.azel.elevation);
    EXPECT_NEAR(1.0 / u.weight, (0.09 + 0.09 / s) * 2.25 + 0.5 * 2.4 * 2.4 + 0.09, 1e-12);
    // With the ionosphere, sigma_I = 0.5 x its delay on L1: the channel-0 G1 delay times
    // (1602 / 1575.42)^2 = 1.03402804.
    SppOptions iono = o;
    iono.use_ionosphere = true;
    MeasurementModel(iono, nav_).evaluate(c, epochTime(), truth_.position, geo, true, u);
    ASSERT_GT(u.iono_m, 1.0);
    EXPECT_NEAR(1.0 / u.weight,
                (0.09 + 0.09 / s) * 2.25 + 0.5 * 2.4 * 2.4 + 0.09 +
                    std::pow(0.5 * u.iono_m * 1.03402804, 2),
                1e-6);
  }
}

// BeiDou takes its own Klobuchar set where the navigation header has one (BDSA/BDSB),
// else the GPS set scaled from L1 to B1I by (1575.42 / 1561.098)^2 = 1.0184328.
TEST(MeasurementModelIonosphere, BeidouOwnParametersElseGpsScaled) {
  NavigationData d;
  d.klobuchar = test::berlinKlobuchar();
  const KlobucharParameters bds{{1.1176e-08, 2.9802e-08, -4.1723e-07, 6.5565e-07},
                                {1.4131e+05, -5.2429e+05, 1.3107e+06, -1.3107e+06}};
  const Geodetic rx{30.5 * kDegToRad, 114.3 * kDegToRad, 30.0};
  const AzEl ae{45.0 * kDegToRad, 40.0 * kDegToRad};
  const GpsTime t = GpsTime::fromWeekTow(2111, 4 * 86400.0 + 6 * 3600.0 + 14.0);
  SatelliteAtTransmission c01;
  c01.sat = {System::Beidou, 1};
  const SppOptions o;
  const double gps_l1 = klobucharDelay(*d.klobuchar, rx, ae, t);
  EXPECT_NEAR(*MeasurementModel(o, NavigationStore(d)).ionosphere(c01, rx, ae, t),
              gps_l1 * 1.0184328, 1e-6);
  d.beidou_klobuchar = bds;
  const NavigationStore with_bds(d);
  EXPECT_NEAR(*MeasurementModel(o, with_bds).ionosphere(c01, rx, ae, t), 5.05200, 1e-4);
  SatelliteAtTransmission g01;
  g01.sat = {System::Gps, 1};
  EXPECT_EQ(*MeasurementModel(o, with_bds).ionosphere(g01, rx, ae, t), gps_l1);
  EXPECT_FALSE(MeasurementModel(o, NavigationStore()).ionosphere(c01, rx, ae, t));
}

TEST_F(SppSolverTest, MaskIsTakenAtTheAprioriPosition) {
  SppOptions o;
  o.use_ionosphere = o.use_troposphere = false;
  const auto epoch = test::observe(nav_, gps(), epochTime(), truth_, -90.0);  // whole sky
  const SppAiding a = apriori();
  const SppSolution s = SppSolver(o).solve(epoch, nav_, &a);
  ASSERT_TRUE(s.ok()) << s.reason;
  int above = 0;
  for (const auto& obs : epoch.sats) {
    const auto sat = satelliteAtTransmission(nav_, obs.sat, epoch.time, obs.signals[0].value);
    const Vec3 los = (sat->position - a.apriori_ecef).normalized();
    above += azimuthElevation(ecefToGeodetic(a.apriori_ecef), los).elevation >= 15.0 * kDegToRad;
  }
  EXPECT_EQ(s.nsat, above);
  EXPECT_LT(s.nsat, static_cast<int>(epoch.sats.size()));
}

// The geometry's own condition number, |N|_1 |N^-1|_1 of the converged normal matrix N (the
// inverse of the covariance), against max_condition on either side of it.
TEST_F(SppSolverTest, ConditionLimitOnEitherSideOfTheGeometrysCondition) {
  SppOptions o;
  const auto epoch = test::observe(nav_, gps(), epochTime(), truth_);
  const SppAiding a = apriori();
  const SppSolution good = SppSolver(o).solve(epoch, nav_, &a);
  ASSERT_TRUE(good.ok()) << good.reason;
  const auto norm1 = [](const Eigen::MatrixXd& m) {
    return m.cwiseAbs().colwise().sum().maxCoeff();
  };
  const double condition = norm1(good.covariance.inverse()) * norm1(good.covariance);
  ASSERT_GT(condition, 10.0);
  o.max_condition = 2.0 * condition;
  EXPECT_TRUE(SppSolver(o).solve(epoch, nav_, &a).ok());
  o.max_condition = 0.1 * condition;
  const SppSolution refused = SppSolver(o).solve(epoch, nav_, &a);
  EXPECT_EQ(refused.status, SppStatus::SingularGeometry);
}

TEST_F(SppSolverTest, EmptyEpochSaysWhy) {
  ObservationEpoch empty;
  empty.time = epochTime();
  const SppSolution s = SppSolver().solve(empty, nav_);
  EXPECT_EQ(s.status, SppStatus::NoSatellites);
  EXPECT_FALSE(s.reason.empty());
  EXPECT_TRUE(std::isnan(s.position.x()));
}

TEST(ChiSquare, TableAndWilsonHilferty) {
  EXPECT_DOUBLE_EQ(chiSquareQuantile(1, 0.001), 10.8);
  EXPECT_DOUBLE_EQ(chiSquareQuantile(10, 0.001), 29.6);
  // chi2(0.999, 20) = 45.315, chi2(0.99, 5) = 15.086 (statistical tables).
  EXPECT_NEAR(chiSquareQuantile(20, 0.001), 45.315, 0.15);
  EXPECT_NEAR(chiSquareQuantile(5, 0.01), 15.086, 0.1);
}

}  // namespace
}  // namespace ommgps::gnss
