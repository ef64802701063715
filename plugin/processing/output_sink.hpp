#pragma once
// One feature-sink output of an algorithm (any format QGIS writes, or a memory layer), with
// the checks every output needs written once: each feature was written, the sink is closed
// before QGIS opens the result, and the result map gets the destination's identifier.

#include <qgscoordinatereferencesystem.h>
#include <qgsfeaturesink.h>
#include <qgsfields.h>
#include <qgswkbtypes.h>

#include <memory>

namespace ommgps::plugin {

class OutputSink {
 public:
  // Made by Algorithm::createSink(), which checks that QGIS could create it.
  OutputSink(std::unique_ptr<QgsFeatureSink> sink, QString destination, QString name,
             QgsFields fields);
  OutputSink(OutputSink&&) noexcept;
  ~OutputSink();

  const QgsFields& fields() const { return fields_; }
  // Throws QgsProcessingException naming the output if the feature cannot be written.
  void add(QgsFeature& feature);
  // Flushes and closes the sink; returns the destination identifier for the results map.
  QString finish();

 private:
  std::unique_ptr<QgsFeatureSink> sink_;
  QString destination_;
  QString name_;
  QgsFields fields_;
};

}  // namespace ommgps::plugin
