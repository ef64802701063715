// The QML styles of the outputs: each one valid for its field, saved into GeoPackage outputs
// (so headless results open styled), and applied by the post-processor in the desktop.

#include <gtest/gtest.h>
#include <qgscategorizedsymbolrenderer.h>
#include <qgsgraduatedsymbolrenderer.h>
#include <qgslinesymbollayer.h>
#include <qgsproject.h>
#include <qgssinglesymbolrenderer.h>
#include <qgssymbol.h>

#include <set>

#include "../../test_support.hpp"
#include "processing/output_style.hpp"
#include "processing_harness.hpp"

namespace {

using ommgps::plugin::OutputStyle;

std::set<QString> categoryValues(const QgsFeatureRenderer* renderer, const QString& field) {
  const auto* c = dynamic_cast<const QgsCategorizedSymbolRenderer*>(renderer);
  EXPECT_NE(c, nullptr);
  if (!c) return {};
  EXPECT_EQ(c->classAttribute(), field);
  std::set<QString> values;
  for (const QgsRendererCategory& category : c->categories())
    values.insert(category.value().toString());
  return values;
}

// The route style is told apart from QGIS's default line by its arrowheads (a marker line).
bool hasDirectionArrows(const QgsFeatureRenderer* renderer) {
  const auto* single = dynamic_cast<const QgsSingleSymbolRenderer*>(renderer);
  if (!single || !single->symbol()) return false;
  for (int i = 0; i < single->symbol()->symbolLayerCount(); ++i) {
    if (dynamic_cast<const QgsMarkerLineSymbolLayer*>(single->symbol()->symbolLayer(i)))
      return true;
  }
  return false;
}

QgsVectorLayer memoryLayer(const QString& uri) {
  return QgsVectorLayer(uri, QStringLiteral("styled"), QStringLiteral("memory"));
}

TEST(OutputStyle, PositionsAreCategorisedBySource) {
  QgsVectorLayer layer = memoryLayer("Point?crs=EPSG:27700&field=source:string");
  QString error;
  ASSERT_TRUE(ommgps::plugin::applyStyle(layer, OutputStyle::kPositions, &error))
      << error.toStdString();
  EXPECT_EQ(categoryValues(layer.renderer(), "source"),
            (std::set<QString>{"gps", "odometer", "none"}));
}

TEST(OutputStyle, RawFixesAreCategorisedByAcceptance) {
  QgsVectorLayer layer = memoryLayer("Point?crs=EPSG:27700&field=accepted:integer");
  ASSERT_TRUE(ommgps::plugin::applyStyle(layer, OutputStyle::kRawFixes));
  EXPECT_EQ(categoryValues(layer.renderer(), "accepted"), (std::set<QString>{"0", "1"}));
}

TEST(OutputStyle, BeaconErrorsAreGraduatedInMetresWithoutGaps) {
  QgsVectorLayer layer = memoryLayer("Point?crs=EPSG:27700&field=error_m:double");
  ASSERT_TRUE(ommgps::plugin::applyStyle(layer, OutputStyle::kBeaconErrors));
  const auto* g = dynamic_cast<const QgsGraduatedSymbolRenderer*>(layer.renderer());
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->classAttribute().toStdString(), "error_m");
  const QgsRangeList& ranges = g->ranges();
  ASSERT_GE(ranges.size(), 3);
  EXPECT_DOUBLE_EQ(ranges.front().lowerValue(), 0.0);
  for (int i = 1; i < ranges.size(); ++i) {
    EXPECT_DOUBLE_EQ(ranges[i].lowerValue(), ranges[i - 1].upperValue());
  }
  EXPECT_GE(ranges.back().upperValue(), 1000.0);  // the paper's GPS-only errors exceed 100 m
  // A 7.3 m error (between the paper's OMMGPS means) falls in exactly one class.
  int classes = 0;
  for (const QgsRendererRange& r : ranges) classes += r.lowerValue() <= 7.3 && 7.3 < r.upperValue();
  EXPECT_EQ(classes, 1);
}

class StyledOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    route_ = ommgps::test::addMemoryLayer("LineString?crs=EPSG:27700",
                                          {"LineString(530000 180000, 530100 180000)"});
  }
  void TearDown() override { QgsProject::instance()->removeAllMapLayers(); }
  QgsVectorLayer* route_ = nullptr;
};

TEST_F(StyledOutput, GeoPackageOutputOpensStyledWithoutTheDesktop) {
  const auto gpkg = ommgps::test::scratchDir("plugin-style-gpkg") / "route.gpkg";
  const auto run = ommgps::test::runAlgorithm(
      "buildoffsetroute",
      {{"INPUT", route_->id()}, {"OUTPUT", QString::fromStdString(gpkg.string())}});
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  // A fresh layer, as QGIS opens a file: its default style comes from layer_styles.
  QgsVectorLayer reopened(QString::fromStdString(gpkg.string()), "reopened", "ogr");
  ASSERT_TRUE(reopened.isValid());
  EXPECT_TRUE(hasDirectionArrows(reopened.renderer()));
  QStringList ids, names, descriptions;
  QString error;
  EXPECT_EQ(reopened.listStylesInDatabase(ids, names, descriptions, error), 1)
      << error.toStdString();
  EXPECT_TRUE(names.contains("ommgps"));
}

TEST_F(StyledOutput, PostProcessorStylesTheLayerTheDesktopLoads) {
  QgsProcessingContext context;
  context.setProject(QgsProject::instance());
  // As the algorithm dialog asks: a temporary layer to be loaded into the project.
  QgsProcessingOutputLayerDefinition output(QStringLiteral("memory:"), QgsProject::instance());
  const auto run = ommgps::test::runAlgorithm(
      "buildoffsetroute", {{"INPUT", route_->id()}, {"OUTPUT", QVariant::fromValue(output)}},
      context, nullptr);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const QString id = run.outputs["OUTPUT"].toString();
  ASSERT_TRUE(context.willLoadLayerOnCompletion(id));
  QgsProcessingLayerPostProcessorInterface* post =
      context.layerToLoadOnCompletionDetails(id).postProcessor();
  ASSERT_NE(post, nullptr);
  auto* layer = qobject_cast<QgsVectorLayer*>(context.getMapLayer(id));
  ASSERT_NE(layer, nullptr);
  EXPECT_FALSE(hasDirectionArrows(layer->renderer()));  // QGIS's default until post-processed
  QgsProcessingFeedback feedback;
  post->postProcessLayer(layer, context, &feedback);
  EXPECT_TRUE(hasDirectionArrows(layer->renderer()));
}

}  // namespace
