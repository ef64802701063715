#pragma once
// One feature-sink output of an algorithm (any format QGIS writes, or a memory layer), with
// the checks every output needs written once: each feature was written, the sink is closed
// before QGIS opens the result, and the result map gets the destination's identifier. An
// output is whole or absent: a sink destroyed before finish() (a cancel, an error) deletes
// the file it created. A GeoPackage gets its R-tree packed in one pass when it is finished
// (io::buildPackedRtrees, as `ommgps match` writes it) rather than row by row by GDAL, which
// was a third of the time of a long trip.

#include <qgscoordinatereferencesystem.h>
#include <qgsfeaturesink.h>
#include <qgsfields.h>
#include <qgswkbtypes.h>

#include <memory>

namespace ommgps::plugin {

class OutputSink {
 public:
  // Made by Algorithm::createSink(), which checks that QGIS could create it. created_file:
  // the local file the sink created (it did not exist before), to delete if the output is
  // never finished; empty for a memory layer or a file that was there before.
  // packed_index: the GeoPackage file whose layer was created without a spatial index
  // (gpkgLayerOptions()), to index at finish(); empty otherwise.
  OutputSink(std::unique_ptr<QgsFeatureSink> sink, QString destination, QString name,
             QgsFields fields, QString created_file = QString(), QString packed_index = QString());
  OutputSink(OutputSink&&) noexcept;
  ~OutputSink();

  const QgsFields& fields() const { return fields_; }
  const QString& destination() const { return destination_; }
  // Throws QgsProcessingException naming the output if the feature cannot be written.
  void add(QgsFeature& feature);
  // Flushes and closes the sink; returns the destination identifier for the results map.
  QString finish();

  // The local file a destination names ("path.gpkg|layername=x" is path.gpkg), or empty.
  static QString localFile(const QString& destination);
  // The OGR layer options of a sink into `file`: for a GeoPackage, no spatial index (the
  // sink packs it at finish()).
  static QStringList layerOptions(const QString& file);

 private:
  void discard();
  void buildIndex() const;

  std::unique_ptr<QgsFeatureSink> sink_;
  QString destination_;
  QString name_;
  QgsFields fields_;
  QString created_file_;
  QString packed_index_;
};

}  // namespace ommgps::plugin
