#include <qgslinestring.h>
#include <qgsprocessingoutputs.h>
#include <qgsprocessingparameters.h>

#include "ommgps/geo/polyline.hpp"
#include "ommgps/io/route_source.hpp"
#include "processing/algorithm.hpp"
#include "processing/algorithms.hpp"
#include "processing/feedback_progress.hpp"
#include "processing/output_sink.hpp"
#include "processing/output_style.hpp"

namespace ommgps::plugin {

namespace {

QgsFields lineFields() {
  QgsFields fields;
  fields.append(QgsField(QStringLiteral("shape_id"), QVariant::String));
  fields.append(QgsField(QStringLiteral("vertices"), QVariant::Int));
  fields.append(QgsField(QStringLiteral("length_m"), QVariant::Double));
  return fields;
}

// The CRS as libommgps's route reader takes it: "" (the UTM zone of the shape) when none is
// given, else its authority id or, without one, its WKT.
std::string requestedCrs(const QgsCoordinateReferenceSystem& crs) {
  if (!crs.isValid()) return "";
  const QString id = crs.authid();
  return (id.isEmpty() ? crs.toWkt(QgsCoordinateReferenceSystem::WKT2_2019) : id).toStdString();
}

// Processing algorithm "Route line from GTFS shape": the line of one shape_id of a GTFS
// feed (shapes.txt, WGS84) in a projected CRS, as the route of the trip algorithms. The
// feed is read by libommgps (io/gtfs_shapes.hpp), as `ommgps route --shape-id` reads it.
class RouteFromGtfs : public Algorithm {
 public:
  RouteFromGtfs()
      : Algorithm({Group::kRoute, "routefromgtfs",
                   QT_TRANSLATE_NOOP("ommgps", "Route line from GTFS shape"),
                   QT_TRANSLATE_NOOP("ommgps", "gtfs,shape,shapes.txt,transit,bus,avl,route")}) {}
  QgsProcessingAlgorithm* createInstance() const override { return new RouteFromGtfs; }
  void initAlgorithm(const QVariantMap& configuration) override;

 protected:
  QString helpSummary() const override;
  QVariantMap run(const QVariantMap& parameters, QgsProcessingContext& context,
                  QgsProcessingFeedback* feedback) override;
};

}  // namespace

QString RouteFromGtfs::helpSummary() const {
  return QObject::tr(
      "<p>Makes the route centre-line of a transit trip from its agency's GTFS feed: the "
      "points of one <i>shape_id</i> of <i>shapes.txt</i>, in the order of "
      "<i>shape_pt_sequence</i>, as one line in a projected CRS (by default the UTM zone of "
      "the shape). It is the route layer of <i>Build offset route</i> and <i>Match trip</i>, "
      "which then positions the trip's AVL pings (a fixes layer) without an odometer.</p>");
}

void RouteFromGtfs::initAlgorithm(const QVariantMap&) {
  addDocumented(
      new QgsProcessingParameterFile(QStringLiteral("FEED"), QObject::tr("GTFS feed"),
                                     QgsProcessingParameterFile::File, QString(), QVariant(), false,
                                     QObject::tr("GTFS feed (*.zip shapes.txt)")),
      QObject::tr("The feed's .zip, or the shapes.txt of an unzipped feed."));
  addDocumented(new QgsProcessingParameterString(QStringLiteral("SHAPE_ID"),
                                                 QObject::tr("Shape id"), QVariant(), false, true),
                QObject::tr("The shape_id of the trip's line (trips.txt gives each trip's); may "
                            "stay empty where the feed has only one shape."));
  addDocumented(
      new QgsProcessingParameterBoolean(QStringLiteral("REVERSE"),
                                        QObject::tr("Travel against the shape's direction"), false),
      QObject::tr("Reverses the line, for a vehicle that drives the shape backwards."), true);
  addDocumented(new QgsProcessingParameterCrs(QStringLiteral("TARGET_CRS"),
                                              QObject::tr("Projected CRS"), QVariant(), true),
                QObject::tr("The CRS of the line, projected in metres; empty: the UTM zone of "
                            "the shape's centroid."));
  addDocumented(
      new QgsProcessingParameterFeatureSink(QStringLiteral("OUTPUT"), QObject::tr("Route line"),
                                            QgsProcessing::TypeVectorLine),
      QObject::tr("One line in travel order: shape_id, vertices and length_m "
                  "(2D, in the CRS's metres)."));
  addOutput(
      new QgsProcessingOutputNumber(QStringLiteral("LENGTH"), QObject::tr("Line length (m)")));
}

QVariantMap RouteFromGtfs::run(const QVariantMap& parameters, QgsProcessingContext& context,
                               QgsProcessingFeedback* feedback) {
  FeedbackProgress progress(feedback);
  io::RouteSourceOptions options;
  options.shape_id =
      parameterAsString(parameters, QStringLiteral("SHAPE_ID"), context).trimmed().toStdString();
  options.reverse = parameterAsBool(parameters, QStringLiteral("REVERSE"), context);
  options.crs = requestedCrs(parameterAsCrs(parameters, QStringLiteral("TARGET_CRS"), context));
  const std::string feed =
      parameterAsFile(parameters, QStringLiteral("FEED"), context).toStdString();
  const io::RouteLine line = io::readRouteLine(feed, options);
  progress.info(QString::fromStdString(line.description));
  for (const std::string& note : line.notes) progress.info(QString::fromStdString(note));

  OutputSink sink = createSink(
      parameters, QStringLiteral("OUTPUT"), context, lineFields(), QgsWkbTypes::LineString,
      QgsCoordinateReferenceSystem::fromWkt(QString::fromStdString(line.crs)));
  QVector<double> x, y;
  for (const Vec2& v : line.vertices) {
    x << v.x();
    y << v.y();
  }
  const double length = geo::length2d(line.vertices);
  QgsFeature f(sink.fields());
  f.setGeometry(QgsGeometry(new QgsLineString(x, y)));
  QgsAttributes values;
  values << QString::fromStdString(line.shape_id) << int(line.vertices.size()) << length;
  f.setAttributes(values);
  sink.add(f);
  const QString destination = sink.finish();
  styleOutput(destination, OutputStyle::kOffsetRoute, context, progress);
  return {{QStringLiteral("OUTPUT"), destination}, {QStringLiteral("LENGTH"), length}};
}

QgsProcessingAlgorithm* newRouteFromGtfs() {
  return new RouteFromGtfs;
}

}  // namespace ommgps::plugin
