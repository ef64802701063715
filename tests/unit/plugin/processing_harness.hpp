#pragma once
// Running the plugin's algorithms as QGIS does, for the tests: the provider registered in
// the headless QGIS of qgis_environment.cpp, algorithms created from the registry by id,
// memory layers from WKT, and a feedback that records what the algorithm reported.

#include <qgsprocessingcontext.h>
#include <qgsprocessingfeedback.h>
#include <qgsvectorlayer.h>

#include <filesystem>
#include <memory>
#include <string>

#include "ommgps/core/geodesy.hpp"

namespace ommgps::test {

// Records errors and warnings; optionally cancels once progress passes cancel_at percent.
class RecordingFeedback : public QgsProcessingFeedback {
 public:
  explicit RecordingFeedback(double cancel_at = -1.0);
  void reportError(const QString& error, bool fatal = false) override;
  void pushWarning(const QString& warning) override;
  QString errors;
  QString warnings;
};

struct RunResult {
  bool ok = false;
  QVariantMap outputs;
  QString errors;  // what the algorithm reported through the feedback
};

// Creates "ommgps:<name>" from the registry (registering the provider first if needed)
// and runs it in this thread. The context's project is QgsProject::instance().
RunResult runAlgorithm(const QString& name, const QVariantMap& parameters,
                       RecordingFeedback* feedback = nullptr);
RunResult runAlgorithm(const QString& name, const QVariantMap& parameters,
                       QgsProcessingContext& context, RecordingFeedback* feedback);

// Runs "ommgps:<name>" as the algorithm dialog does: a QgsProcessingAlgRunnerTask on
// QGIS's task manager (a worker thread), waiting in an event loop until it has executed.
RunResult runInTask(const QString& name, const QVariantMap& parameters);

// A memory layer ("LineString?crs=EPSG:27700" style URI) with one feature per WKT, added
// to QgsProject::instance() so parameters can name it by id.
QgsVectorLayer* addMemoryLayer(const QString& uri, const QStringList& wkts,
                               const QString& name = QStringLiteral("test"));

// A GeoTIFF DTM whose heights are the plane h = h0 + gx * (E - E0) + gy * (N - N0) at the
// node centres of a columns x rows grid of `cell` metres starting (north-west node) at
// `first_node`, in `crs`. Bilinear interpolation reproduces a plane exactly.
struct PlaneDtm {
  Vec2 first_node{0.0, 0.0};
  double cell = 10.0;
  int columns = 10, rows = 10;
  double h0 = 0.0, gx = 0.0, gy = 0.0;
  Vec2 origin{0.0, 0.0};  // (E0, N0)
  double height(double e, double n) const {
    return h0 + gx * (e - origin.x()) + gy * (n - origin.y());
  }
};
void writePlaneDtm(const std::filesystem::path& path, const PlaneDtm& dtm, int epsg);

// An output file (a path with an optional "|layername=") as an OGR layer; fails the test
// (returning null) if it is not a valid layer.
std::unique_ptr<QgsVectorLayer> openOutput(const QVariant& output);

}  // namespace ommgps::test
