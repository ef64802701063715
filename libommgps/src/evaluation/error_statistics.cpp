#include "ommgps/evaluation/error_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ommgps/core/input_error.hpp"

namespace ommgps::evaluation {
namespace {

double sdOf(double squares, std::size_t n, SdMode sd_mode) {
  const double divisor = static_cast<double>(n) - (sd_mode == SdMode::sample ? 1.0 : 0.0);
  return divisor > 0.0 ? std::sqrt(squares / divisor) : ErrorStatistics::kNaN;
}

}  // namespace

void RunningStatistics::add(double v) {
  if (n_ == 0 || v < min_) min_ = v;
  if (n_ == 0 || v > max_) max_ = v;
  ++n_;
  sum_ += v;
  const double d = v - running_mean_;
  running_mean_ += d / static_cast<double>(n_);
  squares_ += d * (v - running_mean_);
}

ErrorStatistics RunningStatistics::statistics(SdMode sd_mode) const {
  ErrorStatistics s;
  s.n = n_;
  if (n_ == 0) return s;
  s.mean = sum_ / static_cast<double>(n_);
  s.min = min_;
  s.max = max_;
  s.range = max_ - min_;
  s.sd = sdOf(squares_, n_, sd_mode);
  return s;
}

ErrorStatistics errorStatistics(const std::vector<double>& values, SdMode sd_mode) {
  RunningStatistics running;
  for (double v : values) running.add(v);
  ErrorStatistics s = running.statistics(sd_mode);
  double squares = 0.0;  // two-pass: no cancellation
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  if (s.n > 0) s.sd = sdOf(squares, s.n, sd_mode);
  return s;
}

double quantileType7(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return quantileType7(values.size(), p, [&](std::size_t k) { return values[k]; });
}

double quantileType7(std::size_t n, double p, const std::function<double(std::size_t)>& order) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw InputError("quantile", "the level p must be in [0, 1], got " + std::to_string(p));
  }
  if (n == 0) return ErrorStatistics::kNaN;
  const double h = (static_cast<double>(n) - 1.0) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= n) return order(n - 1);
  const double a = order(lo);
  return a + (h - static_cast<double>(lo)) * (order(lo + 1) - a);
}

}  // namespace ommgps::evaluation
