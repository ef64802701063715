#include "ommgps/evaluation/error_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "ommgps/core/input_error.hpp"

namespace ommgps::evaluation {

ErrorStatistics errorStatistics(const std::vector<double>& values, SdMode sd_mode) {
  ErrorStatistics s;
  s.n = values.size();
  if (values.empty()) return s;
  const double n = static_cast<double>(values.size());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  s.min = *lo;
  s.max = *hi;
  s.range = s.max - s.min;
  double sq = 0.0;  // two-pass: no cancellation
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  const double divisor = sd_mode == SdMode::sample ? n - 1.0 : n;
  if (divisor > 0.0) s.sd = std::sqrt(sq / divisor);
  return s;
}

double quantileType7(std::vector<double> values, double p) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw InputError("quantile", "the level p must be in [0, 1], got " + std::to_string(p));
  }
  if (values.empty()) return ErrorStatistics::kNaN;
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= values.size()) return values.back();
  return values[lo] + (h - static_cast<double>(lo)) * (values[lo + 1] - values[lo]);
}

}  // namespace ommgps::evaluation
