#include "processing/route_layer.hpp"

#include <qgsfeatureiterator.h>
#include <qgsfeaturesource.h>
#include <qgsgeometry.h>

#include <cmath>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "processing/feedback_progress.hpp"

namespace ommgps::plugin {

namespace {

std::string layerSource(const QString& layer) {
  return QStringLiteral("layer '%1'").arg(layer).toStdString();
}

// "EPSG:32630 (WGS 84 / UTM zone 30N)" around the centre of a geographic layer's extent
// (longitude, latitude in degrees; any geographic datum is close enough to pick a zone).
QString utmSuggestion(const QgsRectangle& extent) {
  const QgsPointXY c = extent.center();
  if (extent.isNull() || std::abs(c.y()) > 84.0 || std::abs(c.x()) > 180.0) return {};
  return QString::fromStdString(geo::utmDescription(geo::utmEpsg(c.x(), c.y())));
}

geo::Polyline toPolyline(const QgsPolylineXY& line) {
  geo::Polyline out;
  out.reserve(line.size());
  for (const QgsPointXY& p : line) out.emplace_back(p.x(), p.y());
  return out;
}

// Feature f's accuracy_m into `into`, the larger kept, by libommgps's rules; a null is no
// value.
void addAccuracy(const QgsFeature& f, int field, const QString& layer,
                 std::optional<double>& into) {
  const QVariant v = f.attribute(field);
  if (v.isNull()) return;
  const std::string feature =
      QStringLiteral("feature %1 of layer '%2'").arg(f.id()).arg(layer).toStdString();
  if (v.type() == QVariant::String) {
    io::addRouteAccuracyText(into, v.toString().toStdString(), feature);
  } else {
    io::addRouteAccuracy(into, v.toDouble(), feature);
  }
}

}  // namespace

void requireMetricProjectedCrs(const QgsCoordinateReferenceSystem& crs, const QString& layer,
                               const QgsRectangle& extent) {
  if (!crs.isValid()) {
    throw InputError(layerSource(layer), "has no valid CRS; set the layer's CRS first");
  }
  if (crs.isGeographic()) {
    const QString utm = utmSuggestion(extent);
    throw InputError(layerSource(layer),
                     QStringLiteral("is in the geographic CRS %1 (degrees), but route distances "
                                    "are metres: reproject the layer to a projected CRS%2 first")
                         .arg(crs.authid(), utm.isEmpty() ? QString() : ", e.g. " + utm)
                         .toStdString());
  }
  if (crs.mapUnits() != QgsUnitTypes::DistanceMeters) {
    throw InputError(layerSource(layer),
                     QStringLiteral("is in %1, whose unit is %2: reproject it to a metric CRS")
                         .arg(crs.authid(), QgsUnitTypes::toString(crs.mapUnits()))
                         .toStdString());
  }
}

RouteLayerLines readRouteLayer(QgsFeatureSource& source, FeedbackProgress& progress) {
  const QString name = source.sourceName();
  requireMetricProjectedCrs(source.sourceCrs(), name, source.sourceExtent());
  RouteLayerLines out;
  out.crs = source.sourceCrs();
  const long long total = source.featureCount();
  const int accuracy = source.fields().lookupField(QString(io::kRouteAccuracyField));
  QgsFeatureRequest request;
  if (accuracy >= 0) {
    request.setSubsetOfAttributes(QgsAttributeList{accuracy});
  } else {
    request.setNoAttributes();
  }
  QgsFeatureIterator it = source.getFeatures(request);
  for (QgsFeature f; it.nextFeature(f);) {
    progress.step(++out.features, total);
    if (accuracy >= 0) addAccuracy(f, accuracy, name, out.accuracy_m);
    QgsGeometry g = f.geometry();
    if (g.isNull() || g.isEmpty()) continue;  // no geometry: nothing of the route here
    if (QgsWkbTypes::isCurvedType(g.wkbType())) g.convertToStraightSegment();
    const QgsMultiPolylineXY lines =
        g.isMultipart() ? g.asMultiPolyline() : QgsMultiPolylineXY{g.asPolyline()};
    for (const QgsPolylineXY& line : lines) {
      if (line.size() < 2) {
        throw InputError(
            QStringLiteral("feature %1 of layer '%2'").arg(f.id()).arg(name).toStdString(),
            "has a line part with fewer than 2 vertices");
      }
      out.parts.push_back(toPolyline(line));
    }
  }
  if (out.parts.empty()) {
    throw InputError(layerSource(name),
                     "has no line features (or none is selected, where "
                     "'selected features only' is ticked)");
  }
  return out;
}

io::RouteLine readRouteLine(QgsFeatureSource& source, bool reverse, FeedbackProgress& progress) {
  const RouteLayerLines lines = readRouteLayer(source, progress);
  const geo::JoinedLine joined = geo::joinInTravelOrder(lines.parts, reverse);
  io::RouteLine route;
  route.vertices = joined.vertices;
  route.crs = lines.crs.toWkt(QgsCoordinateReferenceSystem::WKT_PREFERRED_GDAL).toStdString();
  route.crs_name = lines.crs.description().toStdString();
  route.description = QStringLiteral("layer '%1', %2 feature(s), %3 part(s)")
                          .arg(source.sourceName())
                          .arg(lines.features)
                          .arg(joined.parts)
                          .toStdString();
  route.max_gap_m = joined.max_gap_m;
  route.accuracy_m = lines.accuracy_m;
  route.notes.push_back(QStringLiteral("%1 line part(s) joined, %2 reversed, largest gap bridged "
                                       "%3 m")
                            .arg(joined.parts)
                            .arg(joined.reversed_parts)
                            .arg(joined.max_gap_m, 0, 'f', 3)
                            .toStdString());
  return route;
}

}  // namespace ommgps::plugin
