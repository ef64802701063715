#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/odometer/odometer_calibration.hpp"

using namespace ommgps::odometer;
using Branch = CalibrationBranch;

namespace {

std::optional<CalibrationSample> sample(double dD, double dd) {
  return CalibrationSample{dD, dd};
}
const std::optional<CalibrationSample> kOdoOnly;

// k = 2 < l = 4, gamma = rho = 0.5: the run-in has a blend phase (j = 2, 3).
OdometerCalibrationParams blendParams(BlendOrigin origin) {
  OdometerCalibrationParams p;
  p.k = 2;
  p.l = 4;
  p.gamma = 0.5;
  p.rho = 0.5;
  p.blend_j_origin = origin;
  return p;
}

}  // namespace

TEST(OdometerCalibration, BranchNamesAreStable) {
  EXPECT_EQ(branchName(Branch::gps_not_runin), "gps_not_runin");
  EXPECT_EQ(branchName(Branch::gps_runin_j_lt_k), "gps_runin_j_lt_k");
  EXPECT_EQ(branchName(Branch::gps_runin_j_ge_k), "gps_runin_j_ge_k");
  EXPECT_EQ(branchName(Branch::odo_only), "odo_only");
}

// Paper defaults k = l = 10: the first 10 samples use the global C (C_init, since the global
// C is not updated while j < k), then C_t; the C^0 blend never runs (G19).
TEST(OdometerCalibration, PaperDefaultsGiveTenRunInSamplesThenSteady) {
  OdometerCalibration cal{OdometerCalibrationParams{}};
  std::vector<double> ratios;
  for (int i = 0; i < 40; ++i) {
    const double dd = 5.0 + (i % 7);
    const double ratio = 1.0 + 0.01 * (i % 5);
    ratios.push_back(ratio);
    const CalibrationStep s = cal.update(sample(ratio * dd, dd));
    ASSERT_NE(s.branch, Branch::gps_runin_j_ge_k) << i;
    if (i < 10) {
      EXPECT_EQ(s.branch, Branch::gps_runin_j_lt_k) << i;
      EXPECT_EQ(s.factor, 1.0) << i;
      EXPECT_FALSE(s.ct.has_value()) << i;
      EXPECT_EQ(s.j, i + 1);
      EXPECT_EQ(s.n, 1);
    } else {
      EXPECT_EQ(s.branch, Branch::gps_not_runin) << i;
      ASSERT_TRUE(s.ct.has_value());
      EXPECT_EQ(s.factor, *s.ct);
      EXPECT_EQ(s.j, 10);
      EXPECT_EQ(s.n, i - 8);
      EXPECT_FALSE(s.return_gps);  // 6m always returns the odometer position
    }
  }
  EXPECT_EQ(cal.window().samples().size(), 11u);
}

// G11: with no run-in the first sample goes through Algorithms 3 and 4 at once.
TEST(OdometerCalibration, FirstGlobalUpdateGivesTheSampleRatio) {
  OdometerCalibrationParams p;
  p.l = 0;
  OdometerCalibration cal(p);
  const CalibrationStep s = cal.update(sample(9.3, 10.0));
  EXPECT_EQ(s.branch, Branch::gps_not_runin);
  EXPECT_DOUBLE_EQ(s.c_global, 0.93);
  EXPECT_DOUBLE_EQ(*s.ct, 0.93);
  EXPECT_DOUBLE_EQ(cal.global().gsum1(), 93.0);
  EXPECT_EQ(s.n, 2);
}

// dD = C* dd exactly: every estimate is C* whatever gamma, k, rho (ALGORITHMS.md 4.8). l > k
// so that the blend branch runs too.
TEST(OdometerCalibration, ExactScaleIsRecoveredForAnyParameters) {
  constexpr double kScale = 0.9731;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> dd(0.5, 14.0);
  for (double gamma : {0.3, 0.8, 1.0}) {
    for (int k : {0, 3, 10}) {
      for (double rho : {0.2, 0.8}) {
        OdometerCalibrationParams p;
        p.gamma = gamma;
        p.k = k;
        p.l = k + 4;
        p.rho = rho;
        OdometerCalibration cal(p);
        int blends = 0;
        for (int i = 0; i < 60; ++i) {
          const double d = dd(rng);
          const CalibrationStep s = cal.update(i % 9 == 8 ? kOdoOnly : sample(kScale * d, d));
          if (s.ct) {
            EXPECT_NEAR(*s.ct, kScale, 1e-12);
          }
          if (s.n > 1) {
            EXPECT_NEAR(s.c_global, kScale, 1e-12);
          }
          if (s.c0) {
            EXPECT_NEAR(*s.c0, kScale, 1e-12);
            ++blends;
          }
          if (s.branch != Branch::gps_runin_j_lt_k && s.n > 1) {
            EXPECT_NEAR(s.factor, kScale, 1e-12);
          }
        }
        EXPECT_EQ(blends, 4) << "gamma " << gamma << " k " << k << " rho " << rho;
      }
    }
  }
}

// l > k exercises C^0 = rho^j C + (1 - rho^j) C_t (Algorithm 5). k = 2, l = 4, gamma = rho =
// 0.5, dd = 10 throughout, dD = 11, 12, 10, 9, 13 (ratios r = 1.1, 1.2, 1.0, 0.9, 1.3). With
// equal dd, C_t is the gamma-weighted mean of the ratios in the window, C their plain mean.
//  s1 j=0 <k: f = C_init = 1                       window [r1]
//  s2 j=1 <k: f = 1                                window [r1 r2]
//  s3 j=2 >=k: window [r1 r2 r3], C = r3 = 1.0 (first global update)
//      Ct = (.25*1.1 + .5*1.2 + 1.0)/1.75 = 1.875/1.75 = 1.0714285714
//      C0 = .25*1.0 + .75*1.0714285714 = 1.0535714286
//  s4 j=3 >=k: r1 popped, window [r2 r3 r4], C = (1.0 + 0.9)/2 = 0.95
//      Ct = (.25*1.2 + .5*1.0 + .9)/1.75 = 1.7/1.75 = 0.9714285714
//      C0 = .125*.95 + .875*0.9714285714 = .11875 + .85 = 0.96875
//  s5 j=4 = l: steady, window [r3 r4 r5], Ct = (.25*1.0 + .5*.9 + 1.3)/1.75 = 2/1.75
//      = 1.1428571429, C = (1.0 + 0.9 + 1.3)/3 = 1.0666666667, f = Ct
//  odometer only: f = the last Ct
TEST(OdometerCalibration, RunInBlendMatchesTheHandComputation) {
  OdometerCalibration cal(blendParams(BlendOrigin::runin_start));
  const double dD[] = {11.0, 12.0, 10.0, 9.0, 13.0};
  std::vector<CalibrationStep> steps;
  for (double v : dD) steps.push_back(cal.update(sample(v, 10.0)));
  steps.push_back(cal.update(kOdoOnly));

  EXPECT_EQ(steps[0].branch, Branch::gps_runin_j_lt_k);
  EXPECT_EQ(steps[1].branch, Branch::gps_runin_j_lt_k);
  EXPECT_DOUBLE_EQ(steps[0].factor, 1.0);
  EXPECT_DOUBLE_EQ(steps[1].factor, 1.0);
  EXPECT_EQ(steps[2].branch, Branch::gps_runin_j_ge_k);
  EXPECT_NEAR(steps[2].c_global, 1.0, 1e-12);
  EXPECT_NEAR(*steps[2].ct, 1.875 / 1.75, 1e-12);
  EXPECT_NEAR(*steps[2].c0, 1.0535714285714286, 1e-12);
  EXPECT_NEAR(steps[2].factor, 1.0535714285714286, 1e-12);
  EXPECT_EQ(steps[3].branch, Branch::gps_runin_j_ge_k);
  EXPECT_NEAR(steps[3].c_global, 0.95, 1e-12);
  EXPECT_NEAR(*steps[3].ct, 1.7 / 1.75, 1e-12);
  EXPECT_NEAR(steps[3].factor, 0.96875, 1e-12);
  EXPECT_EQ(steps[4].branch, Branch::gps_not_runin);
  EXPECT_FALSE(steps[4].c0.has_value());
  EXPECT_NEAR(steps[4].factor, 2.0 / 1.75, 1e-12);
  EXPECT_NEAR(steps[4].c_global, 3.2 / 3.0, 1e-12);
  EXPECT_EQ(steps[5].branch, Branch::odo_only);
  EXPECT_NEAR(steps[5].factor, 2.0 / 1.75, 1e-12);
}

TEST(OdometerCalibration, BlendFromAfterKStartsAtTheGlobalFactor) {
  OdometerCalibration cal(blendParams(BlendOrigin::after_k));
  for (double v : {11.0, 12.0}) cal.update(sample(v, 10.0));
  EXPECT_NEAR(cal.update(sample(10.0, 10.0)).factor, 1.0, 1e-12);  // rho^0 C = C = r3
  // rho^1: .5 * .95 + .5 * 0.9714285714
  EXPECT_NEAR(cal.update(sample(9.0, 10.0)).factor, 0.5 * 0.95 + 0.5 * 1.7 / 1.75, 1e-12);
}

TEST(OdometerCalibration, OdometerOnlyEpochsUseTheLastCt) {
  OdometerCalibration cal{OdometerCalibrationParams{}};
  // Before any C_t exists the held factor is the one used last (the global C, C_init here).
  EXPECT_EQ(cal.update(kOdoOnly).factor, 1.0);
  CalibrationStep last;
  for (int i = 0; i < 15; ++i) last = cal.update(sample(10.2 + 0.1 * (i % 3), 10.0));
  ASSERT_TRUE(last.ct.has_value());
  for (int i = 0; i < 5; ++i) {
    const CalibrationStep s = cal.update(kOdoOnly);
    EXPECT_EQ(s.branch, Branch::odo_only);
    EXPECT_EQ(s.factor, *last.ct);
    EXPECT_FALSE(s.sample_rejected);
  }
}

// Paper 2.3.1: GPS for 3 s, none for 2 s, repeated. Under Algorithm 6 every return resets
// the window and j, so j never reaches k = 10, C_t never exists and the factor stays at the
// never-updated global C. Under 6m the run-in completes once and C_t keeps its history
// across the dropouts.
TEST(OdometerCalibration, IntermittentGpsStarvesAlgorithm6ButNot6m) {
  constexpr double kScale = 1.05;
  OdometerCalibrationParams p6;
  p6.algorithm = CalibrationAlgorithm::alg6;
  OdometerCalibration alg6(p6);
  OdometerCalibration alg6m{OdometerCalibrationParams{}};
  std::vector<double> pushed;
  int resets = 0;
  for (int burst = 0; burst < 30; ++burst) {
    for (int i = 0; i < 3; ++i) {
      const double dd = 4.0 + burst % 4 + i;
      pushed.push_back(dd);
      const CalibrationStep s6 = alg6.update(sample(kScale * dd, dd));
      EXPECT_EQ(s6.branch, Branch::gps_runin_j_lt_k);
      EXPECT_EQ(s6.factor, 1.0);
      EXPECT_FALSE(s6.ct.has_value());
      EXPECT_LE(s6.j, 3);
      resets += s6.reset;
      const CalibrationStep s6m = alg6m.update(sample(kScale * dd, dd));
      EXPECT_FALSE(s6m.reset);
      if (pushed.size() > 10) {
        EXPECT_EQ(s6m.branch, Branch::gps_not_runin);
        EXPECT_NEAR(s6m.factor, kScale, 1e-12);
      }
    }
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(alg6.update(kOdoOnly).factor, 1.0);
      const CalibrationStep odo = alg6m.update(kOdoOnly);
      if (pushed.size() > 10) {
        EXPECT_NEAR(odo.factor, kScale, 1e-12);
      }
    }
  }
  EXPECT_EQ(resets, 29);  // every burst but the first restarts the run-in
  EXPECT_EQ(alg6.window().samples().size(), 3u);
  // 6m: the window holds the 11 newest samples, spanning four bursts and three dropouts.
  const auto& w = alg6m.window().samples();
  ASSERT_EQ(w.size(), 11u);
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(w[i].dd, pushed[pushed.size() - 11 + i]);
}

TEST(OdometerCalibration, Algorithm6ReturnsGpsOnceTheRunInIsOver) {
  OdometerCalibrationParams p;
  p.algorithm = CalibrationAlgorithm::alg6;
  p.k = p.l = 2;
  OdometerCalibration cal(p);
  EXPECT_FALSE(cal.update(sample(10.0, 10.0)).return_gps);
  EXPECT_FALSE(cal.update(sample(10.0, 10.0)).return_gps);
  const CalibrationStep s = cal.update(sample(10.0, 10.0));
  EXPECT_EQ(s.branch, Branch::gps_not_runin);
  EXPECT_TRUE(s.return_gps);
  EXPECT_FALSE(cal.update(kOdoOnly).return_gps);
  const CalibrationStep back = cal.update(sample(10.0, 10.0));  // GPS returns: new run-in
  EXPECT_TRUE(back.reset);
  EXPECT_EQ(back.branch, Branch::gps_runin_j_lt_k);
  EXPECT_FALSE(back.ct.has_value());  // C_t before the cut-out is forgotten [P]
}

TEST(OdometerCalibration, LongOutageRestartsTheRunInWhenAsked) {
  OdometerCalibrationParams p;
  p.k = p.l = 2;
  p.reset_after_outage_epochs = 3;
  OdometerCalibration cal(p);
  for (int i = 0; i < 4; ++i) cal.update(sample(10.0, 10.0));
  cal.update(kOdoOnly);
  cal.update(kOdoOnly);
  EXPECT_FALSE(cal.update(sample(10.0, 10.0)).reset);  // two epochs: kept
  for (int i = 0; i < 3; ++i) cal.update(kOdoOnly);
  const CalibrationStep s = cal.update(sample(10.0, 10.0));
  EXPECT_TRUE(s.reset);
  EXPECT_EQ(s.branch, Branch::gps_runin_j_lt_k);
  EXPECT_EQ(s.j, 1);
  EXPECT_EQ(cal.window().samples().size(), 1u);
}

TEST(OdometerCalibration, StationaryWindowKeepsThePreviousCt) {
  OdometerCalibrationParams p;
  p.k = 1;
  p.l = 0;
  OdometerCalibration cal(p);
  EXPECT_DOUBLE_EQ(cal.update(sample(10.4, 10.0)).factor, 1.04);
  cal.update(sample(0.0, 0.0));
  const CalibrationStep s = cal.update(sample(0.0, 0.0));  // window [0 0]: sum2 = 0
  EXPECT_DOUBLE_EQ(*s.ct, 1.04);
  EXPECT_DOUBLE_EQ(s.factor, 1.04);
}

TEST(OdometerCalibration, GuardsRejectOutliersAndClampTheFactor) {
  OdometerCalibrationParams p;
  p.l = 0;
  p.outlier_gate = true;
  p.clamp_factor = true;
  OdometerCalibration cal(p);
  // |13 - 1.0 * 10| = 3 equals the gate max(2, 0.3 * 10) = 3: the boundary passes.
  const CalibrationStep first = cal.update(sample(13.0, 10.0));
  EXPECT_FALSE(first.sample_rejected);
  EXPECT_DOUBLE_EQ(*first.ct, 1.3);
  EXPECT_DOUBLE_EQ(first.factor, 1.2);  // clamped to c_max
  // Held factor is the unclamped C_t 1.3: |20 - 13| = 7 > 3 is dropped.
  const CalibrationStep gated = cal.update(sample(20.0, 10.0));
  EXPECT_TRUE(gated.sample_rejected);
  EXPECT_EQ(gated.branch, Branch::odo_only);
  EXPECT_EQ(cal.window().samples().size(), 1u);
}

TEST(OdometerCalibration, BadInputIsReported) {
  OdometerCalibration cal{OdometerCalibrationParams{}};
  EXPECT_THROW(cal.update(sample(std::nan(""), 1.0)), ommgps::InputError);
  OdometerCalibrationParams p;
  p.gamma = 0.0;
  EXPECT_THROW(OdometerCalibration{p}, ommgps::InputError);
  p = {};
  p.rho = 1.0;
  EXPECT_THROW(OdometerCalibration{p}, ommgps::InputError);
  p = {};
  p.k = 0;
  p.fifo_mode = FifoMode::paper_literal;
  EXPECT_THROW(OdometerCalibration{p}, ommgps::InputError);
}

// ALGORITHMS.md 4.8: the recursion (consistent mode, resynchronised every 1000 updates)
// equals the direct window sum to 1e-12 relative over 1e6 random samples with random gaps.
TEST(OdometerCalibration, RecursionEqualsDirectOverAMillionSamples) {
  OdometerCalibrationParams direct_p;
  OdometerCalibrationParams recursive_p;
  recursive_p.sum_eval = SumEval::recursive;
  OdometerCalibration direct(direct_p), recursive(recursive_p);
  std::mt19937_64 rng(2006);
  std::uniform_real_distribution<double> dd(0.0, 16.0), scale(0.85, 1.15), u(0.0, 1.0);
  long samples = 0, worst_at = 0;
  double worst = 0.0;
  while (samples < 1000000) {
    std::optional<CalibrationSample> x;
    if (u(rng) < 0.75) {
      const double d = u(rng) < 0.05 ? 0.0 : dd(rng);  // some stationary samples too
      x = CalibrationSample{d * scale(rng), d};
      ++samples;
    }
    const CalibrationStep a = direct.update(x), b = recursive.update(x);
    ASSERT_EQ(a.branch, b.branch);
    const double rel = std::abs(a.factor - b.factor) / std::abs(a.factor);
    if (rel > worst) {
      worst = rel;
      worst_at = samples;
    }
    const double s2 = direct.window().sum2();
    ASSERT_NEAR(recursive.window().sum2(), s2, 1e-12 * s2 + 1e-300) << samples;
  }
  EXPECT_LE(worst, 1e-12) << "worst relative difference at sample " << worst_at;
  std::cout << "recursive vs direct factor over " << samples
            << " samples: worst relative difference " << worst << "\n";
}
