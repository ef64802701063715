#pragma once
// Every parameter of libommgps's io::ParameterRegistry (`ommgps params`) as a Processing
// parameter, so dialogs, batches, models and qgis_process can set each one. The naming rule
// (documented in the algorithm's help): the registry's group and name joined by "_" and
// upper-cased, e.g. matching / gate_dist_m -> MATCHING_GATE_DIST_M. true|false becomes a
// checkbox, a|b|c a choice, a number a number field, anything else (systems, "inf") text.

// libommgps first: Qt's `signals` macro would rewrite a gnss member of that name.
#include "ommgps/io/run_parameters.hpp"

#include <qgsprocessingcontext.h>
#include <qgsprocessingparameters.h>

#include <functional>
#include <memory>
#include <vector>

namespace ommgps::plugin {

struct RunParameterInput {
  std::unique_ptr<QgsProcessingParameterDefinition> definition;  // help text set
  bool advanced;  // all but the few users tune (offset, mask, antenna, criteria 1-3)
};

QString processingName(const io::ParameterInfo& info);

// All of them, or those `keep` selects (e.g. the group "eval").
using ParameterFilter = std::function<bool(const io::ParameterInfo&)>;
std::vector<RunParameterInput> runParameterInputs(const io::ParameterRegistry& registry,
                                                  const ParameterFilter& keep = nullptr);

// The run parameters with every registry parameter the algorithm has and `parameters`
// gives applied; the others keep the registry's defaults.
// InputError naming the Processing parameter for a value the registry refuses.
io::RunParameters runParametersFrom(const io::ParameterRegistry& registry,
                                    const QVariantMap& parameters,
                                    const QgsProcessingAlgorithm& algorithm,
                                    QgsProcessingContext& context);

}  // namespace ommgps::plugin
