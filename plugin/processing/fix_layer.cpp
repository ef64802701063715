#include "ommgps/core/input_error.hpp"

#include "processing/fix_layer.hpp"

#include <qgsfeatureiterator.h>
#include <qgsfeaturesource.h>
#include <qgsprocessingutils.h>

#include <memory>

#include "processing/feedback_progress.hpp"

namespace ommgps::plugin {

namespace {

// The optional fields FixLayerReader looks for by name, besides the time.
const char* const kFixFields[] = {"sat", "nsat", "hdop", "pdop"};

std::string layerName(const QgsFeatureSource& source) {
  return QStringLiteral("layer '%1'").arg(source.sourceName()).toStdString();
}

QgsFields fixFields(const QgsFields& in, const QString& time_field, const std::string& where) {
  const int time = in.lookupField(time_field);
  if (time < 0) {
    throw InputError(where, "has no field '" + time_field.toStdString() +
                                "': choose the field holding the fix times (FIX_TIME_FIELD)");
  }
  QgsFields out;
  out.append(in.at(time));
  for (const char* name : kFixFields) {
    const int i = in.lookupField(QString::fromLatin1(name));
    if (i >= 0 && i != time) out.append(in.at(i));
  }
  return out;
}

}  // namespace

void writeFixesForReader(QgsFeatureSource& source, const QString& time_field, const QString& path,
                         QgsProcessingContext& context, FeedbackProgress& progress) {
  const std::string where = layerName(source);
  if (!source.sourceCrs().isValid()) {
    throw InputError(where, "has no CRS: set the layer's CRS so the fixes can be located");
  }
  if (QgsWkbTypes::geometryType(source.wkbType()) != QgsWkbTypes::PointGeometry ||
      QgsWkbTypes::isMultiType(source.wkbType())) {
    throw InputError(where, "is not a (single) point layer: expected one point per GPS fix");
  }
  const QgsFields fields = fixFields(source.fields(), time_field, where);
  QString destination = path;
  std::unique_ptr<QgsFeatureSink> sink(QgsProcessingUtils::createFeatureSink(
      destination, context, fields, source.wkbType(), source.sourceCrs()));
  if (!sink) throw InputError(where, "could not be copied to " + path.toStdString());
  QStringList names;
  for (const QgsField& f : fields) names << f.name();
  QgsFeatureIterator it =
      source.getFeatures(QgsFeatureRequest().setSubsetOfAttributes(names, source.fields()));
  const long long total = source.featureCount();
  long long done = 0;
  for (QgsFeature in; it.nextFeature(in);) {
    progress.step(++done, total);
    QgsFeature out(fields);
    for (const QgsField& f : fields) out.setAttribute(f.name(), in.attribute(f.name()));
    if (in.hasGeometry()) out.setGeometry(QgsGeometry(in.geometry().constGet()->clone()));
    if (!sink->addFeature(out, QgsFeatureSink::FastInsert)) {
      throw InputError(where,
                       "could not be copied for reading: " + sink->lastError().toStdString());
    }
  }
  sink.reset();  // closes the file for the reader
  if (done == 0) {
    throw InputError(where,
                     "has no features (or none is selected, where 'selected features "
                     "only' is ticked)");
  }
}

}  // namespace ommgps::plugin
