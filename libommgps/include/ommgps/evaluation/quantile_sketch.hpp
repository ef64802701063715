#pragma once
// Type-7 quantiles of a long series of non-negative values (a trip's per-epoch error
// magnitudes) in bounded memory. The sketch keeps the values, and is exact, up to
// exact_capacity of them; past that it keeps counts in log-spaced bins (the mapping of
// DDSketch, Masson, Rim and Lee 2019): bin i holds (g^(i-1), g^i] with g = (1 + a) / (1 - a),
// and its value 2 g^i / (g + 1) is within the relative accuracy a of all of them. A type-7
// quantile interpolates two order statistics, each then within a relative, so the quantile
// is too. The smallest and largest values are kept exactly; values below kSmallest share
// one bin (absolute error below kSmallest). Memory: log(max / kSmallest) / log(g) bins at
// most (about 10 000 for errors up to 1 km with a = 1e-3), whatever the number of values.

#include <cstddef>
#include <vector>

#include "ommgps/evaluation/error_statistics.hpp"

namespace ommgps::evaluation {

class QuantileSketch {
 public:
  static constexpr double kSmallest = 1e-6;  // below this, values are one bin (m for errors)

  // InputError unless 0 < relative_accuracy < 1.
  QuantileSketch(double relative_accuracy, std::size_t exact_capacity);

  void add(double v);  // InputError for a negative or non-finite value
  // As quantileType7 over the values added: equal to it while exact(), else within the
  // relative accuracy (absolute kSmallest below kSmallest).
  double quantile(double p) const;
  std::size_t size() const { return n_; }
  bool exact() const { return counts_.empty(); }
  std::size_t bins() const { return counts_.size(); }  // the memory it holds once binned

 private:
  int binOf(double v) const;
  void addToBins(double v);
  double orderStatistic(std::size_t k) const;  // k-th smallest (0-based) of the binned values

  double log_g_;
  std::size_t exact_capacity_;
  int underflow_bin_;                // the bin of the values below kSmallest
  std::vector<double> values_;       // while exact
  int first_bin_ = 0;                // the bin of counts_[0]
  std::vector<std::size_t> counts_;  // values per bin, from first_bin_ on; empty while exact
  std::size_t n_ = 0;
  double min_ = ErrorStatistics::kNaN, max_ = ErrorStatistics::kNaN;
};

}  // namespace ommgps::evaluation
