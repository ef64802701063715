// The code's measured error level (engine/tight/error_level.hpp) against hand computations
// and against series whose long-run variance is known: white errors that match the model,
// and errors that stay (a first-order Gauss-Markov process).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ommgps/engine/tight/error_level.hpp"

using namespace ommgps;
using namespace ommgps::engine;

namespace {

const GpsTime kStart = GpsTime::fromWeekTow(2305, 205200.0);

// Twelve satellites at 1 Hz for an hour, each epoch's errors drawn by next(satellite);
// a post-fit residual keeps sqrt(1 - leverage) of its error, as least squares leaves it.
template <typename Next>
double levelOf(Next next, double leverage) {
  ErrorLevel level(1e9, 10.0);  // a window far beyond the hour: every epoch counts
  for (int k = 0; k < 3600; ++k) {
    level.nextEpoch(kStart + k);
    for (int s = 1; s <= 12; ++s) {
      const double sigma = 0.5 + 0.25 * s;  // each its own sigma: the level is in sigmas
      level.add(s, sigma * std::sqrt(1.0 - leverage) * next(s), sigma, 1.0, leverage);
    }
  }
  return level.level();
}

TEST(ErrorLevel, IsOneBeforeAnyRowAndForRowsTheModelDescribes) {
  EXPECT_EQ(ErrorLevel(60.0, 10.0).level(), 1.0);
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  // 43200 rows: the estimate's sigma is about 0.02 (the Bartlett window's nine lags add
  // 4 x 2.85 to the 2 of the squares' variance).
  EXPECT_NEAR(levelOf([&](int) { return normal(rng); }, 0.25), 1.0, 0.06);
}

// Errors that stay: each satellite's a Gauss-Markov process of unit variance and
// correlation 0.8 from one second to the next. Its expected long-run sum in a Bartlett
// window of 10 s is 1 + 2 sum_{l=1..9} (1 - l/10) 0.8^l = 5.4295, against 1 for white.
TEST(ErrorLevel, CountsErrorsThatStayForSeconds) {
  std::mt19937 rng(12);
  std::normal_distribution<double> normal;
  std::vector<double> state(13, 0.0);
  for (auto& x : state) x = normal(rng);
  const double rho = 0.8;
  const auto next = [&](int s) {
    state[s] = rho * state[s] + std::sqrt(1.0 - rho * rho) * normal(rng);
    return state[s];
  };
  double expected = 1.0;
  for (int l = 1; l <= 9; ++l) expected += 2.0 * (1.0 - l / 10.0) * std::pow(rho, l);
  EXPECT_NEAR(expected, 5.4295, 1e-4);
  EXPECT_NEAR(levelOf(next, 0.0), expected, 0.05 * expected);
}

// By hand, a window of 10 s and a lag of 10 s: one satellite, residual 2 sigma at robust
// weight 0.5 (w u = 1) and leverage 0.2, twice a second apart. First: 1 / (0.25 x 0.8) = 5.
// Second: the sums fade by exp(-0.1) and take 1 + 2 (1 - 1/10) = 2.8 and 0.2:
// (0.904837 + 2.8) / (0.904837 x 0.2 + 0.2) = 9.72481.
TEST(ErrorLevel, WeighsByTheRobustWeightsAndFades) {
  ErrorLevel level(10.0, 10.0);
  level.nextEpoch(kStart);
  level.add(5, 3.0, 1.5, 0.5, 0.2);
  level.add(7, 40.0, 1.5, 0.0, 0.0);  // gated: counts for nothing
  EXPECT_NEAR(level.level(), 5.0, 1e-12);
  level.nextEpoch(kStart + 1.0);
  level.add(5, 3.0, 1.5, 0.5, 0.2);
  const double fade = std::exp(-0.1);
  EXPECT_NEAR(level.level(), (fade + 2.8) / (fade * 0.2 + 0.2), 1e-12);
  EXPECT_NEAR(level.level(), 9.72481, 1e-5);
}

// A satellite's earlier residuals count only within the lag: after a gap of the lag, a
// residual of the opposite sign is as new (its square alone), not pulled down by them.
TEST(ErrorLevel, ForgetsResidualsBeyondTheLag) {
  ErrorLevel level(0.0, 10.0);  // no memory across epochs: each epoch's level alone
  level.nextEpoch(kStart);
  level.add(3, 1.0, 1.0, 1.0, 0.0);
  level.nextEpoch(kStart + 5.0);
  level.add(3, -1.0, 1.0, 1.0, 0.0);
  EXPECT_NEAR(level.level(), 1.0 - 2.0 * 0.5, 1e-12);  // 0: the two cancel at half weight
  level.nextEpoch(kStart + 15.0);
  level.add(3, -1.0, 1.0, 1.0, 0.0);  // 10 s after the last: beyond the lag
  EXPECT_NEAR(level.level(), 1.0, 1e-12);
}

}  // namespace
