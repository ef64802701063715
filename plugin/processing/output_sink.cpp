#include "processing/output_sink.hpp"

#include <qgsexception.h>

#include <QFile>
#include <QFileInfo>
#include <QObject>
#include <stdexcept>

namespace ommgps::plugin {

OutputSink::OutputSink(std::unique_ptr<QgsFeatureSink> sink, QString destination, QString name,
                       QgsFields fields, QString created_file)
    : sink_(std::move(sink)),
      destination_(std::move(destination)),
      name_(std::move(name)),
      fields_(std::move(fields)),
      created_file_(std::move(created_file)) {}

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

QString OutputSink::finish() {
  if (sink_) sink_->flushBuffer();
  sink_.reset();  // closes the file, so that it is complete when QGIS opens it
  return destination_;
}

}  // namespace ommgps::plugin
