#include "ommgps/odometer/calibration_window.hpp"

#include <cmath>

namespace ommgps::odometer {

CalibrationWindow::CalibrationWindow(const OdometerCalibrationParams& p)
    : capacity_(static_cast<std::size_t>(p.fifo_mode == FifoMode::consistent ? p.k + 1 : p.k)),
      gamma_(p.gamma),
      gamma_k1_(std::pow(p.gamma, p.k + 1)),
      direct_(p.fifo_mode == FifoMode::consistent && p.sum_eval == SumEval::direct),
      // paper_literal must never be resynchronised: that would remove its residue.
      resync_every_(p.fifo_mode == FifoMode::consistent ? p.resync_every : 0) {}

std::optional<CalibrationSample> CalibrationWindow::push(const CalibrationSample& x) {
  fifo_.push_back(x);
  std::optional<CalibrationSample> popped;
  if (fifo_.size() > capacity_) {
    popped = fifo_.front();
    fifo_.pop_front();
  }
  if (direct_) {
    recomputeFromFifo();
    return popped;
  }
  // Algorithm 3 / eq. (6) with the lost "-" restored (G9); a missing pop contributes 0.
  const CalibrationSample old = popped.value_or(CalibrationSample{});
  sum1_ = gamma_ * sum1_ + x.dD * x.dd - gamma_k1_ * old.dD * old.dd;
  sum2_ = gamma_ * sum2_ + x.dd * x.dd - gamma_k1_ * old.dd * old.dd;
  if (resync_every_ > 0 && ++since_resync_ >= resync_every_) recomputeFromFifo();
  return popped;
}

void CalibrationWindow::clear() {
  fifo_.clear();
  sum1_ = sum2_ = 0.0;
  since_resync_ = 0;
}

std::optional<double> CalibrationWindow::ratio(double eps) const {
  if (!(sum2_ >= eps)) return std::nullopt;
  return sum1_ / sum2_;
}

// The invariant of ALGORITHMS.md 4.3 by Horner's rule, oldest sample first.
void CalibrationWindow::recomputeFromFifo() {
  sum1_ = sum2_ = 0.0;
  for (const CalibrationSample& s : fifo_) {
    sum1_ = gamma_ * sum1_ + s.dD * s.dd;
    sum2_ = gamma_ * sum2_ + s.dd * s.dd;
  }
  since_resync_ = 0;
}

}  // namespace ommgps::odometer
