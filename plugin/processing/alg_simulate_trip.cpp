// libommgps first: Qt's `signals` keyword macro would rewrite a member named so in the
// gnss headers that the simulator's header brings in.
#include "ommgps/core/input_error.hpp"
#include "ommgps/simulation/trip_simulator.hpp"

#include "processing/algorithm.hpp"
#include "processing/algorithms.hpp"

#include <qgsprocessingoutputs.h>
#include <qgsprocessingparameters.h>
#include <qgsrasterlayer.h>

#include <QDir>
#include <optional>

#include "processing/feedback_progress.hpp"
#include "processing/raster_layer.hpp"
#include "processing/route_layer.hpp"

namespace ommgps::plugin {

namespace {

using Files = sim::TripFiles;

QStringList presets() {
  QStringList names;
  for (const std::string& name : sim::presetNames()) names << QString::fromStdString(name);
  return names;
}

// The file outputs: output name, description, file in the trip folder.
struct FileOutput {
  const char* name;
  const char* description;
  const char* file;
};
const FileOutput kFiles[] = {
    {"OBSERVATIONS", "RINEX observations", Files::kObservations},
    {"NAVIGATION", "RINEX navigation", Files::kNavigation},
    {"ODOMETER", "Odometer (CSV)", Files::kOdometer},
    {"BEACONS", "Beacons (CSV)", Files::kBeacons},
    {"TRUTH", "Truth trajectory (CSV)", Files::kTruth},
    {"ROUTE", "Route centre-line (GeoPackage)", Files::kRoute},
    {"DTM_FILE", "DTM used (GeoTIFF)", Files::kDtm},
};

sim::ScenarioParameters scenario(const QString& preset, long long seed, const QString& start,
                                 const QString& assignments) {
  sim::ScenarioParameters p = sim::presetParameters(preset.toStdString());
  if (seed < 0) throw InputError("parameter SEED", "must be a non-negative integer");
  p.seed = static_cast<uint64_t>(seed);
  if (!start.trimmed().isEmpty()) {
    const auto t = GpsTime::parseIso(start.trimmed().toStdString());
    if (!t) {
      throw InputError("parameter START",
                       "expects ISO 8601 (YYYY-MM-DDThh:mm:ss, GPS time without a zone), got '" +
                           start.toStdString() + "'");
    }
    p.start = *t;
  }
  for (const QString& line : assignments.split(QRegExp("[\\n;]"), Qt::SkipEmptyParts)) {
    if (!line.trimmed().isEmpty()) sim::setParameter(p, line.trimmed().toStdString());
  }
  return p;
}

// Processing algorithm "Simulate trip": libommgps's trip simulator (sim::simulateTrip) on
// a route layer, writing the files a real bus would give, so the plugin can be tried on any
// route. The file outputs chain into the other algorithms in models.
class SimulateTrip : public Algorithm {
 public:
  SimulateTrip()
      : Algorithm({Group::kSimulation, "simulatetrip", QT_TRANSLATE_NOOP("ommgps", "Simulate trip"),
                   QT_TRANSLATE_NOOP(
                       "ommgps",
                       "simulation,simulate,trip,bus,rinex,odometer,beacons,urban canyon,test")}) {}
  QgsProcessingAlgorithm* createInstance() const override { return new SimulateTrip; }
  void initAlgorithm(const QVariantMap& configuration) override;

 protected:
  QString helpSummary() const override;
  QVariantMap run(const QVariantMap& parameters, QgsProcessingContext& context,
                  QgsProcessingFeedback* feedback) override;
};

}  // namespace

QString SimulateTrip::helpSummary() const {
  return QObject::tr(
      "<p>Simulates a bus trip along a route, written as the files a real bus would give: "
      "RINEX 3 observations and navigation (a GPS constellation seen from an urban canyon, "
      "with blocked and reflected signals), the odometer, the beacon detections and the true "
      "trajectory, plus the route and the DTM used and scenario.json with every parameter. "
      "Use it to try the plugin on any route, or to test the method of the paper where the "
      "truth is known. The same seed gives the same files byte for byte.</p>"
      "<p>The simulator runs in one piece: cancel takes effect only once it has finished.</p>");
}

void SimulateTrip::initAlgorithm(const QVariantMap&) {
  addRouteParameters(
      QObject::tr("Line layer of the road centre-line in the direction of travel, in a "
                  "projected CRS in metres; its features (or the selected ones) are "
                  "joined end to end. The bus drives the line offset 5 m to its left."));
  addDtmParameter(
      QObject::tr("Optional terrain sampled onto the trip's grid; without it a gentle "
                  "synthetic terrain is made."));
  const QStringList names = presets();
  addDocumented(
      new QgsProcessingParameterEnum(QStringLiteral("PRESET"), QObject::tr("Preset"), names, false,
                                     std::max(0, names.indexOf("london-canyon"))),
      QObject::tr("The kind of street: open-sky, suburban, or london-canyon (the "
                  "paper's central London, where GPS alone is extremely poor)."));
  addDocumented(
      new QgsProcessingParameterNumber(QStringLiteral("SEED"), QObject::tr("Random seed"),
                                       QgsProcessingParameterNumber::Integer, 1, false, 0),
      QObject::tr("Same seed, same trip."));
  addDocumented(
      new QgsProcessingParameterString(
          QStringLiteral("START"), QObject::tr("Start time (GPS time)"), QString(), false, true),
      QObject::tr("First epoch, ISO 8601 without a zone; empty: the preset's "
                  "(2024-03-12T09:00:00)."),
      true);
  addDocumented(
      new QgsProcessingParameterString(QStringLiteral("PARAMETERS"),
                                       QObject::tr("Model parameters"), QString(), true, true),
      QObject::tr("name=value assignments, one per line (or separated by ;), as "
                  "'ommgps simulate --param', e.g. vehicle.cruise_speed_mps=8; the "
                  "names and defaults are in the scenario.json a run writes."),
      true);
  addDocumented(new QgsProcessingParameterFolderDestination(QStringLiteral("OUTPUT_FOLDER"),
                                                            QObject::tr("Trip folder")),
                QObject::tr("Folder for the trip files (created if needed)."));
  for (const FileOutput& f : kFiles) {
    addOutput(new QgsProcessingOutputFile(f.name, QObject::tr(f.description)));
  }
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("EPOCHS"), QObject::tr("Epochs")));
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("ROUTE_LENGTH"),
                                          QObject::tr("Route line length, 3D (m)")));
  addOutput(new QgsProcessingOutputNumber(QStringLiteral("DURATION"), QObject::tr("Duration (s)")));
}

QVariantMap SimulateTrip::run(const QVariantMap& parameters, QgsProcessingContext& context,
                              QgsProcessingFeedback* feedback) {
  FeedbackProgress progress(feedback);
  const sim::ScenarioParameters p =
      scenario(presets().value(parameterAsEnum(parameters, QStringLiteral("PRESET"), context)),
               parameterAsInt(parameters, QStringLiteral("SEED"), context),
               parameterAsString(parameters, QStringLiteral("START"), context),
               parameterAsString(parameters, QStringLiteral("PARAMETERS"), context));
  const io::RouteLine route =
      readRouteLine(*requiredSource(parameters, QStringLiteral("INPUT"), context),
                    parameterAsBool(parameters, QStringLiteral("REVERSE"), context), progress);
  std::optional<std::string> dtm;
  if (const QgsRasterLayer* layer =
          parameterAsRasterLayer(parameters, QStringLiteral("DTM"), context)) {
    dtm = gdalSource(*layer);
  }
  const QString folder = parameterAsString(parameters, QStringLiteral("OUTPUT_FOLDER"), context);
  progress.throwIfCanceled();
  const sim::TripSummary s = sim::simulateTrip(p, route, dtm, folder.toStdString());
  progress.info(QObject::tr("%1 epochs (%2 s), route %3 m, %4 stops, %5 red lights; >= 4 "
                            "satellites above 15 deg in %6 % of epochs")
                    .arg(s.epochs)
                    .arg(s.duration_s, 0, 'f', 0)
                    .arg(s.route_length_m, 0, 'f', 0)
                    .arg(s.bus_stops)
                    .arg(s.red_lights)
                    .arg(100.0 * s.share_epochs_4_above_15, 0, 'f', 1));
  QVariantMap results{{QStringLiteral("OUTPUT_FOLDER"), folder},
                      {QStringLiteral("EPOCHS"), s.epochs},
                      {QStringLiteral("ROUTE_LENGTH"), s.route_length_m},
                      {QStringLiteral("DURATION"), s.duration_s}};
  for (const FileOutput& f : kFiles) results.insert(f.name, QDir(folder).filePath(f.file));
  return results;
}

QgsProcessingAlgorithm* newSimulateTrip() {
  return new SimulateTrip;
}

}  // namespace ommgps::plugin
