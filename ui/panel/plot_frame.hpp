#pragma once
// The geometry of a plot, kept apart from painting so it can be tested: "nice" axis ticks
// (1, 2 or 5 times a power of ten), the mapping between data and pixel coordinates, and
// the thinning of long series to what the pixels can show.

#include <QPointF>
#include <QPolygonF>
#include <QRectF>
#include <QVector>

namespace ommgps::plugin {

// About `target` ticks spanning [lo, hi]: the first at or below lo, the last at or above hi,
// equally spaced by 1, 2 or 5 x 10^k. An empty or degenerate range is widened first.
QVector<double> niceTicks(double lo, double hi, int target = 5);

// The vertices a polyline in pixels needs: of each run of vertices in one pixel column the
// first, lowest, highest and last, in their order. A day of 1 s epochs then draws as fast as
// a few hundred points, and looks the same.
QPolygonF pixelEnvelope(const QPolygonF& line);

// The points, without those whose pixel an earlier point already marks.
QVector<QPointF> distinctPixels(const QVector<QPointF>& points);

class PlotFrame {
 public:
  PlotFrame() = default;
  // The data ranges are widened to their nice ticks; `area` is the plot area in pixels.
  PlotFrame(const QRectF& area, double x_lo, double x_hi, double y_lo, double y_hi);

  QPointF toPixel(double x, double y) const;
  const QRectF& area() const { return area_; }
  const QVector<double>& xTicks() const { return x_ticks_; }
  const QVector<double>& yTicks() const { return y_ticks_; }

 private:
  QRectF area_;
  QVector<double> x_ticks_, y_ticks_;
};

}  // namespace ommgps::plugin
