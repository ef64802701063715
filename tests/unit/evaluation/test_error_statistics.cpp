#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/evaluation/cutoff_rule.hpp"

using namespace ommgps::evaluation;

namespace {

double round1(double v) {
  return std::round(v * 10.0) / 10.0;
}

// A 13-beacon error set consistent with every number of the paper's Table 2 (trip 4):
// 100 %: mean 8.8, sd 6.6 (6.565), min 0.9, max 19.6; the nine smallest: mean 5.2, sd 3.6
// (3.599), min 0.9, max 12.2. Constructed for this test: the paper lists no per-beacon values.
const std::vector<double> kTable2{0.9, 1.5,  2.4,  3.2,  5.7,  6.2, 7.1,
                                  7.6, 12.2, 12.3, 16.4, 19.3, 19.6};

}  // namespace

// The trip averages of Table 3: 17.8 m overall, 10.1 m after the cut-off, GPS only "at least"
// 55.6 m with ">100" taken as 100.
TEST(ErrorStatistics, ReproducesTheTable3Averages) {
  EXPECT_EQ(round1(errorStatistics({11.3, 8.8, 28.3, 22.8}, SdMode::sample).mean), 17.8);
  EXPECT_EQ(round1(errorStatistics({6.6, 5.2, 14.1, 14.4}, SdMode::sample).mean), 10.1);
  EXPECT_EQ(round1(errorStatistics({27.9, 53.7, 100.0, 40.7}, SdMode::sample).mean), 55.6);
}

TEST(ErrorStatistics, Table2RangeIsMaxMinusMin) {
  const ErrorStatistics s = errorStatistics(kTable2, SdMode::sample);
  EXPECT_EQ(s.n, 13u);
  EXPECT_NEAR(s.mean, 8.8, 1e-12);
  EXPECT_EQ(s.min, 0.9);
  EXPECT_EQ(s.max, 19.6);
  EXPECT_NEAR(s.range, 18.7, 1e-12);  // Table 2: 19.6 - 0.9
  EXPECT_EQ(round1(s.sd), 6.6);
}

TEST(ErrorStatistics, SampleAndPopulationSdByHand) {
  // {1, 2, 3, 4}: mean 2.5, squared deviations sum to 5.
  EXPECT_NEAR(errorStatistics({1, 2, 3, 4}, SdMode::sample).sd, std::sqrt(5.0 / 3.0), 1e-15);
  EXPECT_NEAR(errorStatistics({1, 2, 3, 4}, SdMode::population).sd, std::sqrt(1.25), 1e-15);
  EXPECT_TRUE(std::isnan(errorStatistics({4.0}, SdMode::sample).sd));
  EXPECT_EQ(errorStatistics({4.0}, SdMode::population).sd, 0.0);
  const ErrorStatistics none = errorStatistics({}, SdMode::sample);
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
}

TEST(Quantile, Type7MatchesRAndNumPy) {
  EXPECT_DOUBLE_EQ(quantileType7({5, 1, 4, 2, 3}, 0.95), 4.8);  // R: quantile(1:5, .95)
  EXPECT_DOUBLE_EQ(quantileType7({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantileType7({1, 2, 3, 4}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantileType7({1, 2, 3, 4}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantileType7({7.0}, 0.3), 7.0);
  EXPECT_TRUE(std::isnan(quantileType7({}, 0.5)));
  EXPECT_THROW(quantileType7({1, 2}, 1.5), ommgps::InputError);
}

TEST(Cutoff, RulesDescribeThemselves) {
  EXPECT_EQ(describe(CutoffRule{}), "percentile p=0.95 (type 7)");
  EXPECT_EQ(describe({CutoffKind::absolute, 0.95, 12.5, 1.645}), "absolute 12.5 m");
  EXPECT_EQ(describe({CutoffKind::sigma, 0.95, 10.0, 2.0}), "sigma mean + 2 sd");
  const CutoffResult r = applyCutoff(kTable2, CutoffRule{}, SdMode::sample);
  EXPECT_EQ(r.rule_text, "percentile p=0.95 (type 7)");
}

// ALGORITHMS.md 6 item 6. With n = 13 the type-7 95th percentile lies between the two largest
// errors (h = 12 * 0.95 = 11.4), so the literal rule drops exactly one beacon. Removing m
// beacons, none above the maximum 19.6, leaves a mean of at least (13 * 8.8 - 19.6 m) /
// (13 - m); Table 2's 5.2 needs that bound <= 5.2, i.e. m >= 4 (31 % of the beacons), also
// with every printed figure moved by its rounding half-unit against the argument.
TEST(Cutoff, Table2NeedsAtLeastFourBeaconsDropped) {
  const CutoffResult literal = applyCutoff(kTable2, CutoffRule{}, SdMode::sample);
  EXPECT_NEAR(literal.threshold_m, 19.3 + 0.4 * (19.6 - 19.3), 1e-12);
  EXPECT_EQ(literal.dropped, 1u);
  EXPECT_NEAR(literal.kept.mean, (114.4 - 19.6) / 12.0, 1e-12);  // 7.9, not 5.2
  EXPECT_GT(round1(literal.kept.mean), 5.2);

  const auto least_mean = [](double total, double max, int m) {
    return (total - max * m) / (13.0 - m);
  };
  for (int m = 1; m <= 3; ++m) {
    EXPECT_GT(least_mean(13 * 8.8, 19.6, m), 5.2) << m;
    EXPECT_GT(least_mean(13 * 8.75, 19.65, m), 5.25) << m;  // rounding against the argument
  }
  EXPECT_LE(least_mean(13 * 8.8, 19.6, 4), 5.2);

  // An absolute threshold can give Table 2's second column (range 11.3 here; the paper prints
  // 11.2, which max 12.2 - min 0.9 allows only through rounding).
  const CutoffResult absolute =
      applyCutoff(kTable2, {CutoffKind::absolute, 0.95, 12.2, 1.645}, SdMode::sample);
  EXPECT_EQ(absolute.dropped, 4u);
  EXPECT_NEAR(absolute.kept.mean, 5.2, 1e-12);
  EXPECT_EQ(round1(absolute.kept.sd), 3.6);
  EXPECT_EQ(absolute.kept.min, 0.9);
  EXPECT_EQ(absolute.kept.max, 12.2);
}

TEST(Cutoff, SigmaRuleKeepsUpToMeanPlusZSd) {
  const std::vector<double> e{1, 2, 3, 4, 10};  // mean 4, sample sd sqrt(50/4)
  const CutoffResult r = applyCutoff(e, {CutoffKind::sigma, 0.95, 0.0, 1.0}, SdMode::sample);
  EXPECT_NEAR(r.threshold_m, 4.0 + std::sqrt(12.5), 1e-12);
  EXPECT_EQ(r.dropped, 1u);
  EXPECT_EQ(r.kept.max, 4.0);
  // One error has no sd: the rule keeps it rather than dropping everything.
  EXPECT_EQ(applyCutoff({3.0}, {CutoffKind::sigma, 0.95, 0.0, 1.0}, SdMode::sample).dropped, 0u);
}

// 1, 2, ..., n: mean (n + 1) / 2 and sample variance n (n + 1) / 12, streamed.
TEST(RunningStatistics, AnalyticMeanAndSd) {
  RunningStatistics s;
  const std::size_t n = 86400;
  for (std::size_t k = 1; k <= n; ++k) s.add(static_cast<double>(k));
  const ErrorStatistics r = s.statistics(SdMode::sample);
  EXPECT_EQ(r.n, n);
  EXPECT_EQ(r.mean, 43200.5);
  EXPECT_EQ(r.min, 1.0);
  EXPECT_EQ(r.max, 86400.0);
  EXPECT_NEAR(r.sd, std::sqrt(86400.0 * 86401.0 / 12.0), 1e-9);
  EXPECT_TRUE(std::isnan(RunningStatistics().statistics(SdMode::sample).mean));
}

// A day of per-epoch errors (log-normal around 5 m): n, mean, min and max are the batch's
// bit for bit; Welford's sd agrees with the two-pass one to 1e-13.
TEST(RunningStatistics, EqualsTheBatchStatistics) {
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> error(std::log(5.0), 0.8);
  std::vector<double> values;
  RunningStatistics running;
  for (int i = 0; i < 86400; ++i) {
    values.push_back(error(rng) - 3.0);  // signed, like the along-track errors
    running.add(values.back());
  }
  for (SdMode mode : {SdMode::sample, SdMode::population}) {
    const ErrorStatistics batch = errorStatistics(values, mode);
    const ErrorStatistics streamed = running.statistics(mode);
    EXPECT_EQ(streamed.n, batch.n);
    EXPECT_EQ(streamed.mean, batch.mean);
    EXPECT_EQ(streamed.min, batch.min);
    EXPECT_EQ(streamed.max, batch.max);
    EXPECT_EQ(streamed.range, batch.range);
    EXPECT_NEAR(streamed.sd, batch.sd, 1e-13 * batch.sd);
  }
}
