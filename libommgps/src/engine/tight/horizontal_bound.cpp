#include "ommgps/engine/tight/horizontal_bound.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ommgps::engine {
namespace {

constexpr int kRatios = 64;  // table of r95 / sigma_max over sigma_min / sigma_max in [0, 1]

// P(|e| <= r) for unit sigma along and sigma q across: the along coordinate integrated
// (Simpson) against the cross-track probability of the chord at it.
double probabilityWithin(double r, double q) {
  constexpr int kSteps = 400;
  const double h = 2.0 * r / kSteps;
  double sum = 0.0;
  for (int i = 0; i <= kSteps; ++i) {
    const double x = -r + i * h;
    const double chord = std::sqrt(std::max(0.0, r * r - x * x));
    const double across = q > 0.0 ? std::erf(chord / (q * std::sqrt(2.0))) : 1.0;
    const double f = std::exp(-0.5 * x * x) * across;
    sum += f * (i == 0 || i == kSteps ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return sum * h / 3.0 / std::sqrt(2.0 * M_PI);
}

double radius95(double q) {
  double lo = 1.9, hi = 2.5;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (probabilityWithin(mid, q) < 0.95 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

const std::array<double, kRatios + 1>& table() {
  static const auto t = [] {
    std::array<double, kRatios + 1> a{};
    for (int i = 0; i <= kRatios; ++i) a[i] = radius95(static_cast<double>(i) / kRatios);
    return a;
  }();
  return t;
}

}  // namespace

double horizontalBound95(double sigma_along_m, double sigma_cross_m) {
  const double big = std::max(sigma_along_m, sigma_cross_m);
  if (!(big > 0.0)) return 0.0;
  const double q = std::min(sigma_along_m, sigma_cross_m) / big * kRatios;
  const int i = std::min(static_cast<int>(q), kRatios - 1);
  const auto& t = table();
  return big * (t[i] + (q - i) * (t[i + 1] - t[i]));
}

}  // namespace ommgps::engine
