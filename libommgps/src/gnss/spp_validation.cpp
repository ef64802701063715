#include "ommgps/gnss/spp_validation.hpp"

#include <array>
#include <cmath>
#include <sstream>

namespace ommgps::gnss {
namespace {

// Standard normal upper quantile, Abramowitz & Stegun 26.2.23 (|error| < 4.5e-4).
double normalUpperQuantile(double p) {
  const double t = std::sqrt(-2.0 * std::log(p));
  return t - (2.515517 + 0.802853 * t + 0.010328 * t * t) /
                 (1.0 + 1.432788 * t + 0.189269 * t * t + 0.001308 * t * t * t);
}

}  // namespace

double chiSquareQuantile(int dof, double alpha) {
  static constexpr std::array<double, 10> kTable = {10.8, 13.8, 16.3, 18.5, 20.5,
                                                    22.5, 24.3, 26.1, 27.9, 29.6};
  if (alpha == 0.001 && dof >= 1 && dof <= 10) return kTable[dof - 1];
  const double k = dof, z = normalUpperQuantile(alpha), c = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - c + z * std::sqrt(c), 3);
}

double weightedSquareSum(const SppSolution& s) {
  double sum = 0.0;
  for (const auto& sat : s.satellites) sum += sat.weight * sat.residual_m * sat.residual_m;
  return sum;
}

std::string validationFailure(const SppSolution& s, const SppOptions& options) {
  std::ostringstream why;
  if (s.dof > 0) {
    const double vv = weightedSquareSum(s), limit = chiSquareQuantile(s.dof, options.chi2_alpha);
    if (vv > limit) why << "chi-square " << vv << " > " << limit << " (dof " << s.dof << ")";
  }
  if (why.tellp() == 0 && s.dop.gdop > options.max_gdop) {
    why << "GDOP " << s.dop.gdop << " > " << options.max_gdop;
  }
  return why.str();
}

}  // namespace ommgps::gnss
