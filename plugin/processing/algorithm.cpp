#include "processing/algorithm.hpp"

#include <qgsapplication.h>

#include "plugin_metadata.hpp"
#include "processing/exception_boundary.hpp"

namespace ommgps::plugin {

namespace {
const char* const kCitation =
    "Taylor, G., Brunsdon, C., Li, J., Olden, A., Steup, D. and Winter, M. (2006). GPS "
    "accuracy estimation using map matching techniques: applied to vehicle positioning and "
    "odometer calibration. <i>Computers, Environment and Urban Systems</i> 30.";
}  // namespace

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
  return html + QStringLiteral("</dl><h3>%1</h3><p>%2</p>")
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

QVariantMap Algorithm::processAlgorithm(const QVariantMap& parameters,
                                        QgsProcessingContext& context,
                                        QgsProcessingFeedback* feedback) {
  return guarded([&] { return run(parameters, context, feedback); });
}

}  // namespace ommgps::plugin
