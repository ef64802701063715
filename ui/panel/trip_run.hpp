#pragma once
// A trip run from the panel, end to end through the provider's Processing algorithms, as
// the algorithm dialog runs them: Match trip, then (with beacons) Evaluate beacons, each a
// QgsProcessingAlgRunnerTask on QGIS's task manager, so the GUI never blocks. Their outputs
// are loaded into the project and styled by the algorithms' own layer post-processors.

#include <qgsprocessingfeedback.h>
#include <qgsvectorlayer.h>

#include <QObject>
#include <QPointer>
#include <memory>

class QgsProcessingAlgorithm;
class QgsProcessingContext;
class QgsProject;
class QgsTask;

namespace ommgps::plugin {

// What the user picked in the panel. Layers are given by id in the run's project.
struct TripInputs {
  QString route_layer;
  bool reverse = false;
  QString dtm_layer;              // empty: no DTM
  QString observations;           // RINEX observation file; or, instead of RINEX:
  QStringList navigation;         // RINEX navigation files
  QString fixes_layer;            // a GPS fix point layer
  QString fix_time_field;         // its time field
  QString odometer;               // odometer CSV
  double pulses_per_metre = 0.0;  // of a pulse-count odometer; 0: it gives metres
  QString beacons;                // beacons CSV; empty: no evaluation
  QString geopackage;             // output GeoPackage; empty: temporary layers
};

// The Match trip parameters for the inputs (outputs loaded into `project` when it finishes).
QVariantMap matchTripParameters(const TripInputs& inputs, const QgsProcessingAlgorithm& algorithm,
                                QgsProject* project);
// The Evaluate beacons parameters for the loaded positions and raw fix layers.
QVariantMap evaluateBeaconsParameters(const TripInputs& inputs, const QString& positions_layer,
                                      const QString& raw_fixes_layer,
                                      const QgsProcessingAlgorithm& algorithm, QgsProject* project);

struct TripResults {
  QPointer<QgsVectorLayer> positions, raw_fixes, beacon_accuracy, statistics;
  QVariantMap match, evaluation;  // the algorithms' outputs (numbers, destinations)
};

class TripRun : public QObject {
  Q_OBJECT

 public:
  explicit TripRun(QgsProject* project, QObject* parent = nullptr);
  ~TripRun() override;  // cancels a running task and waits for it

  // Starts the run; false (and the reason in *error) if it cannot start. One run at a time.
  bool start(const TripInputs& inputs, QString* error);
  void cancel();
  bool running() const { return stage_ >= 0; }
  const TripResults& results() const { return results_; }

 signals:
  void progressChanged(double percent);          // of the whole run, 0-100
  void finished(bool ok, const QString& error);  // results() are complete when ok

 private:
  // Collects what an algorithm reports as errors (in the task's thread; read once it ends).
  class Feedback : public QgsProcessingFeedback {
   public:
    void reportError(const QString& error, bool fatal) override;
    QString errors;
  };
  struct Stage {
    std::unique_ptr<QgsProcessingContext> context;
    std::unique_ptr<Feedback> feedback;
  };

  bool launch(int stage, const QString& algorithm_id, QString* error);
  void stageFinished(int stage, bool ok, const QVariantMap& outputs);
  QMap<QString, QgsMapLayer*> loadOutputs(Stage& stage);
  void finish(bool ok, const QString& error);

  QgsProject* project_;
  TripInputs inputs_;
  TripResults results_;
  Stage stages_[2];  // Match trip, Evaluate beacons: kept until the next run (the tasks use them)
  int stage_ = -1;   // the running stage, -1 when idle
  int stage_count_ = 1;
  QPointer<QgsTask> task_;
};

}  // namespace ommgps::plugin
