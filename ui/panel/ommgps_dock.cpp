#include "panel/ommgps_dock.hpp"

#include "ommgps/core/input_error.hpp"

#include <qgscoordinatetransform.h>
#include <qgsdoublespinbox.h>
#include <qgsfieldcombobox.h>
#include <qgsfilewidget.h>
#include <qgsfilterlineedit.h>
#include <qgsmapcanvas.h>
#include <qgsmaplayercombobox.h>
#include <qgsproject.h>

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include "panel/plot_widget.hpp"

namespace ommgps::plugin {

namespace {

QgsFileWidget* fileWidget(const QString& name, const QString& filter,
                          QgsFileWidget::StorageMode mode = QgsFileWidget::GetFile) {
  auto* widget = new QgsFileWidget;
  widget->setObjectName(name);
  widget->setFilter(filter);
  widget->setStorageMode(mode);
  return widget;
}

QgsMapLayerComboBox* layerBox(const QString& name, QgsMapLayerProxyModel::Filters filters,
                              bool optional) {
  auto* box = new QgsMapLayerComboBox;
  box->setObjectName(name);
  box->setFilters(filters);
  box->setAllowEmptyLayer(optional);
  if (optional) box->setLayer(nullptr);
  return box;
}

QString layerId(const QgsMapLayerComboBox* box) {
  return box->currentLayer() ? box->currentLayer()->id() : QString();
}

}  // namespace

OmmgpsDock::OmmgpsDock(QgsProject* project, QgsMapCanvas* canvas, QWidget* parent)
    : QgsDockWidget(tr("OMMGPS"), parent),
      project_(project),
      canvas_(canvas),
      run_(new TripRun(project, this)) {
  setObjectName(QStringLiteral("OmmgpsDock"));
  auto* tabs = new QTabWidget;
  tabs->addTab(buildInputs(), tr("Trip"));
  tabs->addTab(buildResults(), tr("Results"));
  setWidget(tabs);
  connect(run_, &TripRun::progressChanged, progress_,
          [this](double p) { progress_->setValue(qRound(p)); });
  connect(run_, &TripRun::finished, this, &OmmgpsDock::tripFinished);
  connect(error_plot_, &PlotWidget::pointClicked, this, &OmmgpsDock::selectEpoch);
  connect(factor_plot_, &PlotWidget::pointClicked, this, &OmmgpsDock::selectEpoch);
  setRunning(false);
}

QWidget* OmmgpsDock::buildInputs() {
  route_ = layerBox("route", QgsMapLayerProxyModel::LineLayer, false);
  reverse_ = new QCheckBox(tr("Reverse (travel against the digitised direction)"));
  reverse_->setObjectName("reverse");
  dtm_ = layerBox("dtm", QgsMapLayerProxyModel::RasterLayer, true);
  observations_ = fileWidget("observations", tr("RINEX observations (*.rnx *.crx *.??o *.??d "
                                                "*.gz);;All files (*)"));
  navigation_ = fileWidget("navigation",
                           tr("RINEX navigation (*.rnx *.??n *.??g *.??p *.gz);;"
                              "All files (*)"),
                           QgsFileWidget::GetMultipleFiles);
  fixes_ = layerBox("fixes", QgsMapLayerProxyModel::PointLayer, true);
  fix_time_ = new QgsFieldComboBox;
  fix_time_->setObjectName("fix_time_field");
  connect(fixes_, &QgsMapLayerComboBox::layerChanged, fix_time_, &QgsFieldComboBox::setLayer);
  odometer_ = fileWidget("odometer", tr("Odometer (*.csv *.txt);;All files (*)"));
  odometer_->lineEdit()->setPlaceholderText(tr("[none: the tight estimator runs without one]"));
  pulses_per_metre_ = new QgsDoubleSpinBox;
  pulses_per_metre_->setObjectName("pulses_per_metre");
  pulses_per_metre_->setRange(0.0, 1e6);
  pulses_per_metre_->setDecimals(4);
  pulses_per_metre_->setSpecialValueText(tr("odometer in metres"));
  pulses_per_metre_->setClearValue(0.0);
  beacons_ = fileWidget("beacons", tr("Beacons (*.csv *.txt);;All files (*)"));
  output_ = fileWidget("output", tr("GeoPackage (*.gpkg)"), QgsFileWidget::SaveFile);
  output_->lineEdit()->setPlaceholderText(tr("[temporary layers]"));

  auto* form = new QFormLayout;
  form->addRow(tr("Route"), route_);
  form->addRow(QString(), reverse_);
  form->addRow(tr("DTM"), dtm_);
  form->addRow(tr("RINEX observations"), observations_);
  form->addRow(tr("RINEX navigation"), navigation_);
  form->addRow(tr("or GPS fix layer"), fixes_);
  form->addRow(tr("Fix time field"), fix_time_);
  form->addRow(tr("Odometer"), odometer_);
  form->addRow(tr("Pulses per metre"), pulses_per_metre_);
  form->addRow(tr("Beacons (optional)"), beacons_);
  form->addRow(tr("Output GeoPackage"), output_);

  run_button_ = new QPushButton(tr("Run"));
  cancel_button_ = new QPushButton(tr("Cancel"));
  run_button_->setObjectName("run");  // names for scripts and tests that drive the dock
  cancel_button_->setObjectName("cancel");
  connect(run_button_, &QPushButton::clicked, this, &OmmgpsDock::runTrip);
  connect(cancel_button_, &QPushButton::clicked, this, &OmmgpsDock::cancelTrip);
  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  status_ = new QLabel;
  status_->setObjectName("status");
  status_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(progress_, 1);
  buttons->addWidget(run_button_);
  buttons->addWidget(cancel_button_);

  auto* page = new QWidget;
  auto* layout = new QVBoxLayout(page);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  layout->addStretch(1);
  return page;
}

QWidget* OmmgpsDock::buildResults() {
  accuracy_table_ = new QTableWidget;
  clearAccuracyTable(*accuracy_table_);
  epoch_table_ = new QTableWidget;
  fillEpochTable(*epoch_table_, EpochCounts());
  error_plot_ = new PlotWidget;
  error_plot_->setAxisLabels(tr("Chainage (m)"), tr("Error, distance (m)"));
  factor_plot_ = new PlotWidget;
  factor_plot_->setAxisLabels(tr("Time since the first epoch (s)"), tr("Factor"));
  auto* page = new QWidget;
  auto* layout = new QVBoxLayout(page);
  layout->addWidget(new QLabel(tr("Accuracy at the beacons (the paper's Tables 2-3)")));
  layout->addWidget(accuracy_table_);
  layout->addWidget(new QLabel(tr("Epochs")));
  layout->addWidget(epoch_table_);
  layout->addWidget(new QLabel(tr("Error along chainage")));
  layout->addWidget(error_plot_, 3);
  layout->addWidget(new QLabel(tr("Correction factor over time")));
  layout->addWidget(factor_plot_, 3);
  auto* scroll = new QScrollArea;  // a short dock scrolls rather than squeezing the plots
  scroll->setWidget(page);
  scroll->setWidgetResizable(true);
  return scroll;
}

TripInputs OmmgpsDock::inputs() const {
  TripInputs in;
  in.route_layer = layerId(route_);
  in.reverse = reverse_->isChecked();
  in.dtm_layer = layerId(dtm_);
  in.observations = observations_->filePath();
  in.navigation = QgsFileWidget::splitFilePaths(navigation_->filePath());
  in.fixes_layer = layerId(fixes_);
  in.fix_time_field = fix_time_->currentField();
  in.odometer = odometer_->filePath();
  in.pulses_per_metre = pulses_per_metre_->value();
  in.beacons = beacons_->filePath();
  in.geopackage = output_->filePath();
  return in;
}

void OmmgpsDock::runTrip() {
  QString error;
  progress_->setValue(0);
  if (!run_->start(inputs(), &error)) return setStatus(error, true);
  setRunning(true);
  setStatus(tr("Running Match trip in the background..."));
}

void OmmgpsDock::cancelTrip() {
  run_->cancel();
}

void OmmgpsDock::setRunning(bool running) {
  run_button_->setEnabled(!running);
  cancel_button_->setEnabled(running);
}

// A failed Evaluate beacons still leaves Match trip's results, which are shown.
void OmmgpsDock::tripFinished(bool ok, const QString& error) {
  setRunning(false);
  const TripResults& r = run_->results();
  if (r.positions) {
    showResults(r.positions, r.beacon_accuracy, r.statistics, epochCounts(r.match));
  }
  if (!ok) {
    setStatus(error, true);
  } else if (!status_->property("error").toBool()) {
    progress_->setValue(100);
    setStatus(tr("Done: the outputs are in the project."));
  }
  emit runFinished(ok);
}

void OmmgpsDock::showResults(QgsVectorLayer* positions, QgsVectorLayer* beacon_accuracy,
                             QgsVectorLayer* statistics, const EpochCounts& counts) {
  positions_ = positions;
  fillEpochTable(*epoch_table_, counts);
  clearAccuracyTable(*accuracy_table_);
  error_plot_->setSeries({});
  factor_plot_->setSeries({});
  setStatus(QString());
  if (!positions) return;
  try {  // a layer without the expected fields is reported, never drawn half
    QVector<PlotSeries> errors;
    if (const std::optional<PlotSeries> band = bound95Band(*positions)) errors << *band;
    errors << rawDistanceAlongChainage(*positions);
    if (beacon_accuracy) errors << beaconErrorsAlongChainage(*beacon_accuracy, *positions);
    error_plot_->setSeries(errors);
    factor_plot_->setSeries(correctionFactorOverTime(*positions));
    if (statistics) fillAccuracyTable(*accuracy_table_, *statistics);
  } catch (const std::exception& e) {  // InputError (a layer without the fields), bad_alloc
    setStatus(QString::fromStdString(e.what()), true);
  }
}

void OmmgpsDock::selectEpoch(QgsFeatureId fid) {
  if (!positions_) return;
  positions_->selectByIds({fid});
  if (!canvas_) return;
  const QgsFeature feature = positions_->getFeature(fid);
  if (!feature.hasGeometry()) return;
  const QgsCoordinateTransform toCanvas(positions_->crs(), canvas_->mapSettings().destinationCrs(),
                                        project_);
  try {
    canvas_->setCenter(toCanvas.transform(feature.geometry().asPoint()));
    canvas_->refresh();
  } catch (const QgsCsException&) {
    setStatus(tr("epoch %1 cannot be shown in the map's CRS").arg(fid), true);
  }
}

QString OmmgpsDock::status() const {
  return status_->text();
}

void OmmgpsDock::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setProperty("error", error);
  status_->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
}

}  // namespace ommgps::plugin
