#pragma once
// Summary statistics of a set of position errors, as in the paper's Table 2 (ALGORITHMS.md 6
// item 5), and the type-7 sample quantile used by the cut-off rules and the 95th percentiles.

#include <cstddef>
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

ErrorStatistics errorStatistics(const std::vector<double>& values, SdMode sd_mode);

// Hyndman-Fan type 7 (linear interpolation between order statistics, the default of R and
// NumPy): h = (n - 1) p, Q = x_(floor h) + (h - floor h)(x_(floor h + 1) - x_(floor h)),
// 0-based on the sorted values. NaN for no values; InputError for p outside [0, 1].
double quantileType7(std::vector<double> values, double p);

}  // namespace ommgps::evaluation
