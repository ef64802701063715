// The provider's algorithms chained in a graphical model, as the Processing modeler builds
// one: "Simulate trip" feeds its file outputs into "Match trip to route (OMMGPS)", whose
// positions are the model's output. The model must give what the two algorithms give when
// run one after the other by hand.

#include <gtest/gtest.h>
#include <qgsapplication.h>
#include <qgsprocessingmodelalgorithm.h>
#include <qgsprocessingmodelchildalgorithm.h>
#include <qgsprocessingmodelchildparametersource.h>
#include <qgsprocessingmodeloutput.h>
#include <qgsprocessingmodelparameter.h>
#include <qgsprocessingparameters.h>
#include <qgsprocessingregistry.h>
#include <qgsproject.h>

#include <map>

#include "../../test_support.hpp"
#include "processing_harness.hpp"

namespace {

using Source = QgsProcessingModelChildParameterSource;

const QString kRoute =
    QString::fromStdString((ommgps::test::sourceDir() / "data" / "sample-route.geojson").string());

// A child as the modeler's dialog makes it: the given sources, and every other input at
// its default value (the dialog fills them in; a model without them does not validate).
QgsProcessingModelChildAlgorithm child(const QString& id, const QString& algorithm,
                                       const std::map<QString, Source>& sources) {
  QgsProcessingModelChildAlgorithm c(algorithm);
  c.setChildId(id);
  for (const auto& [name, source] : sources) c.addParameterSources(name, {source});
  const QgsProcessingAlgorithm* a = QgsApplication::processingRegistry()->algorithmById(algorithm);
  for (const QgsProcessingParameterDefinition* d : a->parameterDefinitions()) {
    if (!d->isDestination() && !c.parameterSources().contains(d->name())) {
      c.addParameterSources(d->name(), {Source::fromStaticValue(d->defaultValue())});
    }
  }
  return c;
}

// route (model input) -> Simulate trip (seed 3, into `folder`) -> Match trip -> positions
// and the satellites table (an optional output, asked for by the model).
std::unique_ptr<QgsProcessingModelAlgorithm> simulateThenMatch(const QString& folder) {
  auto model = std::make_unique<QgsProcessingModelAlgorithm>("simulate and match", "tests");
  model->addModelParameter(new QgsProcessingParameterVectorLayer("route", "Route"),
                           QgsProcessingModelParameter("route"));
  QgsProcessingModelChildAlgorithm sim =
      child("sim", "ommgps:simulatetrip",
            {{"INPUT", Source::fromModelParameter("route")},
             {"SEED", Source::fromStaticValue(3)},
             {"OUTPUT_FOLDER", Source::fromStaticValue(folder)}});
  model->addChildAlgorithm(sim);  // the model keeps a copy
  QgsProcessingModelChildAlgorithm match =
      child("match", "ommgps:matchtrip",
            {{"INPUT", Source::fromModelParameter("route")},
             {"DTM", Source::fromChildOutput("sim", "DTM_FILE")},
             {"OBSERVATIONS", Source::fromChildOutput("sim", "OBSERVATIONS")},
             {"NAVIGATION", Source::fromChildOutput("sim", "NAVIGATION")},
             {"ODOMETER", Source::fromChildOutput("sim", "ODOMETER")},
             {"PULSES_PER_METRE", Source::fromStaticValue(4.0)},
             {"RAW_FIXES", Source::fromStaticValue(QStringLiteral("TEMPORARY_OUTPUT"))}});
  QgsProcessingModelOutput positions("positions");
  positions.setChildId("match");
  positions.setChildOutputName("OUTPUT");
  QgsProcessingModelOutput satellites("satellites");
  satellites.setChildId("match");
  satellites.setChildOutputName("SATELLITES");
  match.setModelOutputs({{"positions", positions}, {"satellites", satellites}});
  model->addChildAlgorithm(match);
  model->updateDestinationParameters();
  return model;
}

// Features by source ("gps", "odometer", "none") of an output layer.
std::map<QString, long> sources(const QVariant& output) {
  std::map<QString, long> n;
  const auto layer = ommgps::test::openOutput(output);
  if (!layer) return n;
  QgsFeatureIterator it = layer->getFeatures();
  for (QgsFeature f; it.nextFeature(f);) ++n[f.attribute("source").toString()];
  return n;
}

TEST(ProcessingModel, SimulateTripFeedsMatchTripAsRunningThemByHand) {
  const auto work = ommgps::test::scratchDir("plugin-model");
  const auto path = [&](const char* name) {
    return QString::fromStdString((work / name).string());
  };
  const auto sim = ommgps::test::runAlgorithm(
      "simulatetrip", {{"INPUT", kRoute}, {"SEED", 3}, {"OUTPUT_FOLDER", path("hand")}});
  ASSERT_TRUE(sim.ok) << sim.errors.toStdString();
  const auto hand = ommgps::test::runAlgorithm(
      "matchtrip", {{"INPUT", kRoute},
                    {"DTM", sim.outputs["DTM_FILE"]},
                    {"OBSERVATIONS", sim.outputs["OBSERVATIONS"]},
                    {"NAVIGATION", QStringList{sim.outputs["NAVIGATION"].toString()}},
                    {"ODOMETER", sim.outputs["ODOMETER"]},
                    {"PULSES_PER_METRE", 4.0},
                    {"OUTPUT", path("hand.gpkg")},
                    {"RAW_FIXES", QStringLiteral("TEMPORARY_OUTPUT")},
                    {"SATELLITES", path("hand_satellites.gpkg")}});
  ASSERT_TRUE(hand.ok) << hand.errors.toStdString();

  const auto model = simulateThenMatch(path("model"));
  QStringList problems;
  ASSERT_TRUE(model->validate(problems)) << problems.join("; ").toStdString();
  QgsProcessingContext context;
  context.setProject(QgsProject::instance());
  ommgps::test::RecordingFeedback feedback;
  bool ok = false;
  const QVariantMap out = model->run({{"route", kRoute},
                                      {"match:positions", path("model.gpkg")},
                                      {"match:satellites", path("model_satellites.gpkg")}},
                                     context, &feedback, &ok);
  ASSERT_TRUE(ok) << feedback.errors.toStdString();

  const auto by_hand = sources(hand.outputs["OUTPUT"]);
  ASSERT_EQ(by_hand.at("gps"), hand.outputs["GPS_EPOCHS"].toLongLong());
  EXPECT_EQ(sources(out.value("match:positions")), by_hand);
  const auto hand_satellites = ommgps::test::openOutput(hand.outputs["SATELLITES"]);
  const auto model_satellites = ommgps::test::openOutput(out.value("match:satellites"));
  ASSERT_TRUE(hand_satellites && model_satellites);
  EXPECT_GT(hand_satellites->featureCount(), 0);
  EXPECT_EQ(model_satellites->featureCount(), hand_satellites->featureCount());
}

}  // namespace
