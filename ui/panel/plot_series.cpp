#include "panel/plot_series.hpp"

#include "ommgps/core/input_error.hpp"

#include <qgsfeatureiterator.h>
#include <qgsfeaturerequest.h>
#include <qgsvectorlayer.h>

#include <QDateTime>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace ommgps::plugin {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The indices of `names` in the layer's fields; throws naming the layer and the field.
QVector<int> requireFields(const QgsVectorLayer& layer, const QStringList& names) {
  QVector<int> indices;
  for (const QString& name : names) {
    const int index = layer.fields().lookupField(name);
    if (index < 0) {
      throw InputError("layer '" + layer.name().toStdString() + "'",
                       "has no field '" + name.toStdString() + "' (expected an output of " +
                           "the OMMGPS algorithms)");
    }
    indices << index;
  }
  return indices;
}

double number(const QVariant& value) {
  bool ok = false;
  const double v = value.isNull() ? kNaN : value.toDouble(&ok);
  return ok ? v : kNaN;
}

// Calls fn(feature) for every feature of the layer, attributes only.
template <typename Fn>
void forEachFeature(const QgsVectorLayer& layer, Fn fn) {
  QgsFeature feature;
  QgsFeatureIterator it =
      layer.getFeatures(QgsFeatureRequest().setFlags(QgsFeatureRequest::NoGeometry));
  while (it.nextFeature(feature)) fn(feature);
}

void sortByX(PlotSeries& series) {
  std::stable_sort(series.points.begin(), series.points.end(),
                   [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x; });
}

// Adds (x, y) to the series when both are finite.
void addPoint(PlotSeries& series, double x, double y, QgsFeatureId fid) {
  if (std::isfinite(x) && std::isfinite(y)) series.points.push_back({x, y, fid});
}

struct Epoch {
  QgsFeatureId fid;
  double chainage;
};

// The positions epochs by time (s), for finding the epoch of a beacon detection.
std::map<double, Epoch> epochsByTime(const QgsVectorLayer& positions) {
  const QVector<int> f = requireFields(positions, {"time", "chainage"});
  std::map<double, Epoch> epochs;
  QgsFeature feature;
  QgsFeatureIterator it =
      positions.getFeatures(QgsFeatureRequest().setFlags(QgsFeatureRequest::NoGeometry));
  while (it.nextFeature(feature)) {
    const double t = timeSeconds(feature.attribute(f[0]));
    if (std::isfinite(t)) epochs[t] = {feature.id(), number(feature.attribute(f[1]))};
  }
  return epochs;
}

const Epoch* nearest(const std::map<double, Epoch>& epochs, double t) {
  if (epochs.empty() || !std::isfinite(t)) return nullptr;
  auto after = epochs.lower_bound(t);
  if (after == epochs.end()) return &std::prev(after)->second;
  if (after == epochs.begin()) return &after->second;
  auto before = std::prev(after);
  return (t - before->first <= after->first - t) ? &before->second : &after->second;
}

}  // namespace

QColor sourceColor(const QString& source) {
  if (source == QLatin1String("gps")) return QColor(46, 158, 68);
  if (source == QLatin1String("odometer")) return QColor(31, 120, 180);
  return QColor(158, 158, 158);
}

double timeSeconds(const QVariant& value) {
  if (value.isNull()) return kNaN;
  QDateTime time = value.toDateTime();
  if (value.type() == QVariant::String) {
    time = QDateTime::fromString(value.toString(), Qt::ISODateWithMs);
    if (!time.isValid()) return number(value);
  }
  if (!time.isValid()) return number(value);
  time.setTimeSpec(Qt::UTC);  // GPS time without a zone: only differences matter here
  return time.toMSecsSinceEpoch() / 1000.0;
}

QVector<PlotSeries> rawDistanceAlongChainage(const QgsVectorLayer& positions) {
  const QVector<int> f = requireFields(positions, {"chainage", "raw_distance_m", "source"});
  PlotSeries gps{QObject::tr("Raw fix to route, GPS epochs"), sourceColor("gps")};
  PlotSeries odometer{QObject::tr("Raw fix to route, odometer epochs"), sourceColor("odometer")};
  forEachFeature(positions, [&](const QgsFeature& feature) {
    const QString source = feature.attribute(f[2]).toString();
    PlotSeries* series = source == QLatin1String("gps")        ? &gps
                         : source == QLatin1String("odometer") ? &odometer
                                                               : nullptr;
    if (series) {
      addPoint(*series, number(feature.attribute(f[0])), number(feature.attribute(f[1])),
               feature.id());
    }
  });
  QVector<PlotSeries> out;
  for (PlotSeries* s : {&gps, &odometer}) {
    sortByX(*s);
    if (!s->points.isEmpty()) out << *s;
  }
  return out;
}

QVector<PlotSeries> beaconErrorsAlongChainage(const QgsVectorLayer& beacons,
                                              const QgsVectorLayer& positions) {
  const QVector<int> f = requireFields(beacons, {"time", "error_m"});
  const int chainage = beacons.fields().lookupField(QStringLiteral("chainage"));
  const int gps_error = beacons.fields().lookupField(QStringLiteral("gps_error_m"));
  const std::map<double, Epoch> epochs = epochsByTime(positions);
  PlotSeries ommgps{QObject::tr("Beacon error, OMMGPS"), QColor(20, 20, 20),
                    PlotSeries::Style::kDiamonds};
  PlotSeries gps_only{QObject::tr("Beacon error, GPS only"), QColor(200, 40, 40),
                      PlotSeries::Style::kDiamonds};
  forEachFeature(beacons, [&](const QgsFeature& feature) {
    const Epoch* epoch = nearest(epochs, timeSeconds(feature.attribute(f[0])));
    if (!epoch) return;
    const double s = chainage >= 0 ? number(feature.attribute(chainage)) : epoch->chainage;
    addPoint(ommgps, s, number(feature.attribute(f[1])), epoch->fid);
    if (gps_error >= 0) addPoint(gps_only, s, number(feature.attribute(gps_error)), epoch->fid);
  });
  sortByX(ommgps);
  sortByX(gps_only);
  return gps_error >= 0 ? QVector<PlotSeries>{ommgps, gps_only} : QVector<PlotSeries>{ommgps};
}

std::optional<PlotSeries> bound95Band(const QgsVectorLayer& positions) {
  const int bound = positions.fields().lookupField(QStringLiteral("bound95_m"));
  if (bound < 0) return std::nullopt;
  const int chainage = requireFields(positions, {"chainage"})[0];
  PlotSeries band{QObject::tr("\u00b1 95 % bound"), QColor(120, 150, 200, 90),
                  PlotSeries::Style::kBand};
  bool any = false;
  forEachFeature(positions, [&](const QgsFeature& feature) {
    const double s = number(feature.attribute(chainage));
    const double b = number(feature.attribute(bound));
    if (!std::isfinite(s)) return;  // an epoch without a position
    any = any || std::isfinite(b);
    band.points.push_back({s, b, feature.id()});  // NaN: a gap in the band
  });
  if (!any) return std::nullopt;
  sortByX(band);
  return band;
}

QVector<PlotSeries> correctionFactorOverTime(const QgsVectorLayer& positions) {
  const QVector<int> f = requireFields(positions, {"time", "C", "Ct"});
  // The tight estimator's own scale, where the layer has it (NULL under the paper's loop).
  const int scale = positions.fields().lookupField(QStringLiteral("odo_scale"));
  PlotSeries c{QObject::tr("C (global factor)"), QColor(200, 40, 40), PlotSeries::Style::kLine};
  PlotSeries ct{QObject::tr("Ct (moving-window factor)"), QColor(240, 150, 30)};
  PlotSeries estimated{QObject::tr("odometer scale (tight estimator)"), QColor(40, 110, 200),
                       PlotSeries::Style::kLine};
  double first = std::numeric_limits<double>::infinity();
  forEachFeature(positions, [&](const QgsFeature& feature) {
    const double t = timeSeconds(feature.attribute(f[0]));
    if (std::isfinite(t)) first = std::min(first, t);
    addPoint(c, t, number(feature.attribute(f[1])), feature.id());
    addPoint(ct, t, number(feature.attribute(f[2])), feature.id());
    if (scale >= 0) addPoint(estimated, t, number(feature.attribute(scale)), feature.id());
  });
  QVector<PlotSeries> out;
  for (PlotSeries* s : {&c, &ct, &estimated}) {
    for (PlotPoint& p : s->points) p.x -= first;
    sortByX(*s);
    if (!s->points.isEmpty()) out << *s;
  }
  return out;
}

}  // namespace ommgps::plugin
