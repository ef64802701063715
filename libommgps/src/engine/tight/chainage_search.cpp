#include "ommgps/engine/tight/chainage_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ommgps::engine {

namespace {
// Cells at most: a 4000 km route at 1 m. Longer, the cells grow, so memory stays bounded.
constexpr double kMaxCells = 4e6;
}  // namespace

ChainageSearch::ChainageSearch(double s_min, double s_max, double cell)
    : s_min_(s_min), cell_(std::max(cell, (s_max - s_min) / kMaxCells)) {
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil((s_max - s_min) / cell_)));
  p_.assign(n, 1.0 / static_cast<double>(n));
}

void ChainageSearch::normalise() {
  const double sum = std::accumulate(p_.begin(), p_.end(), 0.0);
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    std::fill(p_.begin(), p_.end(), 1.0 / static_cast<double>(p_.size()));
    return;
  }
  for (double& v : p_) v /= sum;
}

void ChainageSearch::move(double ds, double sigma) {
  const long n = static_cast<long>(p_.size());
  // The kernel of the shift and blur together, in cells: Gaussian around ds, at least one
  // cell wide so that a fractional shift spreads over its two neighbours.
  const double mu = ds / cell_, sd = std::max(sigma / cell_, 0.5);
  const long lo = static_cast<long>(std::floor(mu - 4 * sd)),
             hi = static_cast<long>(std::ceil(mu + 4 * sd));
  std::vector<double> kernel;
  for (long k = lo; k <= hi; ++k) kernel.push_back(std::exp(-0.5 * std::pow((k - mu) / sd, 2)));
  scratch_.assign(p_.size(), 0.0);
  for (long i = 0; i < n; ++i) {
    if (p_[i] == 0.0) continue;
    for (long k = lo; k <= hi; ++k) {
      const long j = i + k;
      if (j >= 0 && j < n) scratch_[j] += p_[i] * kernel[k - lo];
    }
  }
  p_.swap(scratch_);
  normalise();
}

void ChainageSearch::observe(const std::function<double(double s)>& cost) {
  const std::size_t n = p_.size();
  std::vector<double>& logp = scratch_;
  logp.resize(n);
  // Coarse: each block's cost at its middle cell stands for all of its cells.
  block_best_.clear();
  double best = -INFINITY;
  for (std::size_t b = 0; b < n; b += kBlockCells) {
    const std::size_t e = std::min(n, b + kBlockCells);
    double prior = -INFINITY;
    for (std::size_t i = b; i < e; ++i) {
      logp[i] = p_[i] > 0.0 ? std::log(p_[i]) : -INFINITY;
      prior = std::max(prior, logp[i]);
    }
    const std::size_t mid = b + (e - b) / 2;
    const double c = prior > -INFINITY ? cost(centre(mid)) : 0.0;
    for (std::size_t i = b; i < e; ++i) logp[i] -= c;
    block_best_.push_back(prior - c);
    best = std::max(best, prior - c);
  }
  // Fine: cell by cell in the blocks that may hold the mode or any mass near it.
  for (std::size_t k = 0; k < block_best_.size(); ++k) {
    if (!(block_best_[k] >= best - kRefineMargin)) continue;
    const std::size_t b = k * kBlockCells, e = std::min(n, b + kBlockCells), mid = b + (e - b) / 2;
    for (std::size_t i = b; i < e; ++i) {
      if (i != mid && p_[i] > 0.0) logp[i] = std::log(p_[i]) - cost(centre(i));
    }
  }
  best = *std::max_element(logp.begin(), logp.end());
  for (std::size_t i = 0; i < n; ++i) {
    const double d = logp[i] - best;
    p_[i] = d > -700.0 ? std::exp(d) : 0.0;  // below exp's range: nothing left there
  }
  normalise();
  ++observations_;
}

double ChainageSearch::mode() const {
  return centre(static_cast<std::size_t>(std::max_element(p_.begin(), p_.end()) - p_.begin()));
}

ChainageSearch::Peak ChainageSearch::peak(double s, double halfwidth) const {
  Peak pk;
  double m2 = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double c = centre(i);
    if (std::fabs(c - s) > halfwidth) continue;
    pk.mass += p_[i];
    pk.mean += p_[i] * c;
    m2 += p_[i] * c * c;
  }
  if (pk.mass > 0.0) {
    pk.mean /= pk.mass;
    pk.sigma = std::sqrt(std::max(0.0, m2 / pk.mass - pk.mean * pk.mean) + cell_ * cell_ / 12.0);
  }
  return pk;
}

}  // namespace ommgps::engine
