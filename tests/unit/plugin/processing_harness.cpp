#include "processing_harness.hpp"

#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_srs_api.h>
#include <qgsapplication.h>
#include <qgsprocessingalgrunnertask.h>
#include <qgsprocessingregistry.h>
#include <qgsproject.h>
#include <qgstaskmanager.h>

#include <QEventLoop>

#include <vector>

#include "processing/provider_registration.hpp"

namespace ommgps::test {

RecordingFeedback::RecordingFeedback(double cancel_at) {
  if (cancel_at < 0.0) return;
  QObject::connect(this, &QgsFeedback::progressChanged, this, [this, cancel_at](double p) {
    if (p >= cancel_at) cancel();
  });
  if (cancel_at == 0.0) cancel();
}

void RecordingFeedback::reportError(const QString& error, bool fatal) {
  errors += error + '\n';
  QgsProcessingFeedback::reportError(error, fatal);
}

void RecordingFeedback::pushWarning(const QString& warning) {
  warnings += warning + '\n';
  QgsProcessingFeedback::pushWarning(warning);
}

RunResult runAlgorithm(const QString& name, const QVariantMap& parameters,
                       QgsProcessingContext& context, RecordingFeedback* feedback) {
  if (!QgsApplication::processingRegistry()->providerById(QStringLiteral("ommgps"))) {
    EXPECT_TRUE(plugin::registerProvider());
  }
  std::unique_ptr<QgsProcessingAlgorithm> algorithm(
      QgsApplication::processingRegistry()->createAlgorithmById("ommgps:" + name));
  RunResult result;
  if (!algorithm) {
    ADD_FAILURE() << "no algorithm ommgps:" << name.toStdString();
    return result;
  }
  RecordingFeedback own;
  if (!feedback) feedback = &own;
  result.outputs = algorithm->run(parameters, context, feedback, &result.ok);
  result.errors = feedback->errors;
  return result;
}

RunResult runAlgorithm(const QString& name, const QVariantMap& parameters,
                       RecordingFeedback* feedback) {
  QgsProcessingContext context;
  context.setProject(QgsProject::instance());
  return runAlgorithm(name, parameters, context, feedback);
}

RunResult runInTask(const QString& name, const QVariantMap& parameters) {
  runAlgorithm(name, {});  // registers the provider
  RunResult result;
  const QgsProcessingAlgorithm* algorithm =
      QgsApplication::processingRegistry()->algorithmById("ommgps:" + name);
  if (!algorithm) {
    ADD_FAILURE() << "no algorithm ommgps:" << name.toStdString();
    return result;
  }
  QgsProcessingContext context;
  context.setProject(QgsProject::instance());
  RecordingFeedback feedback;
  auto* task = new QgsProcessingAlgRunnerTask(algorithm, parameters, context, &feedback);
  QEventLoop loop;
  QObject::connect(task, &QgsProcessingAlgRunnerTask::executed, &loop,
                   [&](bool ok, const QVariantMap& r) {
                     result.ok = ok;
                     result.outputs = r;
                     loop.quit();
                   });
  QgsApplication::taskManager()->addTask(task);
  loop.exec();
  result.errors = feedback.errors;
  return result;
}

QgsVectorLayer* addMemoryLayer(const QString& uri, const QStringList& wkts, const QString& name) {
  auto* layer = new QgsVectorLayer(uri, name, QStringLiteral("memory"));
  EXPECT_TRUE(layer->isValid()) << uri.toStdString();
  QgsFeatureList features;
  for (const QString& wkt : wkts) {
    QgsFeature f(layer->fields());
    f.setGeometry(QgsGeometry::fromWkt(wkt));
    features << f;
  }
  layer->dataProvider()->addFeatures(features);
  layer->updateExtents();
  QgsProject::instance()->addMapLayer(layer);
  return layer;
}

void writePlaneDtm(const std::filesystem::path& path, const PlaneDtm& dtm, int epsg) {
  GDALAllRegister();
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  GDALDatasetH ds =
      GDALCreate(driver, path.c_str(), dtm.columns, dtm.rows, 1, GDT_Float64, nullptr);
  ASSERT_NE(ds, nullptr) << path;
  // Pixel corners: the north-west node is the centre of pixel (0, 0).
  double transform[6] = {dtm.first_node.x() - dtm.cell / 2, dtm.cell, 0.0,
                         dtm.first_node.y() + dtm.cell / 2, 0.0,      -dtm.cell};
  GDALSetGeoTransform(ds, transform);
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  OSRImportFromEPSG(srs, epsg);
  GDALSetSpatialRef(ds, srs);
  OSRDestroySpatialReference(srs);
  std::vector<double> heights;
  for (int j = 0; j < dtm.rows; ++j) {
    for (int i = 0; i < dtm.columns; ++i) {
      heights.push_back(
          dtm.height(dtm.first_node.x() + i * dtm.cell, dtm.first_node.y() - j * dtm.cell));
    }
  }
  const CPLErr written =
      GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Write, 0, 0, dtm.columns, dtm.rows, heights.data(),
                   dtm.columns, dtm.rows, GDT_Float64, 0, 0);
  GDALClose(ds);
  ASSERT_EQ(written, CE_None) << path;
}

std::unique_ptr<QgsVectorLayer> openOutput(const QVariant& output) {
  auto layer = std::make_unique<QgsVectorLayer>(output.toString(), QStringLiteral("output"),
                                                QStringLiteral("ogr"));
  if (!layer->isValid()) {
    ADD_FAILURE() << "output is not a valid layer: " << output.toString().toStdString();
    return nullptr;
  }
  return layer;
}

}  // namespace ommgps::test
