#include "panel/trip_run.hpp"

#include <qgsapplication.h>
#include <qgsprocessingalgorithm.h>
#include <qgsprocessingalgrunnertask.h>
#include <qgsprocessingcontext.h>
#include <qgsprocessingparameters.h>
#include <qgsprocessingregistry.h>
#include <qgsprocessingutils.h>
#include <qgsproject.h>
#include <qgstaskmanager.h>

#include <QFileInfo>
#include <algorithm>

namespace ommgps::plugin {

namespace {

const QString kMatchTrip = QStringLiteral("ommgps:matchtrip");
const QString kEvaluateBeacons = QStringLiteral("ommgps:evaluatebeacons");

// The GeoPackage table of each layer output (by algorithm, output); others: the name.
QString tableName(const QString& algorithm_id, const QString& output) {
  static const QMap<QString, QString> kMatch{
      {"OUTPUT", "positions"}, {"RAW_FIXES", "raw_fixes"}, {"BEACONS_OUTPUT", "beacons"}};
  static const QMap<QString, QString> kEvaluate{
      {"OUTPUT", "beacon_accuracy"}, {"STATISTICS", "statistics"}, {"OUTPUT_HTML", "report"}};
  const auto& names = algorithm_id == kMatchTrip ? kMatch : kEvaluate;
  return names.value(output, output.toLower());
}

// Whether a layer output has geometry (a table such as STATISTICS has none).
bool hasGeometry(const QgsProcessingParameterDefinition& output) {
  const auto* sink = dynamic_cast<const QgsProcessingParameterFeatureSink*>(&output);
  return !sink || sink->dataType() != QgsProcessing::TypeVector;
}

// Every destination the algorithm creates by default: layers into the GeoPackage (or temporary
// layers) loaded into the project on completion; files beside the GeoPackage (or temporary).
void addDestinations(QVariantMap& parameters, const QgsProcessingAlgorithm& algorithm,
                     const QString& geopackage, QgsProject* project) {
  const QFileInfo gpkg(geopackage);
  for (const QgsProcessingParameterDefinition* definition :
       algorithm.destinationParameterDefinitions()) {
    const auto* d = dynamic_cast<const QgsProcessingDestinationParameter*>(definition);
    if (!d || !d->createByDefault()) continue;  // optional outputs stay off, as in the dialog
    const QString table = tableName(algorithm.id(), d->name());
    const bool layer = d->type() == QgsProcessingParameterFeatureSink::typeName() ||
                       d->type() == QgsProcessingParameterVectorDestination::typeName();
    QString sink = QgsProcessing::TEMPORARY_OUTPUT;
    if (!geopackage.isEmpty()) {
      sink = layer ? QStringLiteral("ogr:dbname='%1' table=\"%2\"%3")
                         .arg(gpkg.absoluteFilePath(), table, hasGeometry(*d) ? " (geom)" : "")
                   : gpkg.absoluteDir().filePath(gpkg.completeBaseName() + '_' + table + '.' +
                                                 d->defaultFileExtension());
    }
    if (layer) {
      QgsProcessingOutputLayerDefinition output(sink, project);
      output.destinationName = table;
      parameters.insert(d->name(), QVariant::fromValue(output));
    } else {
      parameters.insert(d->name(), sink);
    }
  }
}

}  // namespace

QVariantMap matchTripParameters(const TripInputs& in, const QgsProcessingAlgorithm& algorithm,
                                QgsProject* project) {
  QVariantMap p{{"INPUT", in.route_layer}, {"REVERSE", in.reverse}, {"ODOMETER", in.odometer}};
  if (!in.dtm_layer.isEmpty()) p.insert("DTM", in.dtm_layer);
  if (in.pulses_per_metre > 0.0) p.insert("PULSES_PER_METRE", in.pulses_per_metre);
  if (!in.fixes_layer.isEmpty()) {
    p.insert("FIXES", in.fixes_layer);
    p.insert("FIX_TIME_FIELD", in.fix_time_field);
  } else {
    p.insert("OBSERVATIONS", in.observations);
    p.insert("NAVIGATION", in.navigation);
  }
  if (!in.beacons.isEmpty()) p.insert("BEACONS", in.beacons);
  addDestinations(p, algorithm, in.geopackage, project);
  return p;
}

QVariantMap evaluateBeaconsParameters(const TripInputs& in, const QString& positions_layer,
                                      const QString& raw_fixes_layer,
                                      const QgsProcessingAlgorithm& algorithm,
                                      QgsProject* project) {
  // The match's route: the beacons are then located on R exactly as Match trip does.
  QVariantMap p{{"POSITIONS", positions_layer},
                {"BEACONS", in.beacons},
                {"INPUT", in.route_layer},
                {"REVERSE", in.reverse}};
  if (!raw_fixes_layer.isEmpty()) p.insert("RAW_FIXES", raw_fixes_layer);
  // A GeoPackage of its own: SQLite fails ("unable to open database file") when one is
  // written while its positions layer is read in the same run.
  const QFileInfo gpkg(in.geopackage);
  addDestinations(p, algorithm,
                  in.geopackage.isEmpty()
                      ? QString()
                      : gpkg.absoluteDir().filePath(gpkg.completeBaseName() + "_beacons.gpkg"),
                  project);
  return p;
}

void TripRun::Feedback::reportError(const QString& error, bool fatal) {
  errors += (errors.isEmpty() ? "" : "\n") + error;
  QgsProcessingFeedback::reportError(error, fatal);
}

TripRun::TripRun(QgsProject* project, QObject* parent) : QObject(parent), project_(project) {}

// A task cancelled before it started is terminated and deleted at once, and waiting for it
// would wait on a deleted task: only a running one is waited for, as it still reads the
// context and feedback that go with this object.
TripRun::~TripRun() {
  if (!task_) return;
  const bool running = task_->status() == QgsTask::Running;
  task_->cancel();
  if (running && task_) task_->waitForFinished();
}

bool TripRun::start(const TripInputs& inputs, QString* error) {
  if (running()) {
    *error = tr("a trip is already running");
    return false;
  }
  inputs_ = inputs;
  results_ = TripResults();
  stage_count_ = inputs.beacons.isEmpty() ? 1 : 2;
  return launch(0, kMatchTrip, error);
}

void TripRun::cancel() {
  if (task_) task_->cancel();
}

bool TripRun::launch(int stage, const QString& algorithm_id, QString* error) {
  const QgsProcessingAlgorithm* algorithm =
      QgsApplication::processingRegistry()->algorithmById(algorithm_id);
  if (!algorithm) {
    *error = tr("the Processing algorithm %1 is not available").arg(algorithm_id);
    return false;
  }
  Stage& s = stages_[stage];
  s.context = std::make_unique<QgsProcessingContext>();
  s.context->setProject(project_);
  s.feedback = std::make_unique<Feedback>();
  const QVariantMap parameters =
      stage == 0 ? matchTripParameters(inputs_, *algorithm, project_)
                 : evaluateBeaconsParameters(inputs_, results_.positions->id(),
                                             results_.raw_fixes ? results_.raw_fixes->id() : "",
                                             *algorithm, project_);
  if (!algorithm->checkParameterValues(parameters, *s.context, error)) return false;
  auto* task = new QgsProcessingAlgRunnerTask(algorithm, parameters, *s.context, s.feedback.get());
  connect(s.feedback.get(), &QgsFeedback::progressChanged, this,
          [this, stage](double p) { emit progressChanged((100.0 * stage + p) / stage_count_); });
  connect(
      task, &QgsProcessingAlgRunnerTask::executed, this,
      [this, stage](bool ok, const QVariantMap& outputs) { stageFinished(stage, ok, outputs); });
  stage_ = stage;
  task_ = task;
  QgsApplication::taskManager()->addTask(task);
  return true;
}

// Takes every layer the algorithm asked to load from the context into the project, names
// it and runs its post-processor (the style). Returns them by output name.
QMap<QString, QgsMapLayer*> TripRun::loadOutputs(Stage& stage) {
  QMap<QString, QgsMapLayer*> loaded;
  QgsProcessingContext& context = *stage.context;
  const auto layers = context.layersToLoadOnCompletion();
  QStringList sources = layers.keys();
  // The main output (OUTPUT) last, so that it is drawn over the others.
  std::stable_partition(sources.begin(), sources.end(), [&](const QString& source) {
    return layers[source].outputName != QLatin1String("OUTPUT");
  });
  for (const QString& source : sources) {
    const QgsProcessingContext::LayerDetails& details = layers[source];
    QgsMapLayer* layer =
        QgsProcessingUtils::mapLayerFromString(source, context, true, details.layerTypeHint);
    if (!layer) continue;
    details.setOutputLayerName(layer);
    context.temporaryLayerStore()->takeMapLayer(layer);
    project_->addMapLayer(layer);
    if (details.postProcessor()) {
      details.postProcessor()->postProcessLayer(layer, context, stage.feedback.get());
    }
    loaded.insert(details.outputName, layer);
  }
  return loaded;
}

void TripRun::stageFinished(int stage, bool ok, const QVariantMap& outputs) {
  task_ = nullptr;
  if (!ok) {
    const Feedback& f = *stages_[stage].feedback;
    return finish(false, f.isCanceled()       ? tr("canceled")
                         : f.errors.isEmpty() ? tr("the algorithm failed")
                                              : f.errors);
  }
  const QMap<QString, QgsMapLayer*> layers = loadOutputs(stages_[stage]);
  auto vector = [&](const char* output) {
    return qobject_cast<QgsVectorLayer*>(layers.value(QString::fromLatin1(output)));
  };
  if (stage == 1) {
    results_.evaluation = outputs;
    results_.beacon_accuracy = vector("OUTPUT");
    results_.statistics = vector("STATISTICS");
    return finish(true, QString());
  }
  results_.match = outputs;
  results_.positions = vector("OUTPUT");
  results_.raw_fixes = vector("RAW_FIXES");
  if (!results_.positions) return finish(false, tr("Match trip gave no positions layer"));
  QString error;
  if (stage_count_ == 1) return finish(true, QString());
  if (!launch(1, kEvaluateBeacons, &error)) finish(false, error);
}

void TripRun::finish(bool ok, const QString& error) {
  stage_ = -1;
  emit finished(ok, error);
}

}  // namespace ommgps::plugin
