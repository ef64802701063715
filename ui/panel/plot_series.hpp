#pragma once
// What the panel plots, read from the algorithms' output layers: each point keeps the id
// of its epoch's feature in the positions layer, so a click on the plot can select it.
// Reading only: every number comes from the layers Match trip and Evaluate beacons wrote.

#include <limits>  // before qgsfeatureid.h: its FID_NULL needs it and it does not include it

#include <qgsfeatureid.h>

#include <QColor>
#include <QString>
#include <QVector>
#include <optional>

class QgsVectorLayer;

namespace ommgps::plugin {

struct PlotPoint {
  double x = 0.0;
  double y = 0.0;
  QgsFeatureId fid = FID_NULL;  // the epoch's feature in the positions layer
};

struct PlotSeries {
  // kBand: a shaded band from -y to +y about zero at each x (no markers, not clickable); a
  // point with a NaN y breaks the band.
  enum class Style { kDots, kLine, kDiamonds, kBand };
  PlotSeries() = default;
  PlotSeries(const QString& label_, const QColor& color_, Style style_ = Style::kDots)
      : label(label_), color(color_), style(style_) {}

  QString label;  // the legend entry
  QColor color;
  Style style = Style::kDots;
  QVector<PlotPoint> points;  // in ascending x
};

// The colours of the positions style (ui/styles/positions.qml), by the field "source".
QColor sourceColor(const QString& source);

// Per epoch, the distance of the raw GPS fix from the route (raw_distance_m) against
// chainage: one series for GPS epochs and one for odometer epochs, each only where it has
// points (the tight estimator often has no odometer epoch), so the legend names only what is
// drawn; epochs without either value are left out. Throws InputError if the layer lacks a
// field.
QVector<PlotSeries> rawDistanceAlongChainage(const QgsVectorLayer& positions);

// The beacon errors of the beacon accuracy layer against chainage: OMMGPS's (error_m) and,
// if the layer has gps_error_m, GPS alone's. The chainage is the beacon's own (field
// chainage) or else that of the epoch nearest in time to its detection; each point picks
// that epoch. Throws InputError as above.
QVector<PlotSeries> beaconErrorsAlongChainage(const QgsVectorLayer& beacons,
                                              const QgsVectorLayer& positions);

// The +-bound95_m band of the positions layer against chainage: the 95 % bound of each
// epoch's position error, a gap at an epoch where it is NULL. Nullopt where the layer has no
// bound95_m field or no value in it: then no band is drawn.
std::optional<PlotSeries> bound95Band(const QgsVectorLayer& positions);

// The odometer correction factors, C (global) and Ct (moving window; ALGORITHMS.md §4.1),
// and the tight estimator's odometer scale (odo_scale), against seconds since the first
// epoch: only those with values, so the legend names only what is drawn (the paper's loop
// leaves odo_scale NULL, the tight estimator C and Ct).
QVector<PlotSeries> correctionFactorOverTime(const QgsVectorLayer& positions);

// A time attribute (QDateTime, ISO 8601 text or seconds) in seconds; NaN if it is none.
double timeSeconds(const QVariant& value);

}  // namespace ommgps::plugin
