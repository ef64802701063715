#include "processing/algorithm.hpp"
#include "processing/algorithms.hpp"

#include <qgslinestring.h>
#include <qgsprocessingoutputs.h>
#include <qgsprocessingparameters.h>
#include <qgsrasterlayer.h>

#include <optional>

#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"
#include "processing/feedback_progress.hpp"
#include "processing/output_sink.hpp"
#include "processing/output_style.hpp"
#include "processing/raster_layer.hpp"
#include "processing/route_layer.hpp"

namespace ommgps::plugin {

namespace {

const geo::RouteParameters kDefaults;  // the offset and mitre limit of ALGORITHMS.md §8

QgsFields segmentFields() {
  QgsFields fields;
  fields.append(QgsField(QStringLiteral("segment"), QVariant::Int));
  for (const char* name :
       {"chainage_2d", "chainage_3d", "length_2d", "length_3d", "height_start", "height_end"}) {
    fields.append(QgsField(QString::fromLatin1(name), QVariant::Double));
  }
  return fields;
}

QVariant height(const std::optional<double>& h) {
  return h ? QVariant(*h) : QVariant();
}

// The route after join and offset, with DTM heights at its vertices where a DTM is given.
geo::Route buildRoute(const geo::Polyline& line, const QgsRasterLayer* dtm,
                      const std::string& crs_wkt) {
  if (!dtm) return geo::Route(line);
  const geo::Terrain terrain(gdalSource(*dtm), crs_wkt);
  return geo::Route::withTerrain(line, terrain);
}

// Segment a (vertices a, a + 1), with DTM heights as Z where there is a DTM (0 where a
// vertex is off it; its height attribute is then empty).
QgsGeometry segmentGeometry(const geo::Route& route, std::size_t a, bool has_heights) {
  const Vec2& p = route.vertices()[a];
  const Vec2& q = route.vertices()[a + 1];
  const QVector<double> x{p.x(), q.x()}, y{p.y(), q.y()};
  if (!has_heights) return QgsGeometry(new QgsLineString(x, y));
  const auto& h = route.heights();
  return QgsGeometry(new QgsLineString(x, y, {h[a].value_or(0.0), h[a + 1].value_or(0.0)}));
}

void writeSegments(const geo::Route& route, bool has_heights, OutputSink& sink,
                   FeedbackProgress& progress) {
  const std::size_t count = route.segmentCount();
  const auto& h = route.heights();
  for (std::size_t a = 0; a < count; ++a) {
    progress.step(long(a), long(count));
    const std::size_t b = a + 1;
    QgsAttributes values;
    values << int(a) << route.chainage2d(a) << route.chainage3d(a)
           << route.chainage2d(b) - route.chainage2d(a) << route.chainage3d(b) - route.chainage3d(a)
           << (has_heights ? height(h[a]) : QVariant())
           << (has_heights ? height(h[b]) : QVariant());
    QgsFeature f(sink.fields());
    f.setGeometry(segmentGeometry(route, a, has_heights));
    f.setAttributes(values);
    sink.add(f);
  }
}

// Processing algorithm "Build offset route": the route line R of ALGORITHMS.md section 1.3,
// the centre-line offset to the left of travel, one feature per segment with its 2D and 3D
// chainage and length (3D from an optional DTM, section 1.4 and Algorithm 2).
class BuildOffsetRoute : public Algorithm {
 public:
  BuildOffsetRoute()
      : Algorithm(
            {Group::kRoute, "buildoffsetroute", QT_TRANSLATE_NOOP("ommgps", "Build offset route"),
             QT_TRANSLATE_NOOP(
                 "ommgps", "route,offset,centre-line,center line,chainage,3d length,dtm,bus")}) {}
  QgsProcessingAlgorithm* createInstance() const override { return new BuildOffsetRoute; }
  void initAlgorithm(const QVariantMap& configuration) override;

 protected:
  QString helpSummary() const override;
  QVariantMap run(const QVariantMap& parameters, QgsProcessingContext& context,
                  QgsProcessingFeedback* feedback) override;
};

}  // namespace

QString BuildOffsetRoute::helpSummary() const {
  return QObject::tr(
      "<p>Builds the route line OMMGPS positions the vehicle on: the road centre-line, its "
      "parts joined in travel order, offset to the left of the direction of travel (the paper's "
      "5&nbsp;m offset centre-line, on which odometer distances are traced and beacon truth "
      "positions are taken). Each output feature is one segment with its chainage (distance "
      "along the route from its start) and length, in 2D and, where a DTM is given, in 3D "
      "(the <i>distance3d</i> of the paper's Algorithm&nbsp;2, DTM heights interpolated "
      "bilinearly at the vertices; segments off the DTM count their 2D length).</p>"
      "<p>The route layer must be in a projected CRS in metres.</p>");
}

void BuildOffsetRoute::initAlgorithm(const QVariantMap&) {
  addRouteParameters(
      QObject::tr("Line layer of the road centre-line in the direction of travel; its "
                  "features (or the selected ones) and their parts are joined end to "
                  "end, starting from the first feature."));
  auto* offset = new QgsProcessingParameterDistance(
      QStringLiteral("OFFSET"), QObject::tr("Offset to the left of travel"), kDefaults.offset_m,
      QStringLiteral("INPUT"), false, -100.0, 100.0);
  offset->setDefaultUnit(QgsUnitTypes::DistanceMeters);
  addDocumented(offset, QObject::tr("Distance of the route line from the centre-line, in the "
                                    "route layer's units, positive to the left of travel, "
                                    "negative to the right; 0 keeps the centre-line. The paper "
                                    "uses 5 m left (a bus in the nearside lane)."));
  addDtmParameter(
      QObject::tr("Optional terrain model (any raster GDAL reads, any CRS) for the "
                  "vertex heights and the 3D chainage. Without it the 3D values equal "
                  "the 2D ones."));
  auto* miter = new QgsProcessingParameterNumber(
      QStringLiteral("MITER_LIMIT"), QObject::tr("Mitre limit"),
      QgsProcessingParameterNumber::Double, kDefaults.offset.miter_limit, false, 1.0, 100.0);
  addDocumented(miter,
                QObject::tr("A corner's mitre join longer than this many times the offset "
                            "is bevelled instead."),
                true);
  addDocumented(
      new QgsProcessingParameterFeatureSink(QStringLiteral("OUTPUT"), QObject::tr("Offset route"),
                                            QgsProcessing::TypeVectorLine),
      QObject::tr("One line per segment, in travel order: segment (index), "
                  "chainage_2d and chainage_3d at its start (m), length_2d and "
                  "length_3d (m), height_start and height_end (DTM, m; empty "
                  "without DTM or off it)."));
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("LENGTH_2D"),
                                          QObject::tr("Route length, 2D (m)")));
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("LENGTH_3D"),
                                          QObject::tr("Route length, 3D (m)")));
}

QVariantMap BuildOffsetRoute::run(const QVariantMap& parameters, QgsProcessingContext& context,
                                  QgsProcessingFeedback* feedback) {
  FeedbackProgress progress(feedback);
  std::unique_ptr<QgsProcessingFeatureSource> source =
      requiredSource(parameters, QStringLiteral("INPUT"), context);
  const io::RouteLine centreline = readRouteLine(
      *source, parameterAsBool(parameters, QStringLiteral("REVERSE"), context), progress);
  for (const std::string& note : centreline.notes) progress.info(QString::fromStdString(note));

  const double offset_m = parameterAsDouble(parameters, QStringLiteral("OFFSET"), context);
  geo::OffsetOptions options;
  options.miter_limit = parameterAsDouble(parameters, QStringLiteral("MITER_LIMIT"), context);
  const geo::Polyline line = offset_m == 0.0
                                 ? centreline.vertices
                                 : geo::offsetLeft(centreline.vertices, offset_m, options);
  const QgsRasterLayer* dtm = parameterAsRasterLayer(parameters, QStringLiteral("DTM"), context);
  const geo::Route route = buildRoute(line, dtm, centreline.crs);
  if (dtm && route.segmentsWithout3d() > 0) {
    progress.warn(QObject::tr("%1 of %2 segment(s) have an end off the DTM (or on NODATA): their "
                              "3D length is their 2D length")
                      .arg(route.segmentsWithout3d())
                      .arg(route.segmentCount()));
  }

  OutputSink sink =
      createSink(parameters, QStringLiteral("OUTPUT"), context, segmentFields(),
                 dtm ? QgsWkbTypes::LineStringZ : QgsWkbTypes::LineString, source->sourceCrs());
  writeSegments(route, dtm != nullptr, sink, progress);
  progress.info(QObject::tr("route line: %1 segment(s), %2 m in 2D, %3 m in 3D")
                    .arg(route.segmentCount())
                    .arg(route.length2d(), 0, 'f', 3)
                    .arg(route.length3d(), 0, 'f', 3));
  const QString destination = sink.finish();
  styleOutput(destination, OutputStyle::kOffsetRoute, context, progress);
  return {{QStringLiteral("OUTPUT"), destination},
          {QStringLiteral("LENGTH_2D"), route.length2d()},
          {QStringLiteral("LENGTH_3D"), route.length3d()}};
}

QgsProcessingAlgorithm* newBuildOffsetRoute() {
  return new BuildOffsetRoute;
}

}  // namespace ommgps::plugin
