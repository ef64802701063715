#include "ommgps/odometer/global_factor.hpp"

namespace ommgps::odometer {

double GlobalFactor::update(const CalibrationSample& x) {
  const double factor = static_cast<double>(n_ - 1) / static_cast<double>(n_);
  gsum1_ = factor * gsum1_ + (1.0 - factor) * x.dd * x.dD;
  gsum2_ = factor * gsum2_ + (1.0 - factor) * x.dd * x.dd;
  // gsum2 is the mean of dd^2, so the guard compares like with like whatever n is.
  if (gsum2_ >= eps_) c_ = gsum1_ / gsum2_;
  ++n_;
  return c_;
}

}  // namespace ommgps::odometer
