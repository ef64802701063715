#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/evaluation/quantile_sketch.hpp"

using namespace ommgps;
using namespace ommgps::evaluation;

namespace {

const double kLevels[] = {0.0, 0.01, 0.25, 0.5, 0.9, 0.95, 0.99, 1.0};

std::vector<double> lognormalErrors(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::lognormal_distribution<double> error(std::log(3.0), 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = error(rng);
  return v;
}

}  // namespace

TEST(QuantileSketch, ExactUpToItsCapacity) {
  const auto values = lognormalErrors(1000, 1);
  QuantileSketch sketch(1e-3, 1000);
  for (double v : values) sketch.add(v);
  ASSERT_TRUE(sketch.exact());
  for (double p : kLevels) EXPECT_EQ(sketch.quantile(p), quantileType7(values, p)) << p;
  sketch.add(1.0);  // one more: binned
  EXPECT_FALSE(sketch.exact());
  EXPECT_EQ(sketch.size(), 1001u);
}

// 0.01, 0.02, ..., 2000 m shuffled: the k-th smallest (0-based) is 0.01 (k + 1), so the
// type-7 quantile is 0.01 (1 + (n - 1) p).
TEST(QuantileSketch, AnalyticQuantilesWithinTheRelativeAccuracy) {
  const std::size_t n = 200000;
  std::vector<double> values(n);
  for (std::size_t k = 0; k < n; ++k) values[k] = 0.01 * static_cast<double>(k + 1);
  std::shuffle(values.begin(), values.end(), std::mt19937_64(2));
  for (double accuracy : {1e-3, 1e-2}) {
    QuantileSketch sketch(accuracy, 4096);
    for (double v : values) sketch.add(v);
    for (double p : kLevels) {
      const double truth = 0.01 * (1.0 + static_cast<double>(n - 1) * p);
      EXPECT_NEAR(sketch.quantile(p), truth, accuracy * truth) << accuracy << " " << p;
    }
    EXPECT_EQ(sketch.quantile(0.0), 0.01);  // the extremes are exact
    EXPECT_EQ(sketch.quantile(1.0), 2000.0);
    // 0.01 m to 2 km in steps of g = (1 + a) / (1 - a): log(2e5) / log(g) bins, not n.
    EXPECT_LE(sketch.bins(),
              std::ceil(std::log(2e5) / std::log((1 + accuracy) / (1 - accuracy))) + 1);
  }
}

// Against the exact type 7 of the same values: a day of log-normal errors, 2 m to 50 m.
TEST(QuantileSketch, LognormalDayWithinTheRelativeAccuracy) {
  const auto values = lognormalErrors(86400, 3);
  QuantileSketch sketch(1e-3, 4096);
  for (double v : values) sketch.add(v);
  for (double p : kLevels) {
    const double exact = quantileType7(values, p);
    EXPECT_NEAR(sketch.quantile(p), exact, 1e-3 * exact) << p;
  }
}

// Below kSmallest values share one bin, valued at the smallest value seen: an absolute error
// below kSmallest (exact for zeros, the cross-track errors of a track on the route line).
TEST(QuantileSketch, ZerosAndTinyValues) {
  QuantileSketch sketch(1e-3, 0);
  for (int i = 0; i < 50; ++i) sketch.add(0.0);
  for (int i = 0; i < 50; ++i) sketch.add(5e-7);
  for (int i = 0; i < 100; ++i) sketch.add(1.0);
  EXPECT_EQ(sketch.quantile(0.25), 0.0);
  const double h = 199 * 0.5;  // between x_99 = 5e-7 and x_100 = 1
  const double exact = 5e-7 + (h - 99) * (1.0 - 5e-7);
  EXPECT_NEAR(sketch.quantile(0.5), exact, 1e-3 * exact + QuantileSketch::kSmallest);
  EXPECT_EQ(sketch.quantile(1.0), 1.0);
}

TEST(QuantileSketch, RejectsBadInput) {
  QuantileSketch sketch(1e-3, 10);
  EXPECT_THROW(sketch.add(-1.0), InputError);
  EXPECT_THROW(sketch.add(std::nan("")), InputError);
  EXPECT_THROW(sketch.add(INFINITY), InputError);
  EXPECT_THROW(sketch.quantile(1.5), InputError);
  EXPECT_TRUE(std::isnan(sketch.quantile(0.5)));  // no values
  EXPECT_THROW(QuantileSketch(0.0, 10), InputError);
  EXPECT_THROW(QuantileSketch(1.0, 10), InputError);
}
