#include "panel/plot_frame.hpp"

#include <cmath>

namespace ommgps::plugin {

QVector<double> niceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0.0;
  if (hi - lo < 1e-9 * std::max(1.0, std::abs(lo))) {  // one value: a range around it
    const double half = std::max(1.0, std::abs(lo) * 0.1);
    lo -= half;
    hi += half;
  }
  const double raw = (hi - lo) / std::max(1, target);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade * 10.0;
  for (double m : {1.0, 2.0, 5.0}) {
    if (raw <= m * decade) {
      step = m * decade;
      break;
    }
  }
  const long first = static_cast<long>(std::floor(lo / step + 1e-9));
  const long last = static_cast<long>(std::ceil(hi / step - 1e-9));
  QVector<double> ticks;
  for (long i = first; i <= last; ++i) ticks << i * step;
  return ticks;
}

PlotFrame::PlotFrame(const QRectF& area, double x_lo, double x_hi, double y_lo, double y_hi)
    : area_(area), x_ticks_(niceTicks(x_lo, x_hi)), y_ticks_(niceTicks(y_lo, y_hi)) {}

QPointF PlotFrame::toPixel(double x, double y) const {
  if (x_ticks_.size() < 2 || y_ticks_.size() < 2) return area_.center();
  const double x0 = x_ticks_.front(), x1 = x_ticks_.back();
  const double y0 = y_ticks_.front(), y1 = y_ticks_.back();
  return {area_.left() + (x - x0) / (x1 - x0) * area_.width(),
          area_.bottom() - (y - y0) / (y1 - y0) * area_.height()};
}

}  // namespace ommgps::plugin
