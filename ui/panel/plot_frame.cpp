#include "panel/plot_frame.hpp"

#include <QPair>
#include <QSet>
#include <algorithm>
#include <array>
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

QPolygonF pixelEnvelope(const QPolygonF& line) {
  QPolygonF out;
  for (int i = 0; i < line.size();) {
    const double column = std::floor(line[i].x());
    int lowest = i, highest = i, last = i;
    for (; last + 1 < line.size() && std::floor(line[last + 1].x()) == column; ++last) {
      if (line[last + 1].y() < line[lowest].y()) lowest = last + 1;
      if (line[last + 1].y() > line[highest].y()) highest = last + 1;
    }
    std::array<int, 4> keep = {i, lowest, highest, last};
    std::sort(keep.begin() + 1, keep.end() - 1);  // the extremes in the order they come
    for (std::size_t k = 0; k < keep.size(); ++k) {
      if (k == 0 || keep[k] != keep[k - 1]) out << line[keep[k]];
    }
    i = last + 1;
  }
  return out;
}

QVector<QPointF> distinctPixels(const QVector<QPointF>& points) {
  QVector<QPointF> out;
  QSet<QPair<long, long>> marked;
  for (const QPointF& p : points) {
    const QPair<long, long> pixel(std::lround(p.x()), std::lround(p.y()));
    if (!marked.contains(pixel)) {
      marked.insert(pixel);
      out << p;
    }
  }
  return out;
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
