#pragma once
// The 95 % horizontal bound of a position whose error is a 2D Gaussian with independent
// along- and cross-track sigmas (ALGORITHMS.md 12): the radius r with P(|e| <= r) = 0.95.
// It is 1.960 sigma when one sigma dominates and 2.448 sigma when both are equal.

namespace ommgps::engine {

// m; sigmas in m, non-negative. Within 1e-4 relative of the exact radius.
double horizontalBound95(double sigma_along_m, double sigma_cross_m);

}  // namespace ommgps::engine
