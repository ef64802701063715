#include "ommgps/evaluation/quantile_sketch.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ommgps/core/input_error.hpp"

namespace ommgps::evaluation {

QuantileSketch::QuantileSketch(double relative_accuracy, std::size_t exact_capacity)
    : log_g_(std::log((1.0 + relative_accuracy) / (1.0 - relative_accuracy))),
      exact_capacity_(exact_capacity),
      underflow_bin_(0) {
  if (!(relative_accuracy > 0.0 && relative_accuracy < 1.0)) {
    throw InputError("quantile sketch", "the relative accuracy must be in (0, 1), got " +
                                            std::to_string(relative_accuracy));
  }
  underflow_bin_ = binOf(kSmallest) - 1;
}

int QuantileSketch::binOf(double v) const {
  if (v < kSmallest) return underflow_bin_;
  return static_cast<int>(std::ceil(std::log(v) / log_g_));
}

void QuantileSketch::add(double v) {
  if (!(v >= 0.0 && std::isfinite(v))) {
    throw InputError("quantile sketch", "values must be finite and >= 0, got " + std::to_string(v));
  }
  if (n_ == 0 || v < min_) min_ = v;
  if (n_ == 0 || v > max_) max_ = v;
  ++n_;
  if (!exact()) {
    addToBins(v);
    return;
  }
  values_.push_back(v);
  if (values_.size() <= exact_capacity_) return;
  const std::vector<double> kept = std::move(values_);
  values_ = {};  // released: the bins take over
  for (double x : kept) addToBins(x);
}

void QuantileSketch::addToBins(double v) {
  const int bin = binOf(v);
  if (counts_.empty()) first_bin_ = bin;
  if (bin < first_bin_) {
    counts_.insert(counts_.begin(), static_cast<std::size_t>(first_bin_ - bin), 0);
    first_bin_ = bin;
  }
  const auto i = static_cast<std::size_t>(bin - first_bin_);
  if (i >= counts_.size()) counts_.resize(i + 1, 0);
  ++counts_[i];
}

// The extremes are exact; between them, the value of the bin holding rank k, which cannot lie
// outside them.
double QuantileSketch::orderStatistic(std::size_t k) const {
  if (k == 0) return min_;
  if (k + 1 == n_) return max_;
  std::size_t below = 0, i = 0;
  while (below + counts_[i] <= k) below += counts_[i++];
  const int bin = first_bin_ + static_cast<int>(i);
  const double g = std::exp(log_g_);
  const double value = bin == underflow_bin_ ? 0.0 : 2.0 * std::exp(bin * log_g_) / (g + 1.0);
  return std::clamp(value, min_, max_);
}

double QuantileSketch::quantile(double p) const {
  if (exact()) return quantileType7(values_, p);
  return quantileType7(n_, p, [this](std::size_t k) { return orderStatistic(k); });
}

}  // namespace ommgps::evaluation
