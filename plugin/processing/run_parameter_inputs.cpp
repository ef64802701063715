#include "ommgps/core/input_error.hpp"

#include "processing/run_parameter_inputs.hpp"

#include <qgsprocessingalgorithm.h>

#include <cmath>

namespace ommgps::plugin {

namespace {

// The parameters the main form shows: where the paper's bus and street differ from another
// user's (offset of the bus line, antenna height, satellites) and the matching criteria 1-3.
const char* const kMainForm[] = {
    "offset_m",           "antenna_height_m",     "systems",
    "elevation_mask_deg", "max_distance_error_m", "max_bearing_error_deg",
    "cdop_resid_max_m"};

bool isAdvanced(const std::string& name) {
  for (const char* n : kMainForm) {
    if (name == n) return false;
  }
  return true;
}

QStringList choices(const io::ParameterInfo& info) {
  return QString::fromStdString(info.unit).split('|');
}

bool isChoice(const io::ParameterInfo& info) {
  return info.unit.find('|') != std::string::npos;
}

bool isBoolean(const io::ParameterInfo& info) {
  return info.unit == "true|false";
}

bool isNumber(const io::ParameterInfo& info) {
  bool ok = false;
  const double v = QString::fromStdString(info.default_value).toDouble(&ok);
  return ok && std::isfinite(v);
}

QgsProcessingParameterDefinition* definitionFor(const io::ParameterInfo& info) {
  const QString name = processingName(info);
  const QString label = QString::fromStdString(
      info.name + (info.unit.empty() || isChoice(info) ? std::string() : " (" + info.unit + ")"));
  const QString value = QString::fromStdString(info.default_value);
  if (isBoolean(info)) {
    return new QgsProcessingParameterBoolean(name, label, value == QLatin1String("true"));
  }
  if (isChoice(info)) {
    auto* e = new QgsProcessingParameterEnum(name, label, choices(info), false, value);
    e->setUsesStaticStrings(true);  // qgis_process and models pass the choice's name
    return e;
  }
  if (isNumber(info)) {
    return new QgsProcessingParameterNumber(name, label, QgsProcessingParameterNumber::Double,
                                            value.toDouble());
  }
  return new QgsProcessingParameterString(name, label, value);
}

// The Processing value as the text the registry parses.
std::string registryText(const io::ParameterInfo& info,
                         const QgsProcessingParameterDefinition* definition,
                         const QVariantMap& parameters, QgsProcessingContext& context) {
  if (isBoolean(info)) {
    return QgsProcessingParameters::parameterAsBool(definition, parameters, context) ? "true"
                                                                                     : "false";
  }
  if (isChoice(info)) {
    return QgsProcessingParameters::parameterAsEnumString(definition, parameters, context)
        .toStdString();
  }
  if (isNumber(info)) {
    const double v = QgsProcessingParameters::parameterAsDouble(definition, parameters, context);
    return QString::number(v, 'g', 17).toStdString();
  }
  return QgsProcessingParameters::parameterAsString(definition, parameters, context).toStdString();
}

}  // namespace

QString processingName(const io::ParameterInfo& info) {
  return QString::fromStdString(info.group + "_" + info.name).toUpper();
}

std::vector<RunParameterInput> runParameterInputs(const io::ParameterRegistry& registry,
                                                  const ParameterFilter& keep) {
  std::vector<RunParameterInput> out;
  for (const io::ParameterInfo& info : registry.parameters()) {
    if (keep && !keep(info)) continue;
    std::unique_ptr<QgsProcessingParameterDefinition> d(definitionFor(info));
    d->setHelp(QObject::tr("%1 [%2 %3; default %4]")
                   .arg(QString::fromStdString(info.meaning), QString::fromStdString(info.group),
                        QString::fromStdString(info.name),
                        QString::fromStdString(info.default_value)));
    out.push_back({std::move(d), isAdvanced(info.name)});
  }
  return out;
}

io::RunParameters runParametersFrom(const io::ParameterRegistry& registry,
                                    const QVariantMap& parameters,
                                    const QgsProcessingAlgorithm& algorithm,
                                    QgsProcessingContext& context) {
  io::RunParameters p;
  for (const io::ParameterInfo& info : registry.parameters()) {
    const QString name = processingName(info);
    const QgsProcessingParameterDefinition* definition = algorithm.parameterDefinition(name);
    const QVariant value = parameters.value(name);
    if (!definition || !value.isValid() || value.isNull()) continue;  // the registry's default
    const std::string text = registryText(info, definition, parameters, context);
    try {
      registry.set(p, info.name, text);
    } catch (const InputError& e) {
      throw InputError("parameter " + name.toStdString(), e.what());
    }
  }
  return p;
}

}  // namespace ommgps::plugin
