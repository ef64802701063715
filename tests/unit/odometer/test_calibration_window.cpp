#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ommgps/odometer/calibration_window.hpp"
#include "ommgps/odometer/global_factor.hpp"

using namespace ommgps::odometer;

namespace {

OdometerCalibrationParams windowParams(int k, double gamma, FifoMode mode, SumEval eval) {
  OdometerCalibrationParams p;
  p.k = k;
  p.gamma = gamma;
  p.fifo_mode = mode;
  p.sum_eval = eval;
  return p;
}

// sum_m gamma^m x_(m) over the newest k+1 entries of a history, written out term by term.
double windowSum(const std::vector<double>& history, int k, double gamma) {
  double s = 0.0;
  const int n = static_cast<int>(history.size());
  for (int m = 0; m <= k && m < n; ++m) s += std::pow(gamma, m) * history[n - 1 - m];
  return s;
}

}  // namespace

TEST(CalibrationWindow, TheKPlus2thPushPopsTheOldest) {
  CalibrationWindow w(windowParams(2, 0.5, FifoMode::consistent, SumEval::direct));
  for (int i = 1; i <= 3; ++i) {
    EXPECT_FALSE(w.push({double(i), 1.0}).has_value()) << "push " << i;
    EXPECT_EQ(w.samples().size(), std::size_t(i));
  }
  const auto popped = w.push({4.0, 1.0});  // the (k+2)-th push
  ASSERT_TRUE(popped.has_value());
  EXPECT_EQ(popped->dD, 1.0);
  ASSERT_EQ(w.samples().size(), 3u);
  EXPECT_EQ(w.samples().front().dD, 2.0);
  EXPECT_EQ(w.samples().back().dD, 4.0);
  // 0.25*2 + 0.5*3 + 4
  EXPECT_DOUBLE_EQ(w.sum1(), 6.0);
  EXPECT_DOUBLE_EQ(w.sum2(), 1.75);
}

TEST(CalibrationWindow, SumsEqualTheDecayedWindowInvariant) {
  for (SumEval eval : {SumEval::direct, SumEval::recursive}) {
    CalibrationWindow w(windowParams(3, 0.7, FifoMode::consistent, eval));
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> dd(0.0, 15.0), scale(0.9, 1.1);
    std::vector<double> products, squares;
    for (int i = 0; i < 500; ++i) {
      const double d = dd(rng);
      const CalibrationSample s{d * scale(rng), d};
      w.push(s);
      products.push_back(s.dD * s.dd);
      squares.push_back(s.dd * s.dd);
      ASSERT_NEAR(w.sum1(), windowSum(products, 3, 0.7), 1e-12 * w.sum1()) << i;
      ASSERT_NEAR(w.sum2(), windowSum(squares, 3, 0.7), 1e-12 * w.sum2()) << i;
    }
  }
}

// G7/G8: the printed eq. (6) pops x_{t-k} on the (k+1)-th push and subtracts it with weight
// gamma^(k+1), although it entered the sum with gamma^k. Worked by hand for k = 2,
// gamma = 0.5, dd = 1 and dD = 1, 2, 3, 4, 5 (so each product is dD):
//   consistent: 1, 2.5, 4.25 = .25*1+.5*2+3, 6 = .25*2+.5*3+4, 7.75 = .25*3+.5*4+5
//   literal:    1, 2.5, 4.125 = .5*2.5+3-.125*1, 5.8125 = .5*4.125+4-.125*2,
//               7.53125 = .5*5.8125+5-.125*3
// They agree while nothing is popped (k samples) and differ from the (k+1)-th sample on,
// hence on every update once more than k+1 samples exist. This difference is on purpose.
TEST(CalibrationWindow, PaperLiteralDiffersOnceTheWindowIsFull) {
  CalibrationWindow consistent(windowParams(2, 0.5, FifoMode::consistent, SumEval::recursive));
  // sum_eval is ignored for paper_literal: it has no closed form, so it is always recursive.
  CalibrationWindow literal(windowParams(2, 0.5, FifoMode::paper_literal, SumEval::direct));
  const double want_consistent[] = {1.0, 2.5, 4.25, 6.0, 7.75};
  const double want_literal[] = {1.0, 2.5, 4.125, 5.8125, 7.53125};
  for (int i = 0; i < 5; ++i) {
    consistent.push({i + 1.0, 1.0});
    literal.push({i + 1.0, 1.0});
    EXPECT_DOUBLE_EQ(consistent.sum1(), want_consistent[i]) << i;
    EXPECT_DOUBLE_EQ(literal.sum1(), want_literal[i]) << i;
  }
  EXPECT_EQ(literal.samples().size(), 2u);  // the literal FIFO holds k
  EXPECT_EQ(consistent.samples().size(), 3u);
}

TEST(CalibrationWindow, RatioIsWithheldWithoutMotion) {
  CalibrationWindow w(windowParams(2, 0.8, FifoMode::consistent, SumEval::direct));
  w.push({0.0, 0.0});
  EXPECT_FALSE(w.ratio(1e-6).has_value());
  w.push({10.5, 10.0});
  ASSERT_TRUE(w.ratio(1e-6).has_value());
  EXPECT_DOUBLE_EQ(*w.ratio(1e-6), 1.05);
}

TEST(GlobalFactor, FirstUpdateGivesTheSampleRatioThenTheRunningMean) {
  GlobalFactor g(1.0, 1e-6);
  EXPECT_EQ(g.value(), 1.0);
  EXPECT_EQ(g.n(), 1);  // G11: n starts at 1, so factor = 0 on the first call
  EXPECT_DOUBLE_EQ(g.update({12.0, 10.0}), 1.2);
  EXPECT_DOUBLE_EQ(g.gsum1(), 120.0);
  EXPECT_DOUBLE_EQ(g.gsum2(), 100.0);
  EXPECT_EQ(g.n(), 2);
  // (120 + 40) / 2 and (100 + 16) / 2: C = 160 / 116 = eq. (1) over both samples.
  EXPECT_DOUBLE_EQ(g.update({10.0, 4.0}), 160.0 / 116.0);
  EXPECT_DOUBLE_EQ(g.gsum1(), 80.0);
  EXPECT_DOUBLE_EQ(g.gsum2(), 58.0);
}
