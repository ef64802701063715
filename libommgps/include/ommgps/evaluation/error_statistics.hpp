#pragma once
// Summary statistics of a set of position errors, as in the paper's Table 2 (ALGORITHMS.md 6
// item 5), and the type-7 sample quantile used by the cut-off rules and the 95th percentiles.

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace ommgps::evaluation {

enum class SdMode {
  sample,      // divide by n - 1 (default) [R]
  population,  // divide by n
};

struct ErrorStatistics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0;
  // NaN where undefined: every field for n = 0, and the sample sd for n = 1.
  double mean = kNaN;
  double sd = kNaN;
  double range = kNaN;  // max - min
  double min = kNaN;
  double max = kNaN;
};

// The statistics of a series too long to keep (a trip's per-epoch errors). n, mean, min and
// max equal errorStatistics's bit for bit: the mean is the same sum, in the same order,
// divided by n. The sd comes from Welford's update instead of two passes over the values;
// the two agree to about 1e-13 relative on a day-long trip (tests/unit/evaluation).
class RunningStatistics {
 public:
  void add(double v);
  ErrorStatistics statistics(SdMode sd_mode) const;

 private:
  std::size_t n_ = 0;
  double sum_ = 0.0;
  double min_ = ErrorStatistics::kNaN, max_ = ErrorStatistics::kNaN;
  double running_mean_ = 0.0, squares_ = 0.0;  // Welford: mean, sum of squared deviations
};

// Over values at hand: RunningStatistics, with the sd from the exact two-pass sum.
ErrorStatistics errorStatistics(const std::vector<double>& values, SdMode sd_mode);

// Hyndman-Fan type 7 (linear interpolation between order statistics, the default of R and
// NumPy): h = (n - 1) p, Q = x_(floor h) + (h - floor h)(x_(floor h + 1) - x_(floor h)),
// 0-based on the sorted values. NaN for no values; InputError for p outside [0, 1].
double quantileType7(std::vector<double> values, double p);
// The same over n values known by their order statistics: order(k) is the k-th smallest.
double quantileType7(std::size_t n, double p, const std::function<double(std::size_t)>& order);

}  // namespace ommgps::evaluation
