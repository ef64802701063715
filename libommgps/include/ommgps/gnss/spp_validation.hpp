#pragma once
// Solution validation (chi-square of the weighted residuals, GDOP limit) and the
// threshold it uses (ALGORITHMS.md 7.10 [S, R]).

#include <string>

#include "ommgps/gnss/spp_options.hpp"
#include "ommgps/gnss/spp_solution.hpp"

namespace ommgps::gnss {

// Upper (1 - alpha) quantile of chi-square with dof degrees of freedom: the table of 7.10
// for alpha = 0.001 and dof <= 10, Wilson-Hilferty otherwise.
double chiSquareQuantile(int dof, double alpha);

// Empty when the solution passes, else the reason. Zero dof passes (nothing to test).
std::string validationFailure(const SppSolution& s, const SppOptions& options);

// sum of w v^2 over the used satellites
double weightedSquareSum(const SppSolution& s);

}  // namespace ommgps::gnss
