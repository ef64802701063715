#pragma once
// The weighted moving window behind C_t (paper eqs. 3-6 and 8, Algorithm 3; ALGORITHMS.md
// 4.3): a FIFO of the newest calibration samples and the two decayed sums over it,
//   sum1 = sum_m gamma^m dD_(m) dd_(m),   sum2 = sum_m gamma^m dd_(m)^2,
// with m the lag in samples (newest m = 0). Lags count samples, not seconds: an outage
// leaves the window as it is, and its samples simply age when new ones arrive.

#include <cstddef>
#include <deque>
#include <optional>

#include "ommgps/odometer/calibration_params.hpp"

namespace ommgps::odometer {

// One calibration sample: distances travelled over the same epoch.
struct CalibrationSample {
  double dD = 0.0;  // m, from GPS (ALGORITHMS.md 4.6)
  double dd = 0.0;  // m, from the odometer
};

class CalibrationWindow {
 public:
  // Uses k, gamma, fifo_mode, sum_eval and resync_every of p (validated by the caller).
  explicit CalibrationWindow(const OdometerCalibrationParams& p);

  // Pushes x and updates the sums. Returns the sample popped to keep the window within its
  // capacity (k+1 consistent, k paper_literal), if any. Nothing is popped before the window
  // is full, which makes the run-in rebuild (eq. 8) this same update.
  std::optional<CalibrationSample> push(const CalibrationSample& x);
  void clear();

  double sum1() const { return sum1_; }
  double sum2() const { return sum2_; }
  // sum1/sum2, or nullopt while sum2 < eps (e.g. stationary for the whole window).
  std::optional<double> ratio(double eps) const;
  const std::deque<CalibrationSample>& samples() const { return fifo_; }  // oldest first

 private:
  void recomputeFromFifo();

  std::size_t capacity_;
  double gamma_;
  double gamma_k1_;  // gamma^(k+1): weight of the sample leaving the window, eq. (6)
  bool direct_;
  long resync_every_;
  long since_resync_ = 0;
  std::deque<CalibrationSample> fifo_;
  double sum1_ = 0.0;
  double sum2_ = 0.0;
};

}  // namespace ommgps::odometer
