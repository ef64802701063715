#include "processing/table_fields.hpp"

namespace ommgps::plugin {

namespace {

QVariant::Type variantType(io::FieldType type) {
  switch (type) {
    case io::FieldType::kReal:
      return QVariant::Double;
    case io::FieldType::kInteger:
      return QVariant::LongLong;
    case io::FieldType::kString:
    case io::FieldType::kTime:
      break;
  }
  return QVariant::String;
}

QVariant variant(const io::FieldValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return *d;
  if (const auto* n = std::get_if<std::int64_t>(&value)) return static_cast<qlonglong>(*n);
  if (const auto* s = std::get_if<std::string>(&value)) return QString::fromStdString(*s);
  return QVariant();
}

}  // namespace

QgsFields qgsFields(const std::vector<io::FieldDef>& fields) {
  QgsFields out;
  for (const io::FieldDef& f : fields) {
    out.append(QgsField(QString::fromStdString(f.name), variantType(f.type)));
  }
  return out;
}

QgsFeature tableFeature(const QgsFields& fields, const std::vector<io::FieldValue>& values,
                        const QgsGeometry& geometry) {
  QgsFeature feature(fields);
  setTableRow(feature, values, geometry);
  return feature;
}

void setTableRow(QgsFeature& feature, const std::vector<io::FieldValue>& values,
                 const QgsGeometry& geometry) {
  QgsAttributes attributes;
  attributes.reserve(static_cast<int>(values.size()));
  for (const io::FieldValue& v : values) attributes.append(variant(v));
  feature.setAttributes(attributes);
  feature.setGeometry(geometry);
}

}  // namespace ommgps::plugin
