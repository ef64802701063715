#pragma once
// The OMMGPS dock, in the spirit of the original ArcGIS GUI of Taylor et al. (2006): pick
// the route, DTM, GPS (RINEX files or a fix layer), odometer and beacons, run the trip
// through the provider's algorithms (TripRun), then read the paper's tables and two plots:
// the error along chainage and the correction factor C over time. A click on a plot point
// selects that epoch in the positions layer and pans the map to it. The dock only wires
// widgets: the numbers come from the algorithms' outputs.

#include <qgsdockwidget.h>
#include <qgsvectorlayer.h>

#include <QPointer>

#include "panel/statistics_table.hpp"
#include "panel/trip_run.hpp"

class QCheckBox;
class QgsDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QgsFieldComboBox;
class QgsFileWidget;
class QgsMapCanvas;
class QgsMapLayerComboBox;

namespace ommgps::plugin {

class PlotWidget;

class OmmgpsDock : public QgsDockWidget {
  Q_OBJECT

 public:
  // canvas may be null (no panning); the project is where layers are picked and loaded.
  OmmgpsDock(QgsProject* project, QgsMapCanvas* canvas, QWidget* parent = nullptr);

  TripInputs inputs() const;  // what the widgets say now
  // Shows a run's results; beacon_accuracy and statistics may be null (no beacons).
  void showResults(QgsVectorLayer* positions, QgsVectorLayer* beacon_accuracy,
                   QgsVectorLayer* statistics, const EpochCounts& counts);

  PlotWidget* errorPlot() const { return error_plot_; }
  PlotWidget* factorPlot() const { return factor_plot_; }
  QTableWidget* accuracyTable() const { return accuracy_table_; }
  QTableWidget* epochTable() const { return epoch_table_; }
  TripRun* tripRun() const { return run_; }
  QString status() const;

 public slots:
  void runTrip();  // starts a run in the task manager and returns at once
  void cancelTrip();

 signals:
  void runFinished(bool ok);  // after the results are shown

 private:
  QWidget* buildInputs();
  QWidget* buildResults();
  void setRunning(bool running);
  void tripFinished(bool ok, const QString& error);
  void selectEpoch(QgsFeatureId fid);
  void setStatus(const QString& text, bool error = false);

  QgsProject* project_;
  QPointer<QgsMapCanvas> canvas_;
  TripRun* run_;
  QPointer<QgsVectorLayer> positions_;

  QgsMapLayerComboBox *route_, *dtm_, *fixes_;
  QCheckBox* reverse_;
  QgsFieldComboBox* fix_time_;
  QgsDoubleSpinBox* pulses_per_metre_;
  QgsFileWidget *observations_, *navigation_, *odometer_, *beacons_, *output_;
  QPushButton *run_button_, *cancel_button_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget *accuracy_table_, *epoch_table_;
  PlotWidget *error_plot_, *factor_plot_;
};

}  // namespace ommgps::plugin
