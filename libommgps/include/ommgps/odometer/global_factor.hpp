#pragma once
// The global correction factor C (paper eq. 1, Algorithm 4, ALGORITHMS.md 4.1 eqs. 9-11):
// the unweighted least-squares ratio over every calibration sample of the trip, kept as
// 1/n-scaled running means so the sums never overflow.

#include "ommgps/odometer/calibration_window.hpp"

namespace ommgps::odometer {

class GlobalFactor {
 public:
  GlobalFactor(double c_init, double eps_m2) : c_(c_init), eps_(eps_m2) {}

  // Algorithm 4 with the lost operators restored (G10): factor = (n-1)/n,
  // gsum = factor gsum + (1 - factor) x, C = gsum1/gsum2, n = n+1. n starts at 1 (G11), so the
  // first call makes C = dD/dd of that sample. The input "gamma" of the paper is unused (G12).
  double update(const CalibrationSample& x);

  double value() const { return c_; }  // C_init until gsum2 reaches eps
  long n() const { return n_; }        // global updates so far + 1
  double gsum1() const { return gsum1_; }
  double gsum2() const { return gsum2_; }

 private:
  double c_;
  double eps_;
  long n_ = 1;
  double gsum1_ = 0.0;
  double gsum2_ = 0.0;
};

}  // namespace ommgps::odometer
