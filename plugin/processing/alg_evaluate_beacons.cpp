// libommgps first: Qt's `signals` keyword macro would rewrite a gnss member of that name.
#include "ommgps/core/input_error.hpp"
#include "ommgps/evaluation/beacon_evaluation.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"
#include "ommgps/io/match_output.hpp"
#include "ommgps/io/run_parameters.hpp"

#include "processing/algorithm.hpp"
#include "processing/algorithms.hpp"

#include <qgsprocessingoutputs.h>
#include <qgsprocessingparameters.h>

#include <QFile>
#include <algorithm>
#include <iterator>
#include <string>

#include "processing/beacon_html_report.hpp"
#include "processing/beacon_layers.hpp"
#include "processing/beacon_location.hpp"
#include "processing/beacon_statistics_table.hpp"
#include "processing/feedback_progress.hpp"
#include "processing/output_style.hpp"
#include "processing/route_layer.hpp"
#include "processing/run_parameter_inputs.hpp"
#include "processing/table_fields.hpp"

namespace ommgps::plugin {

namespace {

// The run parameters this algorithm reads: the evaluation's, and those that build R and
// locate the beacons on it (named as in Match trip, so that the two can be given the same).
bool readsParameter(const io::ParameterInfo& p) {
  static const char* const kRoute[] = {"offset_m", "miter_limit", "chainage_window_back_m",
                                       "chainage_window_ahead_m", "beacon_max_offset_m"};
  return p.group == "eval" || (p.group == "route" && std::find(std::begin(kRoute), std::end(kRoute),
                                                               p.name) != std::end(kRoute));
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
  return readDetections(
      *layer, parameterAsString(parameters, QStringLiteral("BEACON_ID_FIELD"), context),
      parameterAsString(parameters, QStringLiteral("BEACON_TIME_FIELD"), context));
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

  const std::vector<QgsAttributes> rows = statisticsRows(report);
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
                      {QStringLiteral("MEAN_ERROR"), finiteOrNull(report.ommgps.mean)},
                      {QStringLiteral("GPS_ONLY_MEAN_ERROR"), finiteOrNull(report.gps_only.mean)}};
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
