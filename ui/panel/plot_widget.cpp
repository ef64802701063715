#include "panel/plot_widget.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ommgps::plugin {

namespace {

constexpr double kPickRadiusPx = 6.0;  // how near a click must be to pick a point
constexpr double kMarkerPx = 3.0;      // marker half-size

QString tickLabel(double value, const QVector<double>& ticks) {
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return QString::number(std::abs(value) < step * 1e-9 ? 0.0 : value, 'f', decimals);
}

void drawMarker(QPainter& painter, const QPointF& p, PlotSeries::Style style) {
  if (style == PlotSeries::Style::kDiamonds) {
    const double r = kMarkerPx + 1.5;
    QPainterPath diamond;
    diamond.moveTo(p.x(), p.y() - r);
    diamond.lineTo(p.x() + r, p.y());
    diamond.lineTo(p.x(), p.y() + r);
    diamond.lineTo(p.x() - r, p.y());
    diamond.closeSubpath();
    painter.drawPath(diamond);
  } else {
    painter.drawEllipse(p, kMarkerPx - 0.5, kMarkerPx - 0.5);
  }
}

// How many of the series' drawn points (a band's two edges) fall inside `box`.
int pointsInside(const QRectF& box, const PlotFrame& f, const QVector<PlotSeries>& series) {
  int n = 0;
  for (const PlotSeries& s : series) {
    const bool band = s.style == PlotSeries::Style::kBand;
    for (const PlotPoint& p : s.points) {
      if (!std::isfinite(p.y)) continue;
      n += box.contains(f.toPixel(p.x, p.y));
      if (band) n += box.contains(f.toPixel(p.x, -p.y));
    }
  }
  return n;
}

}  // namespace

QVector<QPolygonF> bandPolygons(const PlotFrame& f, const QVector<PlotPoint>& points) {
  QVector<QPolygonF> runs;
  QPolygonF upper, lower;
  const auto close = [&] {
    if (upper.size() >= 2) {
      std::reverse(lower.begin(), lower.end());
      runs << (upper << lower);
    }
    upper.clear(), lower.clear();
  };
  for (const PlotPoint& p : points) {
    if (!std::isfinite(p.y)) {
      close();
      continue;
    }
    upper << f.toPixel(p.x, p.y);
    lower << f.toPixel(p.x, -p.y);
  }
  close();
  return runs;
}

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent) {
  setBackgroundRole(QPalette::Base);
  setAutoFillBackground(true);
}

void PlotWidget::setAxisLabels(const QString& x_label, const QString& y_label) {
  x_label_ = x_label;
  y_label_ = y_label;
  update();
}

void PlotWidget::setSeries(const QVector<PlotSeries>& series) {
  series_ = series;
  update();
}

PlotFrame PlotWidget::frame() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double x_lo = inf, x_hi = -inf, y_lo = inf, y_hi = -inf;
  for (const PlotSeries& s : series_) {
    const bool band = s.style == PlotSeries::Style::kBand;
    for (const PlotPoint& p : s.points) {
      if (!std::isfinite(p.y)) continue;  // a gap in a band
      x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
      y_lo = std::min(y_lo, band ? -p.y : p.y), y_hi = std::max(y_hi, p.y);
    }
  }
  // Margins from the font: room for the tick labels and the axis titles.
  const QFontMetrics m = fontMetrics();
  const int left = m.horizontalAdvance(QStringLiteral("-000.00")) + m.height() + 8;
  const int right = m.horizontalAdvance(QStringLiteral("00000")) / 2 + 4, top = m.height() / 2;
  const int bottom = 2 * m.height() + 10;
  const QRectF area(left, top, std::max(1, width() - left - right),
                    std::max(1, height() - top - bottom));
  return PlotFrame(area, x_lo, x_hi, y_lo, y_hi);
}

QPointF PlotWidget::pixelOf(const PlotPoint& point) const {
  return frame().toPixel(point.x, point.y);
}

std::optional<PlotPoint> PlotWidget::pointAt(const QPointF& pixel) const {
  const PlotFrame f = frame();
  std::optional<PlotPoint> best;
  double best_distance = kPickRadiusPx;
  for (const PlotSeries& s : series_) {
    if (s.style == PlotSeries::Style::kBand) continue;  // shading, not points
    for (const PlotPoint& p : s.points) {
      const QPointF d = f.toPixel(p.x, p.y) - pixel;
      const double distance = std::hypot(d.x(), d.y());
      if (distance <= best_distance) best = p, best_distance = distance;
    }
  }
  return best;
}

void PlotWidget::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  if (const auto point = pointAt(event->localPos())) emit pointClicked(point->fid);
}

void PlotWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const PlotFrame f = frame();
  drawAxes(painter, f);
  painter.save();
  painter.setClipRect(
      f.area().adjusted(-kMarkerPx - 2, -kMarkerPx - 2, kMarkerPx + 2, kMarkerPx + 2));
  // Bands beneath everything, lines last, over the dots.
  for (const PlotSeries::Style layer : {PlotSeries::Style::kBand, PlotSeries::Style::kDots,
                                        PlotSeries::Style::kDiamonds, PlotSeries::Style::kLine}) {
    for (const PlotSeries& s : series_) {
      if (s.style == layer) drawSeries(painter, f, s);
    }
  }
  painter.restore();
  drawLegend(painter, f);
}

void PlotWidget::drawAxes(QPainter& painter, const PlotFrame& f) const {
  const QRectF& a = f.area();
  const QFontMetrics metrics = painter.fontMetrics();
  const QColor grid = palette().color(QPalette::Mid).lighter(140);
  painter.setPen(palette().color(QPalette::Text));
  for (double t : f.xTicks()) {
    const double x = f.toPixel(t, 0).x();
    painter.setPen(grid);
    painter.drawLine(QPointF(x, a.top()), QPointF(x, a.bottom()));
    painter.setPen(palette().color(QPalette::Text));
    painter.drawLine(QPointF(x, a.bottom()), QPointF(x, a.bottom() + 4));
    const QString label = tickLabel(t, f.xTicks());
    painter.drawText(
        QPointF(x - metrics.horizontalAdvance(label) / 2.0, a.bottom() + 6 + metrics.ascent()),
        label);
  }
  for (double t : f.yTicks()) {
    const double y = f.toPixel(0, t).y();
    painter.setPen(grid);
    painter.drawLine(QPointF(a.left(), y), QPointF(a.right(), y));
    painter.setPen(palette().color(QPalette::Text));
    painter.drawLine(QPointF(a.left() - 4, y), QPointF(a.left(), y));
    const QString label = tickLabel(t, f.yTicks());
    painter.drawText(
        QPointF(a.left() - 6 - metrics.horizontalAdvance(label), y + metrics.ascent() / 2.0 - 1),
        label);
  }
  painter.drawRect(a);
  painter.drawText(QRectF(a.left(), height() - metrics.height() - 2, a.width(), metrics.height()),
                   Qt::AlignHCenter, x_label_);
  painter.save();
  painter.translate(2, a.center().y());
  painter.rotate(-90);
  painter.drawText(QRectF(-a.height() / 2, 0, a.height(), metrics.height()), Qt::AlignHCenter,
                   y_label_);
  painter.restore();
}

void PlotWidget::drawSeries(QPainter& painter, const PlotFrame& f, const PlotSeries& s) const {
  if (s.style == PlotSeries::Style::kBand) {
    painter.setPen(Qt::NoPen);
    painter.setBrush(s.color);
    for (const QPolygonF& run : bandPolygons(f, s.points)) painter.drawPolygon(run);
    return;
  }
  painter.setPen(QPen(s.color, 1.2));
  QPolygonF pixels;
  for (const PlotPoint& p : s.points) pixels << f.toPixel(p.x, p.y);
  if (s.style == PlotSeries::Style::kLine) {
    painter.setBrush(Qt::NoBrush);
    painter.drawPolyline(pixelEnvelope(pixels));
    return;
  }
  painter.setBrush(s.color);
  for (const QPointF& p : distinctPixels(pixels)) drawMarker(painter, p, s.style);
}

// Of the plot area's four corners, the one whose box hides the fewest points; the top right
// where several tie (a line across the plot would otherwise vanish under the legend).
QRectF PlotWidget::legendBox(const PlotFrame& f) const {
  if (series_.isEmpty()) return {};
  const QFontMetrics metrics = fontMetrics();
  int widest = 0;
  for (const PlotSeries& s : series_) widest = std::max(widest, metrics.horizontalAdvance(s.label));
  const QSizeF size(widest + 26, (metrics.height() + 2) * series_.size() + 4);
  const QRectF& a = f.area();
  const double left = a.left() + 4, right = a.right() - 4 - size.width();
  const double top = a.top() + 4, bottom = a.bottom() - 4 - size.height();
  QRectF best;
  int fewest = std::numeric_limits<int>::max();
  for (const QPointF& corner :
       {QPointF(right, top), QPointF(left, top), QPointF(right, bottom), QPointF(left, bottom)}) {
    const QRectF box(corner, size);
    const int n = pointsInside(box, f, series_);
    if (n < fewest) best = box, fewest = n;
  }
  return best;
}

void PlotWidget::drawLegend(QPainter& painter, const PlotFrame& f) const {
  const QFontMetrics metrics = painter.fontMetrics();
  const double row = metrics.height() + 2;
  const QRectF box = legendBox(f);
  if (series_.isEmpty()) return;
  painter.setPen(palette().color(QPalette::Mid));
  QColor fill = palette().color(QPalette::Base);
  fill.setAlpha(220);
  painter.setBrush(fill);
  painter.drawRect(box);
  for (int i = 0; i < series_.size(); ++i) {
    const PlotSeries& s = series_[i];
    const QPointF mark(box.left() + 11, box.top() + 2 + row * (i + 0.5));
    painter.setPen(QPen(s.color, 1.2));
    painter.setBrush(s.color);
    if (s.style == PlotSeries::Style::kBand) {
      painter.setPen(Qt::NoPen);
      painter.drawRect(QRectF(mark - QPointF(7, 4), mark + QPointF(7, 4)));
    } else if (s.style == PlotSeries::Style::kLine) {
      painter.drawLine(mark - QPointF(7, 0), mark + QPointF(7, 0));
    } else {
      drawMarker(painter, mark, s.style);
    }
    painter.setPen(palette().color(QPalette::Text));
    painter.drawText(QPointF(box.left() + 22, mark.y() + metrics.ascent() / 2.0 - 1), s.label);
  }
}

}  // namespace ommgps::plugin
