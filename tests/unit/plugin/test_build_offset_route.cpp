// "Build offset route" against hand-computed offsets, chainages and 3D lengths on a plane
// DTM, against libommgps's own geo::offsetLeft / geo::Route, and on the inputs QGIS users
// get wrong (selection, geographic or feet CRS, cancel).

#include <gtest/gtest.h>
#include <qgsapplication.h>
#include <qgslinestring.h>
#include <qgsprocessingalgrunnertask.h>
#include <qgsprocessingparameters.h>
#include <qgsprocessingregistry.h>
#include <qgsproject.h>
#include <qgstaskmanager.h>

#include <QEventLoop>
#include <cmath>

#include "../../test_support.hpp"
#include "ommgps/geo/polyline.hpp"
#include "ommgps/geo/route.hpp"
#include "processing_harness.hpp"

namespace {

using ommgps::test::RecordingFeedback;
using ommgps::test::runAlgorithm;

const QString kEastThenNorth = "LineString(530000 180000, 530100 180000, 530100 180100)";

struct Segment {
  double x0, y0, x1, y1, chainage_2d, chainage_3d, length_2d, length_3d;
  QVariant height_start, height_end;
};

std::vector<Segment> readSegments(const QVariant& output) {
  std::vector<Segment> out;
  auto layer = ommgps::test::openOutput(output);
  if (!layer) return out;
  QgsFeatureIterator it = layer->getFeatures(QgsFeatureRequest().addOrderBy("segment"));
  for (QgsFeature f; it.nextFeature(f);) {
    const QgsPolylineXY line = f.geometry().asPolyline();
    out.push_back({line.front().x(), line.front().y(), line.back().x(), line.back().y(),
                   f.attribute("chainage_2d").toDouble(), f.attribute("chainage_3d").toDouble(),
                   f.attribute("length_2d").toDouble(), f.attribute("length_3d").toDouble(),
                   f.attribute("height_start"), f.attribute("height_end")});
  }
  return out;
}

class BuildOffsetRouteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ommgps::test::scratchDir(
        "plugin-offset-" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  void TearDown() override { QgsProject::instance()->removeAllMapLayers(); }

  QVariantMap parameters(const QVariant& input, double offset) const {
    return {{"INPUT", input},
            {"OFFSET", offset},
            {"OUTPUT", QString::fromStdString((dir_ / "offset.gpkg").string())}};
  }

  std::filesystem::path dir_;
};

// The route line's vertices, in order, as the segments' start points and the last end point.
void expectVertices(const std::vector<Segment>& s, const std::vector<ommgps::Vec2>& expected) {
  ASSERT_EQ(s.size() + 1, expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const bool last = k == s.size();
    EXPECT_NEAR(last ? s[k - 1].x1 : s[k].x0, expected[k].x(), 1e-6) << "vertex " << k;
    EXPECT_NEAR(last ? s[k - 1].y1 : s[k].y0, expected[k].y(), 1e-6) << "vertex " << k;
  }
}

TEST_F(BuildOffsetRouteTest, OffsetsLeftOfTravelWithHandComputedChainage) {
  QgsVectorLayer* route =
      ommgps::test::addMemoryLayer("LineString?crs=EPSG:27700", {kEastThenNorth});
  const auto run = runAlgorithm("buildoffsetroute", parameters(route->id(), 5.0));
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const auto s = readSegments(run.outputs["OUTPUT"]);
  // East then north: the left side is north of the first leg, west of the second.
  expectVertices(s, {{530000, 180005}, {530095, 180005}, {530095, 180100}});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].length_2d, 95.0, 1e-6);
  EXPECT_NEAR(s[1].chainage_2d, 95.0, 1e-6);
  EXPECT_NEAR(s[1].length_2d, 95.0, 1e-6);
  EXPECT_NEAR(s[1].length_3d, 95.0, 1e-6);  // no DTM: 3D is 2D
  EXPECT_TRUE(s[0].height_start.isNull());
  EXPECT_NEAR(run.outputs["LENGTH_2D"].toDouble(), 190.0, 1e-6);
  EXPECT_NEAR(run.outputs["LENGTH_3D"].toDouble(), 190.0, 1e-6);
}

TEST_F(BuildOffsetRouteTest, NegativeOffsetIsRightOfTravelAndMatchesLibommgps) {
  QgsVectorLayer* route =
      ommgps::test::addMemoryLayer("LineString?crs=EPSG:27700", {kEastThenNorth});
  const auto run = runAlgorithm("buildoffsetroute", parameters(route->id(), -5.0));
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const auto s = readSegments(run.outputs["OUTPUT"]);
  const ommgps::geo::Route expected(
      ommgps::geo::offsetLeft({{530000, 180000}, {530100, 180000}, {530100, 180100}}, -5.0));
  expectVertices(s, expected.vertices());
  expectVertices(s, {{530000, 179995}, {530105, 179995}, {530105, 180100}});
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_NEAR(s[k].chainage_2d, expected.chainage2d(k), 1e-9);
  }
  EXPECT_NEAR(run.outputs["LENGTH_2D"].toDouble(), 210.0, 1e-6);
}

TEST_F(BuildOffsetRouteTest, ReverseTravelsFromTheLastVertex) {
  QgsVectorLayer* route =
      ommgps::test::addMemoryLayer("LineString?crs=EPSG:27700", {kEastThenNorth});
  auto p = parameters(route->id(), 5.0);
  p["REVERSE"] = true;
  const auto run = runAlgorithm("buildoffsetroute", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  // South then west: the left side is east of the first leg, south of the second.
  expectVertices(readSegments(run.outputs["OUTPUT"]),
                 {{530105, 180100}, {530105, 179995}, {530000, 179995}});
  EXPECT_NEAR(run.outputs["LENGTH_2D"].toDouble(), 210.0, 1e-6);
}

TEST_F(BuildOffsetRouteTest, HonoursSelectedFeaturesOnly) {
  QgsVectorLayer* route = ommgps::test::addMemoryLayer(
      "LineString?crs=EPSG:27700", {kEastThenNorth, "LineString(600000 200000, 600000 200040)"});
  QgsFeatureIds ids = route->allFeatureIds();
  route->selectByIds({*std::max_element(ids.begin(), ids.end())});  // the second line only
  const auto run = runAlgorithm(
      "buildoffsetroute",
      parameters(QVariant::fromValue(QgsProcessingFeatureSourceDefinition(route->id(), true)),
                 0.0));
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const auto s = readSegments(run.outputs["OUTPUT"]);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].x0, 600000.0, 1e-9);
  EXPECT_NEAR(run.outputs["LENGTH_2D"].toDouble(), 40.0, 1e-9);
}

TEST_F(BuildOffsetRouteTest, DtmGivesHeightsAnd3dChainageOnAPlane) {
  // A 3 % grade rising east (bilinear interpolation is exact on a plane).
  ommgps::test::PlaneDtm plane;
  plane.first_node = {529950, 180050};
  plane.cell = 10;
  plane.columns = 31;
  plane.rows = 11;
  plane.origin = {530000, 180000};
  plane.h0 = 20.0;
  plane.gx = 0.03;
  const auto dtm = dir_ / "plane.tif";
  ommgps::test::writePlaneDtm(dtm, plane, 27700);
  QgsVectorLayer* route = ommgps::test::addMemoryLayer(
      "LineString?crs=EPSG:27700", {"LineString(530000 180000, 530100 180000, 530200 180000)"});
  auto p = parameters(route->id(), 0.0);
  p["DTM"] = QString::fromStdString(dtm.string());
  const auto run = runAlgorithm("buildoffsetroute", p);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const auto s = readSegments(run.outputs["OUTPUT"]);
  ASSERT_EQ(s.size(), 2u);
  const double slope_length = 100.0 * std::sqrt(1.0 + 0.03 * 0.03);
  EXPECT_NEAR(s[0].height_start.toDouble(), 20.0, 1e-9);
  EXPECT_NEAR(s[0].height_end.toDouble(), 23.0, 1e-9);
  EXPECT_NEAR(s[1].height_end.toDouble(), 26.0, 1e-9);
  EXPECT_NEAR(s[0].length_3d, slope_length, 1e-9);
  EXPECT_NEAR(s[1].chainage_3d, slope_length, 1e-9);
  EXPECT_NEAR(s[1].chainage_2d, 100.0, 1e-9);
  EXPECT_NEAR(run.outputs["LENGTH_3D"].toDouble(), 2 * slope_length, 1e-9);
  // The segments carry the heights as Z.
  auto layer = ommgps::test::openOutput(run.outputs["OUTPUT"]);
  ASSERT_TRUE(layer);
  EXPECT_TRUE(QgsWkbTypes::hasZ(layer->wkbType()));
}

TEST_F(BuildOffsetRouteTest, SegmentsOffTheDtmFallBackTo2dWithAWarning) {
  ommgps::test::PlaneDtm plane;  // covers E 530000..530090 only
  plane.first_node = {530000, 180050};
  plane.rows = 11;
  plane.h0 = 10.0;
  plane.gx = 0.05;
  plane.origin = {530000, 180000};
  const auto dtm = dir_ / "small.tif";
  ommgps::test::writePlaneDtm(dtm, plane, 27700);
  QgsVectorLayer* route = ommgps::test::addMemoryLayer(
      "LineString?crs=EPSG:27700", {"LineString(530010 180000, 530050 180000, 530400 180000)"});
  auto p = parameters(route->id(), 0.0);
  p["DTM"] = QString::fromStdString(dtm.string());
  RecordingFeedback feedback;
  const auto run = runAlgorithm("buildoffsetroute", p, &feedback);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const auto s = readSegments(run.outputs["OUTPUT"]);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].length_3d, std::hypot(40.0, 2.0), 1e-9);  // both ends on the DTM
  EXPECT_NEAR(s[1].length_3d, 350.0, 1e-9);                  // one end off it
  EXPECT_TRUE(s[1].height_end.isNull());
  EXPECT_TRUE(feedback.warnings.contains("1 of 2 segment(s)")) << feedback.warnings.toStdString();
}

TEST_F(BuildOffsetRouteTest, GeographicLayerIsRefusedNamingItsUtmZone) {
  QgsVectorLayer* route = ommgps::test::addMemoryLayer(
      "LineString?crs=EPSG:4326", {"LineString(-0.13 51.51, -0.12 51.52)"}, "gtfs shape");
  const auto run = runAlgorithm("buildoffsetroute", parameters(route->id(), 5.0));
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("layer 'gtfs shape'")) << run.errors.toStdString();
  EXPECT_TRUE(run.errors.contains("EPSG:32630")) << run.errors.toStdString();
}

TEST_F(BuildOffsetRouteTest, FeetCrsIsRefused) {
  QgsVectorLayer* route = ommgps::test::addMemoryLayer(
      "LineString?crs=EPSG:2263", {"LineString(980000 200000, 981000 200000)"});
  const auto run = runAlgorithm("buildoffsetroute", parameters(route->id(), 5.0));
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("metric CRS")) << run.errors.toStdString();
}

TEST_F(BuildOffsetRouteTest, EmptySelectionSaysSo) {
  QgsVectorLayer* route =
      ommgps::test::addMemoryLayer("LineString?crs=EPSG:27700", {kEastThenNorth});
  route->removeSelection();
  const auto run = runAlgorithm(
      "buildoffsetroute",
      parameters(QVariant::fromValue(QgsProcessingFeatureSourceDefinition(route->id(), true)),
                 5.0));
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("none is selected")) << run.errors.toStdString();
}

TEST_F(BuildOffsetRouteTest, CancelStopsWithoutOutput) {
  QgsVectorLayer* route =
      ommgps::test::addMemoryLayer("LineString?crs=EPSG:27700", {kEastThenNorth});
  RecordingFeedback canceled(0.0);
  const auto run = runAlgorithm("buildoffsetroute", parameters(route->id(), 5.0), &canceled);
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("canceled")) << run.errors.toStdString();
  EXPECT_FALSE(std::filesystem::exists(dir_ / "offset.gpkg"));
}

// The path the algorithm dialog takes: a task on QGIS's task manager, in a worker thread.
TEST_F(BuildOffsetRouteTest, RunsThroughTheAlgorithmRunnerTask) {
  QgsVectorLayer* route =
      ommgps::test::addMemoryLayer("LineString?crs=EPSG:27700", {kEastThenNorth});
  const auto run = ommgps::test::runInTask("buildoffsetroute", parameters(route->id(), 5.0));
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const QVariantMap& results = run.outputs;
  EXPECT_NEAR(results["LENGTH_2D"].toDouble(), 190.0, 1e-6);
  EXPECT_EQ(readSegments(results["OUTPUT"]).size(), 2u);
}

TEST(BuildOffsetRouteDefinition, ParametersAndHelpAreWhatQgisUsersExpect) {
  ommgps::test::runAlgorithm("buildoffsetroute", {});  // registers the provider
  const QgsProcessingAlgorithm* a =
      QgsApplication::processingRegistry()->algorithmById("ommgps:buildoffsetroute");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->group().toStdString(), "Route");
  EXPECT_TRUE(a->flags() & QgsProcessingAlgorithm::FlagSupportsBatch);
  EXPECT_TRUE(a->flags() & QgsProcessingAlgorithm::FlagCanCancel);
  const auto* offset =
      dynamic_cast<const QgsProcessingParameterDistance*>(a->parameterDefinition("OFFSET"));
  ASSERT_NE(offset, nullptr);
  EXPECT_EQ(offset->parentParameterName().toStdString(), "INPUT");  // in the layer's units
  EXPECT_DOUBLE_EQ(offset->defaultValue().toDouble(), 5.0);         // [P] 5 m left
  EXPECT_TRUE(a->parameterDefinition("MITER_LIMIT")->flags() &
              QgsProcessingParameterDefinition::FlagAdvanced);
  const QString help = a->shortHelpString();
  for (const QgsProcessingParameterDefinition* p : a->parameterDefinitions()) {
    EXPECT_TRUE(help.contains(p->description())) << p->name().toStdString();
    EXPECT_FALSE(p->help().isEmpty()) << p->name().toStdString();
  }
  EXPECT_TRUE(help.contains("Route length, 2D (m)"));  // numeric outputs models can chain
  EXPECT_TRUE(help.contains("Taylor")) << help.toStdString();
  EXPECT_TRUE(help.contains("(2006)"));
  EXPECT_TRUE(a->tags().contains("chainage"));
}

}  // namespace
