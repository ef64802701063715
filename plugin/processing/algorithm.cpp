#include "processing/algorithm.hpp"

#include <qgsapplication.h>
#include <qgsprocessingparameters.h>

#include <QCoreApplication>
#include <QFileInfo>

#include "plugin_metadata.hpp"
#include "processing/exception_boundary.hpp"

namespace ommgps::plugin {

namespace {
const char* const kCitation =
    "Taylor, G., Brunsdon, C., Li, J., Olden, A., Steup, D. and Winter, M. (2006). GPS "
    "accuracy estimation using map matching techniques: applied to vehicle positioning and "
    "odometer calibration. <i>Computers, Environment and Urban Systems</i> 30.";
// Indexed by Group.
struct GroupNames {
  const char* id;
  const char* name;
};
constexpr GroupNames kGroups[] = {{"route", QT_TRANSLATE_NOOP("ommgps", "Route")},
                                  {"positioning", QT_TRANSLATE_NOOP("ommgps", "Positioning")},
                                  {"evaluation", QT_TRANSLATE_NOOP("ommgps", "Evaluation")},
                                  {"simulation", QT_TRANSLATE_NOOP("ommgps", "Simulation")}};

}  // namespace

QString Algorithm::name() const {
  return QString::fromLatin1(identity_.name);
}

QString Algorithm::displayName() const {
  return QCoreApplication::translate("ommgps", identity_.display_name);
}

QStringList Algorithm::tags() const {
  return QCoreApplication::translate("ommgps", identity_.tags).split(',');
}

QString Algorithm::group() const {
  return QCoreApplication::translate("ommgps", kGroups[static_cast<int>(identity_.group)].name);
}

QString Algorithm::groupId() const {
  return QString::fromLatin1(kGroups[static_cast<int>(identity_.group)].id);
}

QIcon Algorithm::icon() const {
  return QIcon(svgIconPath());
}

QString Algorithm::svgIconPath() const {
  return QString::fromUtf8(metadata::kIconResource);
}

QString Algorithm::shortHelpString() const {
  QString html = helpSummary() + QStringLiteral("<h3>%1</h3><dl>").arg(QObject::tr("Parameters"));
  for (const QgsProcessingParameterDefinition* p : parameterDefinitions()) {
    const bool advanced = p->flags() & QgsProcessingParameterDefinition::FlagAdvanced;
    html +=
        QStringLiteral("<dt><b>%1</b>%2</dt><dd>%3</dd>")
            .arg(p->description(), advanced ? QObject::tr(" (advanced)") : QString(), p->help());
  }
  html += QStringLiteral("</dl>");
  QStringList values;  // outputs that are not layers or files: numbers models can chain
  for (const QgsProcessingOutputDefinition* o : outputDefinitions()) {
    if (!parameterDefinition(o->name())) values << o->description();
  }
  if (!values.isEmpty()) {
    html +=
        QStringLiteral("<h3>%1</h3><p>%2</p>").arg(QObject::tr("Other outputs"), values.join(", "));
  }
  return html + QStringLiteral("<h3>%1</h3><p>%2</p>")
                    .arg(QObject::tr("Reference"), QString::fromUtf8(kCitation));
}

void Algorithm::addDocumented(QgsProcessingParameterDefinition* parameter, const QString& help,
                              bool advanced) {
  parameter->setHelp(help);
  if (advanced) {
    parameter->setFlags(parameter->flags() | QgsProcessingParameterDefinition::FlagAdvanced);
  }
  addParameter(parameter);
}

void Algorithm::addRouteParameters(const QString& input_help, bool optional) {
  addDocumented(new QgsProcessingParameterFeatureSource(
                    QStringLiteral("INPUT"), QObject::tr("Route centre-line"),
                    {QgsProcessing::TypeVectorLine}, QVariant(), optional),
                input_help);
  addDocumented(
      new QgsProcessingParameterBoolean(
          QStringLiteral("REVERSE"), QObject::tr("Travel against the digitised direction"), false),
      QObject::tr("Tick when the vehicle travels from the last vertex to the first."));
}

void Algorithm::addDtmParameter(const QString& help) {
  addDocumented(new QgsProcessingParameterRasterLayer(
                    QStringLiteral("DTM"), QObject::tr("DTM (ground heights)"), QVariant(), true),
                help);
}

std::unique_ptr<QgsProcessingFeatureSource> Algorithm::requiredSource(
    const QVariantMap& parameters, const QString& name, QgsProcessingContext& context) const {
  std::unique_ptr<QgsProcessingFeatureSource> source(parameterAsSource(parameters, name, context));
  if (!source) throw QgsProcessingException(invalidSourceError(parameters, name));
  return source;
}

OutputSink Algorithm::createSink(const QVariantMap& parameters, const QString& name,
                                 QgsProcessingContext& context, const QgsFields& fields,
                                 QgsWkbTypes::Type geometry,
                                 const QgsCoordinateReferenceSystem& crs) const {
  // A file that is there before the sink is the user's: it is never deleted.
  const QString file = OutputSink::localFile(parameterAsOutputLayer(parameters, name, context));
  const bool existed = !file.isEmpty() && QFileInfo::exists(file);
  const QStringList layer_options =
      geometry == QgsWkbTypes::NoGeometry ? QStringList() : OutputSink::layerOptions(file);
  QString destination;
  std::unique_ptr<QgsFeatureSink> sink(parameterAsSink(
      parameters, name, context, destination, fields, geometry, crs, {}, {}, {}, layer_options));
  if (!sink) throw QgsProcessingException(invalidSinkError(parameters, name));
  const QString created = OutputSink::localFile(destination);
  // The options reached the file only where the destination is the file asked for.
  const bool unindexed = !layer_options.isEmpty() && created == file;
  return OutputSink(std::move(sink), destination, name, fields,
                    existed || !QFileInfo::exists(created) ? QString() : created,
                    unindexed ? created : QString());
}

QVariantMap Algorithm::processAlgorithm(const QVariantMap& parameters,
                                        QgsProcessingContext& context,
                                        QgsProcessingFeedback* feedback) {
  return guarded([&] { return run(parameters, context, feedback); });
}

}  // namespace ommgps::plugin
