// libommgps first: Qt's `signals` keyword macro would rewrite a gnss member of that name.
#include "ommgps/core/input_error.hpp"
#include "ommgps/evaluation/beacon_evaluation.hpp"
#include "ommgps/evaluation/track_geometry.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"
#include "ommgps/io/beacon_locator.hpp"
#include "ommgps/io/match_output.hpp"
#include "ommgps/io/run_parameters.hpp"
#include "ommgps/pipeline/trip_setup.hpp"

#include "processing/algorithm.hpp"
#include "processing/algorithms.hpp"

#include <qgsfeatureiterator.h>
#include <qgsprocessingoutputs.h>
#include <qgsprocessingparameters.h>

#include <QDateTime>
#include <QFile>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "processing/feedback_progress.hpp"
#include "processing/output_style.hpp"
#include "processing/route_layer.hpp"
#include "processing/run_parameter_inputs.hpp"
#include "processing/table_fields.hpp"

namespace ommgps::plugin {

namespace {

std::string layerName(const QgsFeatureSource& source) {
  return QStringLiteral("layer '%1'").arg(source.sourceName()).toStdString();
}

int requiredField(const QgsFeatureSource& source, const QString& name) {
  const int i = source.fields().lookupField(name);
  if (i < 0) {
    throw InputError(layerName(source), "has no field '" + name.toStdString() +
                                            "': expected the positions of 'Match trip to route'");
  }
  return i;
}

// A time attribute: ISO text (GPS time without a zone) or a date-time.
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

bool located(const QgsFeature& f) {
  return f.hasGeometry() && !f.geometry().isEmpty();
}

template <class Record>
void sortByTime(std::vector<Record>& records) {
  std::stable_sort(records.begin(), records.end(),
                   [](const Record& a, const Record& b) { return a.t < b.t; });
}

// The OMMGPS track: the positioned epochs of a positions layer (time, chainage, source).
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

// The route line as the track draws it: its positions, in time order, without repeats
// (a stopped bus), with their chainage along R.
struct TrackLine {
  std::unique_ptr<geo::Route> line;
  std::vector<double> chainage;     // R's chainage at each vertex
  std::vector<std::size_t> vertex;  // the line's vertex of each track epoch
};

TrackLine trackLine(const std::vector<evaluation::TrackEpoch>& track) {
  TrackLine t;
  geo::Polyline points;
  for (const auto& e : track) {
    if (points.empty() || (e.en - points.back()).norm() > 1e-6) {
      points.push_back(e.en);
      t.chainage.push_back(e.chainage_m);
    }
    t.vertex.push_back(points.size() - 1);
  }
  if (points.size() < 2) throw InputError("positions", "the vehicle never moved");
  t.line = std::make_unique<geo::Route>(points);
  return t;
}

// The beacon detections and what names them in error messages (the CSV, the layer).
struct Detections {
  std::vector<io::BeaconDetection> beacons;
  std::string source;
};

// The beacons on R as Match trip builds it from the same route line (pipeline::TripSetup; without
// the DTM, whose heights change neither the foot points nor the 2D chainage), located as
// runTrip locates them.
std::vector<evaluation::Beacon> onRoute(Detections d, io::RouteLine route,
                                        const std::vector<evaluation::TrackEpoch>& track,
                                        const geo::RouteParameters& rp) {
  const pipeline::TripSetup setup(std::move(route), pipeline::TripSetupOptions{}, rp);
  io::BeaconLocator locator(std::move(d.beacons), d.source);
  for (const auto& e : track) locator.add(e);
  return locator.locate(setup.route(), rp);
}

// Without the route, the track line stands for R: the detections within the track's time
// span are located on it as on R, each with R's chainage interpolated between the track
// line's vertices around its foot point (a chord at a bend). A detection outside the span has
// no OMMGPS estimate; its own point is the truth of its GPS-only error.
std::vector<evaluation::Beacon> onTrackLine(const Detections& d,
                                            const std::vector<evaluation::TrackEpoch>& track,
                                            const geo::RouteParameters& rp) {
  const TrackLine line = trackLine(track);
  const auto within = [&](const io::BeaconDetection& b) {
    return !(b.time < track.front().t) && !(track.back().t < b.time);
  };
  std::vector<io::BeaconDetection> inside;
  std::copy_if(d.beacons.begin(), d.beacons.end(), std::back_inserter(inside), within);
  io::BeaconLocator locator(std::move(inside), d.source);
  for (std::size_t i = 0; i < track.size(); ++i) {
    evaluation::TrackEpoch e = track[i];
    e.chainage_m = line.line->chainage2d(line.vertex[i]);  // along the track line
    locator.add(e);
  }
  const std::vector<evaluation::Beacon> located = locator.locate(*line.line, rp);
  std::vector<evaluation::Beacon> out;
  auto next = located.begin();
  for (const auto& b : d.beacons) {
    if (!within(b)) {
      out.push_back({b.id, b.time, b.position, std::nan(""), std::nullopt});
      continue;
    }
    evaluation::Beacon on_line = *next++;
    const geo::RoutePosition at = line.line->atChainage2d(on_line.chainage_m);
    on_line.chainage_m =
        evaluation::lerp(line.chainage[at.segment], line.chainage[at.segment + 1], at.u);
    out.push_back(std::move(on_line));
  }
  return out;
}

// The run parameters this algorithm reads: the evaluation's, and those that build R and
// locate the beacons on it (named as in Match trip, so that the two can be given the same).
bool readsParameter(const io::ParameterInfo& p) {
  static const char* const kRoute[] = {"offset_m", "miter_limit", "chainage_window_back_m",
                                       "chainage_window_ahead_m", "beacon_max_offset_m"};
  return p.group == "eval" || (p.group == "route" && std::find(std::begin(kRoute), std::end(kRoute),
                                                               p.name) != std::end(kRoute));
}

const char* const kStatisticsColumns[] = {"set", "n", "mean", "sd", "range", "min", "max"};

QgsFields statisticsFields() {
  QgsFields f;
  f.append(QgsField(kStatisticsColumns[0], QVariant::String));
  f.append(QgsField(kStatisticsColumns[1], QVariant::LongLong));
  for (int i = 2; i < 7; ++i) f.append(QgsField(kStatisticsColumns[i], QVariant::Double));
  return f;
}

QVariant number(double v) {
  return std::isfinite(v) ? QVariant(v) : QVariant();
}

QgsAttributes statisticsRow(const char* set, const evaluation::ErrorStatistics& s) {
  QgsAttributes row;
  row << QString::fromLatin1(set) << static_cast<qlonglong>(s.n) << number(s.mean) << number(s.sd)
      << number(s.range) << number(s.min) << number(s.max);
  return row;
}

QString htmlReport(const std::vector<QgsAttributes>& rows, const evaluation::BeaconReport& r) {
  QString html = QStringLiteral(
      "<html><head><meta charset=\"utf-8\"><title>OMMGPS accuracy at the beacons</title></head>"
      "<body><h1>Accuracy at the beacons</h1><table border=\"1\"><tr>");
  for (const char* c : kStatisticsColumns) html += QStringLiteral("<th>%1</th>").arg(c);
  html += QStringLiteral("</tr>");
  for (const QgsAttributes& row : rows) {
    html += QStringLiteral("<tr>");
    for (const QVariant& v : row) {
      html += QStringLiteral("<td>%1</td>")
                  .arg(v.type() == QVariant::Double ? QString::number(v.toDouble(), 'f', 2)
                                                    : v.toString());
    }
    html += QStringLiteral("</tr>");
  }
  return html + QObject::tr(
                    "</table><p>Errors in metres (2D). %1 beacons; no estimate at %2, no "
                    "GPS at %3; cut-off: %4.</p></body></html>")
                    .arg(r.beacons.size())
                    .arg(r.no_estimate)
                    .arg(r.no_gps)
                    .arg(QString::fromStdString(r.ommgps_cutoff.rule_text));
}

// Processing algorithm "Evaluate accuracy at beacons": libommgps's beacon evaluation (paper
// section 4, Tables 2-3) on a positions layer, such as the output of "Match trip to route".
class EvaluateBeacons : public Algorithm {
 public:
  EvaluateBeacons()
      : Algorithm({Group::kEvaluation, "evaluatebeacons",
                   QT_TRANSLATE_NOOP("ommgps", "Evaluate accuracy at beacons"),
                   QT_TRANSLATE_NOOP("ommgps",
                                     "accuracy,beacons,error,statistics,evaluation,gps,"
                                     "odometer,ommgps")}) {}
  QgsProcessingAlgorithm* createInstance() const override { return new EvaluateBeacons; }
  void initAlgorithm(const QVariantMap& configuration) override;

 protected:
  QString helpSummary() const override;
  QVariantMap run(const QVariantMap& parameters, QgsProcessingContext& context,
                  QgsProcessingFeedback* feedback) override;

 private:
  Detections detections(const QVariantMap& parameters, QgsProcessingContext& context) const;
  std::vector<evaluation::Beacon> locatedBeacons(const QVariantMap& parameters,
                                                 QgsProcessingContext& context,
                                                 const QgsFeatureSource& positions,
                                                 const std::vector<evaluation::TrackEpoch>& track,
                                                 const geo::RouteParameters& rp,
                                                 FeedbackProgress& progress) const;
};

}  // namespace

QString EvaluateBeacons::helpSummary() const {
  return QObject::tr(
      "<p>The accuracy of matched positions at beacons, as in section 4 and Tables 2-3 of the "
      "paper: the position at each detection time, interpolated between the epochs around it, "
      "against the beacon's normal intersect with the route line; the same for the raw GPS "
      "fixes (\"GPS only\"); and the statistics of the errors, all of them and after the "
      "cut-off rule.</p><p>Give INPUT, the route Match trip was given (with the same REVERSE "
      "and ROUTE_ parameters), and the beacons are located on its offset line as Match trip "
      "locates them: the errors are then those of its own beacon evaluation. Without INPUT "
      "the route line is the track of the positions themselves (they lie on it): exact on "
      "straight stretches, the chord at a bend between two epochs (up to a few decimetres "
      "off the route line at 1 s epochs); a beacon detected before the first or after the "
      "last position then has no estimate, and its GPS-only error is measured to the "
      "beacon's own point. Evaluation parameters are named as in Match trip "
      "(EVAL_CUTOFF_RULE ...).</p>");
}

void EvaluateBeacons::initAlgorithm(const QVariantMap&) {
  addRouteParameters(
      QObject::tr("Optional: the route line layer Match trip was given (same CRS as the "
                  "positions), with the same REVERSE and ROUTE_ parameters; the beacons are "
                  "then located on its offset line exactly as Match trip locates them. "
                  "Without it, on the track of the positions."),
      true);
  addDocumented(new QgsProcessingParameterFeatureSource(QStringLiteral("POSITIONS"),
                                                        QObject::tr("Matched positions"),
                                                        {QgsProcessing::TypeVectorPoint}),
                QObject::tr("Points with fields time, chainage and source (gps / odometer), "
                            "e.g. the positions of 'Match trip to route'; in a metric CRS."));
  addDocumented(new QgsProcessingParameterFeatureSource(
                    QStringLiteral("RAW_FIXES"), QObject::tr("Raw GPS fixes"),
                    {QgsProcessing::TypeVectorPoint}, QVariant(), true),
                QObject::tr("Points with a time field: the GPS-only baseline at the beacons."));
  addDocumented(
      new QgsProcessingParameterFile(
          QStringLiteral("BEACONS"), QObject::tr("Beacons (CSV)"), QgsProcessingParameterFile::File,
          QStringLiteral("csv"), QVariant(), true, QObject::tr("CSV files (*.csv);;All files (*)")),
      QObject::tr("Columns id, time, x, y (the positions' CRS); or BEACON_LAYER."));
  addDocumented(new QgsProcessingParameterFeatureSource(
                    QStringLiteral("BEACON_LAYER"), QObject::tr("Beacons (point layer)"),
                    {QgsProcessing::TypeVectorPoint}, QVariant(), true),
                QObject::tr("Beacon points with an id and a detection time; or BEACONS."));
  addDocumented(
      new QgsProcessingParameterField(
          QStringLiteral("BEACON_ID_FIELD"), QObject::tr("Beacon id field"), QStringLiteral("id"),
          QStringLiteral("BEACON_LAYER"), QgsProcessingParameterField::Any, false, true),
      QObject::tr("Field of BEACON_LAYER naming each beacon."));
  addDocumented(new QgsProcessingParameterField(
                    QStringLiteral("BEACON_TIME_FIELD"), QObject::tr("Beacon time field"),
                    QStringLiteral("time"), QStringLiteral("BEACON_LAYER"),
                    QgsProcessingParameterField::Any, false, true),
                QObject::tr("Detection time: date-time, or ISO 8601 text (GPS time)."));
  const io::ParameterRegistry registry;
  for (RunParameterInput& input : runParameterInputs(registry, readsParameter)) {
    QgsProcessingParameterDefinition* d = input.definition.release();
    addDocumented(d, d->help(), input.advanced);
  }
  addDocumented(new QgsProcessingParameterFeatureSink(QStringLiteral("OUTPUT"),
                                                      QObject::tr("Accuracy at the beacons"),
                                                      QgsProcessing::TypeVectorPoint),
                QObject::tr("One point per beacon, the columns of ommgps match's beacons "
                            "layer; graduated by error."));
  addDocumented(
      new QgsProcessingParameterFeatureSink(QStringLiteral("STATISTICS"), QObject::tr("Statistics"),
                                            QgsProcessing::TypeVector),
      QObject::tr("Rows ommgps, ommgps_95 and gps_only with n, mean, sd, range, min, "
                  "max (m): Tables 2-3 of the paper."));
  addDocumented(new QgsProcessingParameterFileDestination(
                    QStringLiteral("OUTPUT_HTML"), QObject::tr("HTML report"),
                    QObject::tr("HTML files (*.html)"), QVariant(), true),
                QObject::tr("The statistics table as HTML."));
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("MEAN_ERROR"),
                                          QObject::tr("OMMGPS mean error (m)")));
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("GPS_ONLY_MEAN_ERROR"),
                                          QObject::tr("GPS-only mean error (m)")));
}

Detections EvaluateBeacons::detections(const QVariantMap& parameters,
                                       QgsProcessingContext& context) const {
  const QString csv = parameterAsFile(parameters, QStringLiteral("BEACONS"), context);
  std::unique_ptr<QgsProcessingFeatureSource> layer(
      parameterAsSource(parameters, QStringLiteral("BEACON_LAYER"), context));
  if (csv.isEmpty() == !layer) {
    throw InputError("parameters BEACONS and BEACON_LAYER",
                     "give exactly one: a beacons CSV or a beacon point layer");
  }
  if (!csv.isEmpty()) return {io::readBeaconCsv(csv.toStdString()), csv.toStdString()};
  const int id = layer->fields().lookupField(
      parameterAsString(parameters, QStringLiteral("BEACON_ID_FIELD"), context));
  const int time = layer->fields().lookupField(
      parameterAsString(parameters, QStringLiteral("BEACON_TIME_FIELD"), context));
  if (id < 0 || time < 0) {
    throw InputError(layerName(*layer),
                     "has no such id or time field (BEACON_ID_FIELD, "
                     "BEACON_TIME_FIELD)");
  }
  Detections out{{}, layerName(*layer)};
  QgsFeatureIterator it = layer->getFeatures();
  for (QgsFeature f; it.nextFeature(f);) {
    out.beacons.push_back({f.attribute(id).toString().toStdString(),
                           timeOf(f.attribute(time), featureName(*layer, f)), pointOf(*layer, f),
                           static_cast<long>(f.id())});
  }
  return out;
}

std::vector<evaluation::Beacon> EvaluateBeacons::locatedBeacons(
    const QVariantMap& parameters, QgsProcessingContext& context, const QgsFeatureSource& positions,
    const std::vector<evaluation::TrackEpoch>& track, const geo::RouteParameters& rp,
    FeedbackProgress& progress) const {
  Detections d = detections(parameters, context);
  std::unique_ptr<QgsProcessingFeatureSource> route(
      parameterAsSource(parameters, QStringLiteral("INPUT"), context));
  if (!route) return onTrackLine(d, track, rp);
  if (route->sourceCrs() != positions.sourceCrs()) {
    throw InputError(layerName(*route),
                     QStringLiteral("is in %1 but the positions are in %2: "
                                    "give the route Match trip was given")
                         .arg(route->sourceCrs().authid(), positions.sourceCrs().authid())
                         .toStdString());
  }
  const bool reverse = parameterAsBool(parameters, QStringLiteral("REVERSE"), context);
  return onRoute(std::move(d), readRouteLine(*route, reverse, progress), track, rp);
}

QVariantMap EvaluateBeacons::run(const QVariantMap& parameters, QgsProcessingContext& context,
                                 QgsProcessingFeedback* feedback) {
  FeedbackProgress progress(feedback);
  const io::ParameterRegistry registry;
  const io::RunParameters params = runParametersFrom(registry, parameters, *this, context);
  const auto positions = requiredSource(parameters, QStringLiteral("POSITIONS"), context);
  const std::vector<evaluation::TrackEpoch> track = readTrack(*positions);
  std::vector<evaluation::RawFix> raw;
  if (std::unique_ptr<QgsProcessingFeatureSource> fixes{
          parameterAsSource(parameters, QStringLiteral("RAW_FIXES"), context)}) {
    raw = readRaw(*fixes);
  }
  progress.throwIfCanceled();
  const std::vector<evaluation::Beacon> beacons =
      locatedBeacons(parameters, context, *positions, track, params.engine.route, progress);
  const evaluation::BeaconReport report =
      evaluation::evaluateBeacons(track, raw, beacons, params.evaluation);

  OutputSink out =
      createSink(parameters, QStringLiteral("OUTPUT"), context, qgsFields(io::beaconFields()),
                 QgsWkbTypes::Point, positions->sourceCrs());
  for (size_t i = 0; i < report.beacons.size(); ++i) {
    QgsFeature f =
        tableFeature(out.fields(), io::beaconRow(report.beacons[i], beacons[i]),
                     QgsGeometry::fromPointXY({beacons[i].truth.x(), beacons[i].truth.y()}));
    out.add(f);
  }
  const QString destination = out.finish();
  styleOutput(destination, OutputStyle::kBeaconErrors, context, progress);

  const std::vector<QgsAttributes> rows = {statisticsRow("ommgps", report.ommgps),
                                           statisticsRow("ommgps_95", report.ommgps_cutoff.kept),
                                           statisticsRow("gps_only", report.gps_only)};
  OutputSink table =
      createSink(parameters, QStringLiteral("STATISTICS"), context, statisticsFields(),
                 QgsWkbTypes::NoGeometry, QgsCoordinateReferenceSystem());
  for (const QgsAttributes& row : rows) {
    QgsFeature f(table.fields());
    f.setAttributes(row);
    table.add(f);
  }
  QVariantMap results{{QStringLiteral("OUTPUT"), destination},
                      {QStringLiteral("STATISTICS"), table.finish()},
                      {QStringLiteral("MEAN_ERROR"), number(report.ommgps.mean)},
                      {QStringLiteral("GPS_ONLY_MEAN_ERROR"), number(report.gps_only.mean)}};
  const QString html = parameterAsFileOutput(parameters, QStringLiteral("OUTPUT_HTML"), context);
  if (!html.isEmpty()) {
    QFile file(html);
    if (!file.open(QIODevice::WriteOnly) || file.write(htmlReport(rows, report).toUtf8()) < 0) {
      throw InputError(html.toStdString(), "cannot write the HTML report");
    }
    results.insert(QStringLiteral("OUTPUT_HTML"), html);
  }
  return results;
}

QgsProcessingAlgorithm* newEvaluateBeacons() {
  return new EvaluateBeacons;
}

}  // namespace ommgps::plugin
