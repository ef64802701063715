#include "processing/output_sink.hpp"

#include <qgsexception.h>

#include <QObject>
#include <stdexcept>

namespace ommgps::plugin {

OutputSink::OutputSink(std::unique_ptr<QgsFeatureSink> sink, QString destination, QString name,
                       QgsFields fields)
    : sink_(std::move(sink)),
      destination_(std::move(destination)),
      name_(std::move(name)),
      fields_(std::move(fields)) {}

OutputSink::OutputSink(OutputSink&&) noexcept = default;
OutputSink::~OutputSink() = default;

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
