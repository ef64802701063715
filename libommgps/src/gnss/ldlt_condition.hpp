#pragma once
// The normal matrices' conditioning check that the SPP position, its velocity and the DOPs
// share. Not installed: src/gnss only.

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace ommgps::gnss {

// ldlt.rcond() >= min_rcond for the symmetric matrix a it factored, mostly without rcond()'s
// estimate of |a^-1|_1 (a few solves): the estimate is at most |a^-1|_1 <= sqrt(size)
// |a^-1|_2 <= sqrt(size) trace(a^-1), where trace(a^-1) = sum_j |row j of L^-1|^2 / d_j from
// a = P' L D L' P with every d_j > 0. Where that bound keeps the condition number within
// half of 1 / min_rcond, the estimate does too (its rounding is far below a factor of two);
// elsewhere the estimate decides, as before.
template <typename Matrix>
bool rcondAtLeast(const Matrix& a, const Eigen::LDLT<Matrix>& ldlt, double min_rcond) {
  constexpr int kMaxSize = 16;
  const Eigen::Index size = a.rows();
  const auto& f = ldlt.matrixLDLT();  // L below the diagonal, D on it
  if (size <= kMaxSize && (f.diagonal().array() > 0.0).all()) {
    double norm1 = 0.0;  // |a|_1 of the lower triangle mirrored, as the LDLT reads a
    for (Eigen::Index c = 0; c < size; ++c) {
      norm1 = std::max(norm1, a.col(c).tail(size - c).template lpNorm<1>() +
                                  a.row(c).head(c).template lpNorm<1>());
    }
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxSize, kMaxSize> inv =
        Eigen::MatrixXd::Identity(size, size);  // L^-1, row by row
    double trace = 0.0;
    for (Eigen::Index j = 0; j < size; ++j) {
      for (Eigen::Index k = 0; k < j; ++k) {
        inv.row(j).head(k + 1) -= f(j, k) * inv.row(k).head(k + 1);
      }
      trace += inv.row(j).head(j + 1).squaredNorm() / f(j, j);
    }
    if (norm1 * std::sqrt(static_cast<double>(size)) * trace * min_rcond <= 0.5) return true;
  }
  return !(ldlt.rcond() < min_rcond);
}

}  // namespace ommgps::gnss
