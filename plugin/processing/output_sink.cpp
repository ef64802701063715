// libommgps first: Qt's `signals` keyword macro would rewrite a gnss member of that name.
#include "ommgps/io/geopackage_rtree.hpp"

#include "processing/output_sink.hpp"

#include <qgsexception.h>

#include <QFile>
#include <QFileInfo>
#include <QObject>
#include <stdexcept>

#include "processing/exception_boundary.hpp"

namespace ommgps::plugin {

OutputSink::OutputSink(std::unique_ptr<QgsFeatureSink> sink, QString destination, QString name,
                       QgsFields fields, QString created_file, QString packed_index)
    : sink_(std::move(sink)),
      destination_(std::move(destination)),
      name_(std::move(name)),
      fields_(std::move(fields)),
      created_file_(std::move(created_file)),
      packed_index_(std::move(packed_index)) {}

OutputSink::OutputSink(OutputSink&&) noexcept = default;

OutputSink::~OutputSink() {
  discard();
}

void OutputSink::discard() {
  if (!sink_) return;  // finished, or moved from
  sink_.reset();       // closes the file before it is deleted
  if (created_file_.isEmpty()) return;
  // The file and what its format writes beside it (SQLite's journals, a shapefile's parts).
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    QFile::remove(created_file_ + QLatin1String(suffix));
  const QFileInfo file(created_file_);
  if (file.suffix().compare(QLatin1String("shp"), Qt::CaseInsensitive) != 0) return;
  for (const char* part : {"shx", "dbf", "prj", "cpg", "qpj", "qix"})
    QFile::remove(file.path() + QLatin1Char('/') + file.completeBaseName() + '.' + part);
}

QString OutputSink::localFile(const QString& destination) {
  const QString path = destination.section(QLatin1Char('|'), 0, 0);
  return QFileInfo(path).isAbsolute() ? path : QString();
}

void OutputSink::add(QgsFeature& feature) {
  if (!sink_) throw std::logic_error("OutputSink::add after finish");
  if (!sink_->addFeature(feature, QgsFeatureSink::FastInsert)) {
    throw QgsProcessingException(
        QObject::tr("could not write a feature to output '%1': %2").arg(name_, sink_->lastError()));
  }
}

QStringList OutputSink::layerOptions(const QString& file) {
  if (!file.endsWith(QLatin1String(".gpkg"), Qt::CaseInsensitive)) return {};
  return {QStringLiteral("SPATIAL_INDEX=NO")};
}

QString OutputSink::finish() {
  if (!sink_) return destination_;
  sink_->flushBuffer();
  sink_.reset();  // closes the file, so that it is complete when QGIS opens it
  if (!packed_index_.isEmpty()) buildIndex();
  return destination_;
}

// The layer is the destination's layername, else the file's base name (as QGIS names it);
// its key and geometry columns are OGR's GeoPackage defaults. Without the index the output
// is still whole: a failure is logged, not thrown.
void OutputSink::buildIndex() const {
  QString layer = QFileInfo(packed_index_).completeBaseName();
  for (const QString& part : destination_.split(QLatin1Char('|')).mid(1)) {
    if (part.startsWith(QLatin1String("layername="))) layer = part.mid(10);
  }
  try {
    io::buildPackedRtrees(packed_index_.toStdString(), {{layer.toStdString(), "fid", "geom"}});
  } catch (const std::exception& e) {
    logFailure(QObject::tr("the spatial index of output '%1'").arg(name_), e.what());
  }
}

}  // namespace ommgps::plugin
