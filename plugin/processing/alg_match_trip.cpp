// libommgps first: Qt's `signals` keyword macro would rewrite a member named so in the
// gnss headers that the trip runner's header brings in.
#include "ommgps/core/input_error.hpp"
#include "ommgps/pipeline/match_report.hpp"
#include "ommgps/pipeline/trip_runner.hpp"

#include "processing/algorithm.hpp"
#include "processing/algorithms.hpp"

#include <qgspoint.h>
#include <qgsprocessingoutputs.h>
#include <qgsprocessingparameters.h>
#include <qgsprocessingutils.h>
#include <qgsrasterlayer.h>

#include <cmath>
#include <optional>

#include "processing/feedback_progress.hpp"
#include "processing/fix_layer.hpp"
#include "processing/output_style.hpp"
#include "processing/raster_layer.hpp"
#include "processing/route_layer.hpp"
#include "processing/run_parameter_inputs.hpp"
#include "processing/table_fields.hpp"
#include "processing/table_sink.hpp"

namespace ommgps::plugin {

namespace {

const char* const kEpochOutputs[][2] = {{"TOTAL_EPOCHS", "Epochs"},
                                        {"GPS_EPOCHS", "Epochs positioned by GPS"},
                                        {"ODOMETER_EPOCHS", "Epochs positioned by the odometer"},
                                        {"NONE_EPOCHS", "Epochs without a position"}};

// Where an optional output was asked for: an optional sink or file left empty is skipped.
bool isRequested(const QVariant& value) {
  QVariant sink = value;
  if (value.canConvert<QgsProcessingOutputLayerDefinition>()) {
    sink = value.value<QgsProcessingOutputLayerDefinition>().sink.staticValue();
  }
  return sink.isValid() && !sink.isNull() && !sink.toString().isEmpty();
}

bool everyEpoch(const engine::EpochSolution&) {
  return true;
}
bool hasRaw(const engine::EpochSolution& e) {
  return e.raw.has_value();
}
std::optional<Vec3> positionPoint(const engine::EpochSolution& e) {  // none: no position
  if (!e.position) return std::nullopt;
  return Vec3(e.position->point.x(), e.position->point.y(), e.height_m.value_or(0.0));
}
std::optional<Vec3> rawPoint(const engine::EpochSolution& e) {
  return Vec3(e.raw->en.x(), e.raw->en.y(), e.raw->h_ellipsoidal);
}

// The tables with a row per epoch, from libommgps's column registries.
struct EpochTableOutput {
  const char* name;  // the sink parameter
  EpochTable table;
  OutputStyle style;
};
// Positions first, then raw fixes (stream() feeds them from the runner's two callbacks).
const EpochTableOutput kEpochTables[] = {
    {"OUTPUT", {io::positionColumns, everyEpoch, positionPoint}, OutputStyle::kPositions},
    {"RAW_FIXES", {io::rawFixColumns, hasRaw, rawPoint}, OutputStyle::kRawFixes},
};

// A trip read from the parameters, ready to run.
struct PreparedTrip {
  io::RunParameters params;
  pipeline::TripRunOptions options;
  QgsCoordinateReferenceSystem crs;
  std::unique_ptr<pipeline::TripSetup> setup;  // not movable
};

// The sinks a run streams into, created before it starts; any not finished (a cancel, an
// error) deletes its file.
struct TripSinks {
  std::vector<EpochTableSink> epochs;  // in the order of kEpochTables
  std::unique_ptr<RowSink> postprocessed;
  std::unique_ptr<RowSink> satellites;  // a table without geometry, where asked for
};

// Processing algorithm "Match trip to route (OMMGPS)": a whole trip through libommgps's
// pipeline::runTrip (the loop of `ommgps match`), from QGIS layers and files to QGIS sinks.
class MatchTrip : public Algorithm {
 public:
  MatchTrip()
      : Algorithm({Group::kPositioning, "matchtrip",
                   QT_TRANSLATE_NOOP("ommgps", "Match trip to route (OMMGPS)"),
                   QT_TRANSLATE_NOOP("ommgps",
                                     "map matching,gps,odometer,calibration,bus,route,rinex,"
                                     "positioning,accuracy,ommgps")}) {}
  QgsProcessingAlgorithm* createInstance() const override { return new MatchTrip; }
  void initAlgorithm(const QVariantMap& configuration) override;

 protected:
  QString helpSummary() const override;
  QVariantMap run(const QVariantMap& parameters, QgsProcessingContext& context,
                  QgsProcessingFeedback* feedback) override;

 private:
  void addInputParameters();
  void addOutputParameters();
  pipeline::TripRunOptions runOptions(const QVariantMap& parameters, QgsProcessingContext& context,
                                      FeedbackProgress& progress) const;
  PreparedTrip prepare(const QVariantMap& parameters, QgsProcessingContext& context,
                       FeedbackProgress& progress) const;
  TripSinks createSinks(const QVariantMap& parameters, QgsProcessingContext& context,
                        const PreparedTrip& trip) const;
  pipeline::TripRunReport stream(PreparedTrip& trip, TripSinks& sinks,
                                 FeedbackProgress& progress) const;
  void addBeacons(const QVariantMap& parameters, QgsProcessingContext& context,
                  const PreparedTrip& trip, const pipeline::TripRunReport& report,
                  const FeedbackProgress& progress, QVariantMap& results) const;
};

}  // namespace

QString MatchTrip::helpSummary() const {
  return QObject::tr(
      "<p>Positions a vehicle on its known route every epoch from GPS and its odometer, and "
      "tells which GPS fixes were accurate: each GPS position (single point positioning from "
      "RINEX, aided by the DTM height, or fixes another receiver computed) is map-matched to "
      "the route and accepted by the paper's five criteria; accepted fixes calibrate the "
      "odometer, which positions the vehicle in between. The tight estimator (ESTIMATOR_"
      "ESTIMATOR tight, the default) uses every satellite's pseudorange and Doppler, or each "
      "fix, on the route with the odometer where there is one, and gives each epoch a 95 % "
      "bound. The same run as <code>ommgps match</code>: the outputs have its columns and the "
      "report is its JSON.</p>"
      "<p>Give either OBSERVATIONS with NAVIGATION, or FIXES with their time field. Every "
      "engine parameter of <code>ommgps params</code> is a parameter here, named by its group "
      "and name joined by an underscore and upper-cased (matching / gate_dist_m is "
      "MATCHING_GATE_DIST_M); the rarely tuned ones are under Advanced.</p>"
      "<p>Positions has one feature per epoch (no geometry where there was no position). The "
      "features are written as the epochs are solved, so a trip of any length runs in flat "
      "memory. Cancel stops the run and deletes what it had written.</p>");
}

void MatchTrip::initAlgorithm(const QVariantMap&) {
  addInputParameters();
  const io::ParameterRegistry registry;
  for (RunParameterInput& input : runParameterInputs(registry)) {
    QgsProcessingParameterDefinition* d = input.definition.release();
    addDocumented(d, d->help(), input.advanced);
  }
  addOutputParameters();
}

void MatchTrip::addInputParameters() {
  addRouteParameters(
      QObject::tr("Line layer of the road centre-line, in a projected CRS in metres; its "
                  "features (or the selected ones) are joined end to end in travel order. The "
                  "outputs are in its CRS."));
  addDtmParameter(
      QObject::tr("Terrain raster (any CRS): heights for the SPP height aid and the 3D "
                  "route chainage (Algorithm 2). Without it neither is used."));
  addDocumented(new QgsProcessingParameterFile(
                    QStringLiteral("OBSERVATIONS"), QObject::tr("RINEX observations"),
                    QgsProcessingParameterFile::File, QString(), QVariant(), true,
                    QObject::tr("RINEX observations (*.obs *.rnx *.crx *.*o *.*d *.gz);;All "
                                "files (*)")),
                QObject::tr("RINEX 2/3 observation file (plain, gzip or Hatanaka). Needs "
                            "NAVIGATION; not with FIXES."));
  addDocumented(new QgsProcessingParameterMultipleLayers(QStringLiteral("NAVIGATION"),
                                                         QObject::tr("RINEX navigation files"),
                                                         QgsProcessing::TypeFile, QVariant(), true),
                QObject::tr("Broadcast ephemerides for OBSERVATIONS; several files are merged."));
  addDocumented(new QgsProcessingParameterFeatureSource(
                    QStringLiteral("FIXES"), QObject::tr("GPS fixes (point layer)"),
                    {QgsProcessing::TypeVectorPoint}, QVariant(), true),
                QObject::tr("Positions another receiver computed, instead of RINEX: one point "
                            "per fix in increasing time (the selected ones only where asked); "
                            "fields nsat (or sat), hdop, pdop are used when present."));
  addDocumented(new QgsProcessingParameterField(QStringLiteral("FIX_TIME_FIELD"),
                                                QObject::tr("Time field of the fixes"),
                                                QStringLiteral("time"), QStringLiteral("FIXES"),
                                                QgsProcessingParameterField::Any, false, true),
                QObject::tr("Date-time field, ISO 8601 text (GPS time when it has no zone), or "
                            "a number of POSIX seconds (UTC, as GTFS-realtime gives them)."));
  addDocumented(new QgsProcessingParameterFile(
                    QStringLiteral("ODOMETER"), QObject::tr("Odometer (CSV)"),
                    QgsProcessingParameterFile::File, QStringLiteral("csv"), QVariant(), true,
                    QObject::tr("CSV files (*.csv);;All files (*)")),
                QObject::tr("Columns time and distance_m (cumulative metres) or count "
                            "(cumulative pulses). The paper's loop needs it; the tight "
                            "estimator runs without one (an AVL feed's fixes)."));
  addDocumented(new QgsProcessingParameterNumber(
                    QStringLiteral("PULSES_PER_METRE"), QObject::tr("Odometer pulses per metre"),
                    QgsProcessingParameterNumber::Double, 0.0, false, 0.0),
                QObject::tr("For a count odometer; 0: from ODOMETER_ODO_M_PER_COUNT."), true);
  addDocumented(
      new QgsProcessingParameterFile(
          QStringLiteral("BEACONS"), QObject::tr("Beacons (CSV)"), QgsProcessingParameterFile::File,
          QStringLiteral("csv"), QVariant(), true, QObject::tr("CSV files (*.csv);;All files (*)")),
      QObject::tr("Columns id, time, x, y (route CRS): accuracy at the beacons "
                  "(Tables 2-3 of the paper)."));
  addDocumented(new QgsProcessingParameterFile(
                    QStringLiteral("TRUTH"), QObject::tr("Truth trajectory (CSV)"),
                    QgsProcessingParameterFile::File, QStringLiteral("csv"), QVariant(), true,
                    QObject::tr("CSV files (*.csv);;All files (*)")),
                QObject::tr("Columns time, x, y[, z] (route CRS): per-epoch errors in the "
                            "report."));
  addDocumented(new QgsProcessingParameterBoolean(QStringLiteral("POSTPROCESS"),
                                                  QObject::tr("Post-process"), true),
                QObject::tr("Also bridge odometer stretches forward and backward between "
                            "accepted GPS epochs."));
}

void MatchTrip::addOutputParameters() {
  addDocumented(new QgsProcessingParameterFeatureSink(QStringLiteral("OUTPUT"),
                                                      QObject::tr("Matched positions"),
                                                      QgsProcessing::TypeVectorPoint),
                QObject::tr("One point per epoch on the route line, with the columns of "
                            "ommgps match's positions layer; styled by source."));
  addDocumented(new QgsProcessingParameterFeatureSink(QStringLiteral("RAW_FIXES"),
                                                      QObject::tr("Raw GPS fixes"),
                                                      QgsProcessing::TypeVectorPoint),
                QObject::tr("One point per GPS position before matching; styled by accepted."));
  addDocumented(new QgsProcessingParameterFeatureSink(
                    QStringLiteral("POSTPROCESSED"), QObject::tr("Post-processed positions"),
                    QgsProcessing::TypeVectorPoint, QVariant(), true, false),
                QObject::tr("The forward-backward positions (with POSTPROCESS)."));
  // Not created unless asked for: a model saved before it existed gets no new layer.
  addDocumented(new QgsProcessingParameterFeatureSink(
                    QStringLiteral("SATELLITES"), QObject::tr("Satellite residuals"),
                    QgsProcessing::TypeVector, QVariant(), true, false),
                QObject::tr("A table without geometry, ommgps match's satellites table: one "
                            "row per satellite and epoch (time, sat, elevation_deg, "
                            "azimuth_deg, residual_m, weight, used). The tight estimator "
                            "fills it; the paper's loop writes no rows."));
  addDocumented(new QgsProcessingParameterFeatureSink(
                    QStringLiteral("BEACONS_OUTPUT"), QObject::tr("Accuracy at the beacons"),
                    QgsProcessing::TypeVectorPoint, QVariant(), true, false),
                QObject::tr("One point per beacon with the OMMGPS and GPS-only errors (with "
                            "BEACONS); graduated by error."));
  addDocumented(new QgsProcessingParameterFileDestination(
                    QStringLiteral("REPORT"), QObject::tr("Report (JSON)"),
                    QObject::tr("JSON files (*.json)"), QVariant(), true, false),
                QObject::tr("The statistics, as ommgps match --report writes them."));
  for (const auto& o : kEpochOutputs)
    addOutput(new QgsProcessingOutputNumber(o[0], QObject::tr(o[1])));
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("MEAN_ERROR"),
                                          QObject::tr("Mean error at the beacons (m)")));
}

pipeline::TripRunOptions MatchTrip::runOptions(const QVariantMap& parameters,
                                               QgsProcessingContext& context,
                                               FeedbackProgress& progress) const {
  pipeline::TripRunOptions o;
  o.streams.observations =
      parameterAsFile(parameters, QStringLiteral("OBSERVATIONS"), context).toStdString();
  std::unique_ptr<QgsProcessingFeatureSource> fixes(
      parameterAsSource(parameters, QStringLiteral("FIXES"), context));
  if (o.streams.observations.empty() == !fixes) {
    throw InputError("parameters OBSERVATIONS and FIXES",
                     "give exactly one: RINEX observations (with NAVIGATION) or a layer of GPS "
                     "fixes");
  }
  if (fixes) {
    const QString time_field =
        parameterAsString(parameters, QStringLiteral("FIX_TIME_FIELD"), context);
    const QString copy = QgsProcessingUtils::generateTempFilename(QStringLiteral("fixes.gpkg"));
    writeFixesForReader(*fixes, time_field.isEmpty() ? QStringLiteral("time") : time_field, copy,
                        context, progress);
    o.streams.fixes = copy.toStdString();
    o.streams.fix_time_field = time_field.isEmpty() ? "time" : time_field.toStdString();
  }
  o.streams.odometer =  // optional: runTrip refuses the paper's loop without one
      parameterAsFile(parameters, QStringLiteral("ODOMETER"), context).toStdString();
  o.streams.pulses_per_metre =
      parameterAsDouble(parameters, QStringLiteral("PULSES_PER_METRE"), context);
  o.beacons = parameterAsFile(parameters, QStringLiteral("BEACONS"), context).toStdString();
  o.truth = parameterAsFile(parameters, QStringLiteral("TRUTH"), context).toStdString();
  o.postprocess = parameterAsBool(parameters, QStringLiteral("POSTPROCESS"), context);
  return o;
}

PreparedTrip MatchTrip::prepare(const QVariantMap& parameters, QgsProcessingContext& context,
                                FeedbackProgress& progress) const {
  const io::ParameterRegistry registry;
  PreparedTrip trip{runParametersFrom(registry, parameters, *this, context),
                    runOptions(parameters, context, progress),
                    {},
                    nullptr};
  const std::unique_ptr<QgsProcessingFeatureSource> route_source =
      requiredSource(parameters, QStringLiteral("INPUT"), context);
  trip.crs = route_source->sourceCrs();
  io::RouteLine route = readRouteLine(
      *route_source, parameterAsBool(parameters, QStringLiteral("REVERSE"), context), progress);
  pipeline::TripSetupOptions setup_options;
  if (const QgsRasterLayer* dtm =
          parameterAsRasterLayer(parameters, QStringLiteral("DTM"), context)) {
    setup_options.dtm = gdalSource(*dtm);
  }
  for (const QString& nav :
       parameterAsFileList(parameters, QStringLiteral("NAVIGATION"), context)) {
    if (!nav.isEmpty()) setup_options.navigation.push_back(nav.toStdString());
  }
  progress.throwIfCanceled();
  trip.setup = std::make_unique<pipeline::TripSetup>(std::move(route), setup_options,
                                                     trip.params.engine.route);
  for (const std::string& note : trip.setup->notes()) progress.info(QString::fromStdString(note));
  return trip;
}

TripSinks MatchTrip::createSinks(const QVariantMap& parameters, QgsProcessingContext& context,
                                 const PreparedTrip& trip) const {
  const auto sink = [&](const QString& name, const std::vector<io::FieldDef>& fields,
                        io::GeometryType geometry = io::GeometryType::kPoint25D) {
    const QgsWkbTypes::Type type =
        geometry == io::GeometryType::kNone ? QgsWkbTypes::NoGeometry : QgsWkbTypes::PointZ;
    return rowSink(createSink(parameters, name, context, qgsFields(fields), type, trip.crs), fields,
                   trip.crs, geometry);
  };
  TripSinks sinks;
  sinks.epochs.reserve(std::size(kEpochTables));
  for (const EpochTableOutput& o : kEpochTables) {
    sinks.epochs.emplace_back(o.table,
                              sink(QString::fromLatin1(o.name), io::fieldsOf(o.table.columns())));
  }
  if (trip.options.postprocess && isRequested(parameters.value(QStringLiteral("POSTPROCESSED")))) {
    sinks.postprocessed = sink(QStringLiteral("POSTPROCESSED"), io::postprocessedFields());
  }
  if (isRequested(parameters.value(QStringLiteral("SATELLITES")))) {
    sinks.satellites =
        sink(QStringLiteral("SATELLITES"), io::satelliteFields(), io::GeometryType::kNone);
  }
  return sinks;
}

// Each epoch goes to the sinks as it is solved; a cancel is seen within one epoch.
pipeline::TripRunReport MatchTrip::stream(PreparedTrip& trip, TripSinks& sinks,
                                          FeedbackProgress& progress) const {
  pipeline::TripRunOptions& options = trip.options;
  if (sinks.postprocessed) {
    options.on_postprocessed = [&](const engine::SmoothedEpoch& s, std::optional<double> z) {
      const Vec2& p = s.position.point;
      sinks.postprocessed->add(io::postprocessedRow(s, z), Vec3(p.x(), p.y(), z.value_or(0.0)));
    };
  }
  options.on_fraction = [&](double done) { progress.fraction(done); };
  // A raw fix is final once the smoother has placed its epoch (its estimated_error_m).
  EpochTableSink& positions = sinks.epochs[0];
  EpochTableSink& raw_fixes = sinks.epochs[1];
  options.on_raw_fix = [&](const engine::EpochSolution& e) { raw_fixes.add(e); };
  const auto on_epoch = [&](long, const engine::EpochSolution& e) {
    if (progress.canceled()) return false;
    positions.add(e);
    if (sinks.satellites) {
      for (const auto& s : e.satellites)
        sinks.satellites->add(io::satelliteRow(e.time, s), std::nullopt);
    }
    return true;
  };
  std::optional<pipeline::TripRunReport> report =
      pipeline::runTrip(*trip.setup, options, trip.params, on_epoch);
  if (!report) {
    progress.info(QObject::tr("canceled by the user: nothing written"));
    throw QgsProcessingException(QObject::tr("canceled by the user: nothing written"));
  }
  if (!report->defects.empty()) {
    progress.warn(
        QObject::tr("skipped: %1").arg(QString::fromStdString(report->defects.summary())));
  }
  return std::move(*report);
}

void MatchTrip::addBeacons(const QVariantMap& parameters, QgsProcessingContext& context,
                           const PreparedTrip& trip, const pipeline::TripRunReport& report,
                           const FeedbackProgress& progress, QVariantMap& results) const {
  const auto& beacons = report.ommgps.beacons;
  if (!beacons || !isRequested(parameters.value(QStringLiteral("BEACONS_OUTPUT")))) return;
  const std::unique_ptr<RowSink> table =
      rowSink(createSink(parameters, QStringLiteral("BEACONS_OUTPUT"), context,
                         qgsFields(io::beaconFields()), QgsWkbTypes::Point, trip.crs),
              io::beaconFields(), trip.crs, io::GeometryType::kPoint);
  for (size_t i = 0; i < beacons->beacons.size() && i < report.beacons.size(); ++i) {
    const Vec2& b = report.beacons[i].truth;
    table->add(io::beaconRow(beacons->beacons[i], report.beacons[i]), Vec3(b.x(), b.y(), 0.0));
  }
  const QString destination = table->finish();
  styleOutput(destination, OutputStyle::kBeaconErrors, context, progress);
  results.insert(QStringLiteral("BEACONS_OUTPUT"), destination);
}

QVariantMap MatchTrip::run(const QVariantMap& parameters, QgsProcessingContext& context,
                           QgsProcessingFeedback* feedback) {
  FeedbackProgress progress(feedback);
  PreparedTrip trip = prepare(parameters, context, progress);
  TripSinks sinks = createSinks(parameters, context, trip);
  const pipeline::TripRunReport report = stream(trip, sinks, progress);

  QVariantMap results;
  for (size_t i = 0; i < std::size(kEpochTables); ++i) {
    const QString destination = sinks.epochs[i].finish();
    styleOutput(destination, kEpochTables[i].style, context, progress);
    results.insert(QString::fromLatin1(kEpochTables[i].name), destination);
  }
  if (sinks.postprocessed)
    results.insert(QStringLiteral("POSTPROCESSED"), sinks.postprocessed->finish());
  if (sinks.satellites) results.insert(QStringLiteral("SATELLITES"), sinks.satellites->finish());
  addBeacons(parameters, context, trip, report, progress, results);
  if (isRequested(parameters.value(QStringLiteral("REPORT")))) {
    const QString path = parameterAsFileOutput(parameters, QStringLiteral("REPORT"), context);
    pipeline::writeReportJson(path.toStdString(), report, trip.params);
    results.insert(QStringLiteral("REPORT"), path);
  }
  const pipeline::EpochCounts& c = report.epochs;
  const long counts[] = {c.total, c.gps, c.odometer, c.none};
  for (size_t i = 0; i < std::size(counts); ++i) {
    results.insert(kEpochOutputs[i][0], static_cast<qlonglong>(counts[i]));
  }
  const auto& beacons = report.ommgps.beacons;
  const double mean = beacons ? beacons->ommgps.mean : std::nan("");
  results.insert(QStringLiteral("MEAN_ERROR"), std::isfinite(mean) ? QVariant(mean) : QVariant());
  return results;
}

QgsProcessingAlgorithm* newMatchTrip() {
  return new MatchTrip;
}

}  // namespace ommgps::plugin
