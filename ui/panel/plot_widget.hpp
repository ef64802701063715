#pragma once
// A small scatter/line plot drawn with QPainter (the panel has no charting dependency):
// axes with nice ticks, axis labels, a legend in the corner where it hides the least data,
// and points that answer clicks with the feature id of their epoch.

#include <QWidget>
#include <optional>

#include "panel/plot_frame.hpp"
#include "panel/plot_series.hpp"

namespace ommgps::plugin {

// The outline of a kBand series in the frame's pixels: one polygon (upper edge, then the
// lower edge back) per run of points between NaN gaps; a run of a single point is dropped.
QVector<QPolygonF> bandPolygons(const PlotFrame& f, const QVector<PlotPoint>& points);

class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  explicit PlotWidget(QWidget* parent = nullptr);

  void setAxisLabels(const QString& x_label, const QString& y_label);
  void setSeries(const QVector<PlotSeries>& series);
  const QVector<PlotSeries>& series() const { return series_; }

  // Where a point is drawn in the widget's current size.
  QPointF pixelOf(const PlotPoint& point) const;
  // The point drawn nearest to `pixel`, if one is within the pick radius.
  std::optional<PlotPoint> pointAt(const QPointF& pixel) const;
  // Where the legend is drawn in the widget's current size (empty without series).
  QRectF legendRect() const { return legendBox(frame()); }

  QSize sizeHint() const override { return {360, 220}; }
  QSize minimumSizeHint() const override { return {220, 200}; }

 signals:
  void pointClicked(QgsFeatureId fid);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  PlotFrame frame() const;
  void drawAxes(QPainter& painter, const PlotFrame& f) const;
  void drawSeries(QPainter& painter, const PlotFrame& f, const PlotSeries& s) const;
  void drawLegend(QPainter& painter, const PlotFrame& f) const;
  QRectF legendBox(const PlotFrame& f) const;

  QString x_label_, y_label_;
  QVector<PlotSeries> series_;
};

}  // namespace ommgps::plugin
