#include "processing/beacon_layers.hpp"

#include "ommgps/core/input_error.hpp"

#include <qgsfeatureiterator.h>

#include <QDateTime>
#include <algorithm>
#include <cmath>

namespace ommgps::plugin {

namespace {

int requiredField(const QgsFeatureSource& source, const QString& name) {
  const int i = source.fields().lookupField(name);
  if (i < 0) {
    throw InputError(layerName(source), "has no field '" + name.toStdString() +
                                            "': expected the positions of 'Match trip to route'");
  }
  return i;
}

bool located(const QgsFeature& f) {
  return f.hasGeometry() && !f.geometry().isEmpty();
}

template <class Record>
void sortByTime(std::vector<Record>& records) {
  std::stable_sort(records.begin(), records.end(),
                   [](const Record& a, const Record& b) { return a.t < b.t; });
}

}  // namespace

std::string layerName(const QgsFeatureSource& source) {
  return QStringLiteral("layer '%1'").arg(source.sourceName()).toStdString();
}

GpsTime timeOf(const QVariant& value, const std::string& where) {
  const QString text = value.type() == QVariant::DateTime
                           ? value.toDateTime().toString(Qt::ISODateWithMs)
                           : value.toString();
  const auto t = GpsTime::parseIso(text.toStdString());
  if (!t) throw InputError(where, "time '" + text.toStdString() + "' is not ISO 8601");
  return *t;
}

std::string featureName(const QgsFeatureSource& source, const QgsFeature& f) {
  return QStringLiteral("feature %1 of layer '%2'")
      .arg(f.id())
      .arg(source.sourceName())
      .toStdString();
}

Vec2 pointOf(const QgsFeatureSource& source, const QgsFeature& f) {
  const QgsPointXY p = f.geometry().asPoint();
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
    throw InputError(featureName(source, f), "has no usable point");
  }
  return {p.x(), p.y()};
}

std::vector<evaluation::TrackEpoch> readTrack(QgsFeatureSource& source) {
  const int time = requiredField(source, QStringLiteral("time"));
  const int chainage = requiredField(source, QStringLiteral("chainage"));
  const int from = requiredField(source, QStringLiteral("source"));
  std::vector<evaluation::TrackEpoch> track;
  QgsFeatureIterator it = source.getFeatures();
  for (QgsFeature f; it.nextFeature(f);) {
    if (!located(f)) continue;  // an epoch without a position
    const auto src = f.attribute(from).toString() == QLatin1String("gps")
                         ? evaluation::PositionSource::gps_anchored
                         : evaluation::PositionSource::odometer;
    track.push_back({timeOf(f.attribute(time), featureName(source, f)), pointOf(source, f),
                     f.attribute(chainage).toDouble(), src});
  }
  if (track.size() < 2) throw InputError(layerName(source), "has fewer than 2 positions");
  sortByTime(track);
  return track;
}

std::vector<evaluation::RawFix> readRaw(QgsFeatureSource& source) {
  const int time = requiredField(source, QStringLiteral("time"));
  std::vector<evaluation::RawFix> raw;
  QgsFeatureIterator it = source.getFeatures();
  for (QgsFeature f; it.nextFeature(f);) {
    if (located(f))
      raw.push_back({timeOf(f.attribute(time), featureName(source, f)), pointOf(source, f)});
  }
  sortByTime(raw);
  return raw;
}

Detections readDetections(QgsFeatureSource& layer, const QString& id_field,
                          const QString& time_field) {
  const int id = layer.fields().lookupField(id_field);
  const int time = layer.fields().lookupField(time_field);
  if (id < 0 || time < 0) {
    throw InputError(layerName(layer),
                     "has no such id or time field (BEACON_ID_FIELD, "
                     "BEACON_TIME_FIELD)");
  }
  Detections out{{}, layerName(layer)};
  QgsFeatureIterator it = layer.getFeatures();
  for (QgsFeature f; it.nextFeature(f);) {
    out.beacons.push_back({f.attribute(id).toString().toStdString(),
                           timeOf(f.attribute(time), featureName(layer, f)), pointOf(layer, f),
                           static_cast<long>(f.id())});
  }
  return out;
}

}  // namespace ommgps::plugin
