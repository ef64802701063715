// The OMMGPS panel (ui/panel/): the plot geometry, the series read from a positions layer,
// the tables filled from a statistics layer, a click on a plot selecting its epoch, and a
// whole run of the dock on a simulated trip through the provider's algorithms.

// libommgps first: Qt's `signals` macro would rewrite a gnss member of that name.
#include "ommgps/core/input_error.hpp"
#include "ommgps/io/route_source.hpp"
#include "ommgps/simulation/trip_simulator.hpp"
#include "panel/ommgps_dock.hpp"
#include "panel/plot_widget.hpp"

#include <gtest/gtest.h>
#include <qgsapplication.h>
#include <qgsdoublespinbox.h>
#include <qgsfieldcombobox.h>
#include <qgsfilewidget.h>
#include <qgsmapcanvas.h>
#include <qgsmaplayercombobox.h>
#include <qgsprocessingalgrunnertask.h>
#include <qgsprocessingparameters.h>
#include <qgsprocessingregistry.h>
#include <qgsproject.h>
#include <qgsrasterlayer.h>
#include <qgsrenderer.h>
#include <qgstaskmanager.h>

#include <QElapsedTimer>
#include <QEventLoop>
#include <QMap>
#include <QMouseEvent>
#include <QSemaphore>
#include <QTabWidget>
#include <QTableWidget>
#include <QThreadPool>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <functional>

#include "../../test_support.hpp"
#include "processing/provider_registration.hpp"

namespace {

using ommgps::plugin::EpochCounts;
using ommgps::plugin::OmmgpsDock;
using ommgps::plugin::PlotFrame;
using ommgps::plugin::PlotPoint;
using ommgps::plugin::PlotSeries;
using ommgps::plugin::PlotWidget;

QgsVectorLayer* memoryLayer(const QString& uri, const QString& name) {
  auto* layer = new QgsVectorLayer(uri, name, QStringLiteral("memory"));
  EXPECT_TRUE(layer->isValid()) << uri.toStdString();
  QgsProject::instance()->addMapLayer(layer);
  return layer;
}

QgsFeatureId addFeature(QgsVectorLayer* layer, const QString& wkt, const QVariantList& values) {
  QgsFeature f(layer->fields());
  if (!wkt.isEmpty()) f.setGeometry(QgsGeometry::fromWkt(wkt));
  f.setAttributes(QgsAttributes(values.toVector()));
  EXPECT_TRUE(layer->dataProvider()->addFeature(f));
  return f.id();
}

const QVariant kNull = QVariant(QVariant::Double);

// Five epochs a second apart, not in chainage order (the bus may report out of order
// nowhere, but the series must not depend on the layer's order): two GPS, two odometer
// (one without a raw fix), one without position.
struct Positions {
  QgsVectorLayer* layer;
  QgsFeatureId gps1, odo1, gps2, none, odo2;
};
Positions positionsLayer() {
  Positions p;
  p.layer = memoryLayer(
      "Point?crs=EPSG:27700&field=time:string&field=chainage:double&field=source:string&"
      "field=raw_distance_m:double&field=C:double&field=Ct:double",
      "positions");
  p.gps1 = addFeature(p.layer, "Point(530010 180000)",
                      {"2024-03-12T09:00:00", 10.0, "gps", 2.5, 1.00, 1.02});
  p.odo1 = addFeature(p.layer, "Point(530030 180000)",
                      {"2024-03-12T09:00:01", 30.0, "odometer", 12.0, 1.01, kNull});
  p.gps2 = addFeature(p.layer, "Point(530020 180000)",
                      {"2024-03-12T09:00:02", 20.0, "gps", 4.0, 1.02, 0.98});
  p.none = addFeature(p.layer, "", {"2024-03-12T09:00:03", kNull, "none", kNull, kNull, kNull});
  p.odo2 = addFeature(p.layer, "Point(530040 180000)",
                      {"2024-03-12T09:00:04", 40.0, "odometer", kNull, 1.03, 1.05});
  return p;
}

QgsVectorLayer* beaconLayer() {
  QgsVectorLayer* layer = memoryLayer(
      "Point?crs=EPSG:27700&field=id:string&field=time:string&field=error_m:double", "beacons");
  addFeature(layer, "Point(530030 180003)", {"B2", "2024-03-12T09:00:01.400", 3.5});
  addFeature(layer, "Point(530010 180003)", {"B1", "2024-03-12T09:00:00.200", 1.5});
  return layer;
}

// The paper's Table 2 (trip 4) as OMMGPS and 95 % rows, and a GPS-only row with a NULL sd.
QgsVectorLayer* statisticsLayer() {
  QgsVectorLayer* layer = memoryLayer(
      "None?field=set:string&field=n:integer&field=mean:double&field=sd:double&"
      "field=range:double&field=min:double&field=max:double",
      "statistics");
  addFeature(layer, "", {"gps_only", 1, 53.7, kNull, 0.0, 53.7, 53.7});
  addFeature(layer, "", {"ommgps", 13, 8.8, 6.6, 18.7, 0.9, 19.6});
  addFeature(layer, "", {"ommgps_95", 12, 5.2, 3.6, 11.2, 0.9, 12.2});
  return layer;
}

QVector<double> xs(const PlotSeries& s) {
  QVector<double> v;
  for (const PlotPoint& p : s.points) v << p.x;
  return v;
}
QVector<QgsFeatureId> fids(const PlotSeries& s) {
  QVector<QgsFeatureId> v;
  for (const PlotPoint& p : s.points) v << p.fid;
  return v;
}

void click(QWidget* widget, const QPointF& at) {
  QMouseEvent press(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(widget, &press);
}

class PanelTest : public ::testing::Test {
 protected:
  void TearDown() override { QgsProject::instance()->removeAllMapLayers(); }
};

TEST(PlotFrame, TicksAreOneTwoFiveTimesAPowerOfTenAndCoverTheData) {
  EXPECT_EQ(ommgps::plugin::niceTicks(0.0, 97.0),
            QVector<double>({0, 20, 40, 60, 80, 100}));             // 97/5 = 19.4 -> step 20
  const QVector<double> c = ommgps::plugin::niceTicks(0.93, 1.07);  // 0.028 -> step 0.05
  ASSERT_EQ(c.size(), 5);
  EXPECT_NEAR(c.front(), 0.90, 1e-12);
  EXPECT_NEAR(c[1] - c[0], 0.05, 1e-12);
  EXPECT_NEAR(c.back(), 1.10, 1e-12);
  // One value: widened by 1 each side, then 2 / 5 = 0.4 -> step 0.5.
  EXPECT_EQ(ommgps::plugin::niceTicks(5.0, 5.0), QVector<double>({4.0, 4.5, 5.0, 5.5, 6.0}));
}

TEST(PlotFrame, MapsTheTickRangeOntoThePlotArea) {
  // x 0..97 -> ticks 0..100, y 0..10 -> ticks 0..10 (step 2); the area is 200 x 100 px.
  const PlotFrame f(QRectF(50, 10, 200, 100), 0.0, 97.0, 0.0, 10.0);
  EXPECT_EQ(f.toPixel(0, 0), QPointF(50, 110));
  EXPECT_EQ(f.toPixel(100, 10), QPointF(250, 10));
  EXPECT_EQ(f.toPixel(50, 5), QPointF(150, 60));
}

TEST(PlotFrame, AnEnvelopeKeepsEachPixelColumnsFirstLowestHighestAndLast) {
  // A day of 1 s epochs across 400 px: a sine with a fast wobble, 216 points per column.
  QPolygonF line;
  for (int i = 0; i < 86400; ++i) {
    const double x = 10.0 + 400.0 * i / 86400.0;
    line << QPointF(x, 100.0 + 50.0 * std::sin(x / 30.0) + 5.0 * std::sin(i * 0.7));
  }
  const QPolygonF e = ommgps::plugin::pixelEnvelope(line);
  EXPECT_LE(e.size(), 4 * 401);
  EXPECT_EQ(e.front(), line.front());
  EXPECT_EQ(e.back(), line.back());
  QMap<int, QPair<double, double>> want, got;  // per column: lowest, highest y
  const auto span = [](QMap<int, QPair<double, double>>& m, const QPointF& p) {
    const int c = static_cast<int>(std::floor(p.x()));
    auto it = m.find(c);
    if (it == m.end()) it = m.insert(c, {p.y(), p.y()});
    it->first = std::min(it->first, p.y());
    it->second = std::max(it->second, p.y());
  };
  for (const QPointF& p : line) span(want, p);
  for (const QPointF& p : e) span(got, p);
  EXPECT_EQ(got, want);
  for (int i = 1; i < e.size(); ++i) EXPECT_GE(e[i].x(), e[i - 1].x());  // order kept
}

TEST(PlotFrame, DistinctPixelsDropMarkersOnAPixelAlreadyMarked) {
  const QVector<QPointF> p = {{1.2, 1.2}, {1.4, 0.8}, {2.6, 1.0}, {1.0, 1.0}, {2.6, 2.6}};
  EXPECT_EQ(ommgps::plugin::distinctPixels(p),
            QVector<QPointF>({{1.2, 1.2}, {2.6, 1.0}, {2.6, 2.6}}));
}

TEST_F(PanelTest, RawDistanceSeriesAreInChainageOrderAndColouredBySource) {
  const Positions p = positionsLayer();
  const QVector<PlotSeries> s = ommgps::plugin::rawDistanceAlongChainage(*p.layer);
  ASSERT_EQ(s.size(), 2);
  EXPECT_EQ(xs(s[0]), QVector<double>({10.0, 20.0}));
  EXPECT_EQ(fids(s[0]), QVector<QgsFeatureId>({p.gps1, p.gps2}));
  EXPECT_EQ(s[0].points[1].y, 4.0);
  EXPECT_EQ(s[0].color, QColor(46, 158, 68));    // the GPS colour of ui/styles/positions.qml
  EXPECT_EQ(xs(s[1]), QVector<double>({30.0}));  // the odometer epoch without a fix is left out
  EXPECT_EQ(fids(s[1]), QVector<QgsFeatureId>({p.odo1}));
  EXPECT_EQ(s[1].color, QColor(31, 120, 180));  // odometer
  EXPECT_NE(s[0].color, s[1].color);
}

// A trip whose every epoch used GPS, as the tight estimator's often do: no odometer series,
// so the legend does not name one.
TEST_F(PanelTest, RawDistanceSeriesOnlyWhereThereArePoints) {
  QgsVectorLayer* layer = memoryLayer(
      "Point?crs=EPSG:27700&field=time:string&field=chainage:double&field=source:string&"
      "field=raw_distance_m:double",
      "positions");
  addFeature(layer, "Point(530010 180000)", {"2024-03-12T09:00:00", 10.0, "gps", 2.5});
  addFeature(layer, "Point(530020 180000)", {"2024-03-12T09:00:01", 20.0, "gps", 4.0});
  const QVector<PlotSeries> s = ommgps::plugin::rawDistanceAlongChainage(*layer);
  ASSERT_EQ(s.size(), 1);
  EXPECT_EQ(xs(s[0]), QVector<double>({10.0, 20.0}));
  EXPECT_EQ(s[0].color, QColor(46, 158, 68));  // GPS
}

TEST_F(PanelTest, BeaconErrorsSitAtTheChainageOfTheNearestEpoch) {
  const Positions p = positionsLayer();
  const QVector<PlotSeries> s = ommgps::plugin::beaconErrorsAlongChainage(*beaconLayer(), *p.layer);
  ASSERT_EQ(s.size(), 1);                              // no gps_error_m: no GPS-only series
  EXPECT_EQ(xs(s[0]), QVector<double>({10.0, 30.0}));  // 09:00:00.2 -> epoch 0, 01.4 -> 1
  EXPECT_EQ(fids(s[0]), QVector<QgsFeatureId>({p.gps1, p.odo1}));
  EXPECT_EQ(s[0].points[0].y, 1.5);
  EXPECT_EQ(s[0].points[1].y, 3.5);
}

TEST_F(PanelTest, BeaconsWithTheirOwnChainageAndGpsOnlyErrors) {
  const Positions p = positionsLayer();
  QgsVectorLayer* beacons = memoryLayer(
      "Point?crs=EPSG:27700&field=id:string&field=time:string&field=chainage:double&"
      "field=error_m:double&field=gps_error_m:double",
      "beacon accuracy");
  addFeature(beacons, "Point(530033 180003)", {"B2", "2024-03-12T09:00:01.600", 33.0, 3.5, 9.0});
  addFeature(beacons, "Point(530012 180003)", {"B1", "2024-03-12T09:00:00.200", 12.0, 1.5, kNull});
  const QVector<PlotSeries> s = ommgps::plugin::beaconErrorsAlongChainage(*beacons, *p.layer);
  ASSERT_EQ(s.size(), 2);
  EXPECT_EQ(xs(s[0]), QVector<double>({12.0, 33.0}));              // the beacons' chainage
  EXPECT_EQ(fids(s[0]), QVector<QgsFeatureId>({p.gps1, p.gps2}));  // 01.6 -> epoch at 2 s
  EXPECT_EQ(xs(s[1]), QVector<double>({33.0}));  // GPS only: B1 had no GPS estimate
  EXPECT_EQ(s[1].points[0].y, 9.0);
  EXPECT_NE(s[0].color, s[1].color);
}

TEST_F(PanelTest, CorrectionFactorsAgainstSecondsSinceTheFirstEpoch) {
  const Positions p = positionsLayer();
  const QVector<PlotSeries> s = ommgps::plugin::correctionFactorOverTime(*p.layer);
  ASSERT_EQ(s.size(), 2);
  EXPECT_EQ(xs(s[0]), QVector<double>({0.0, 1.0, 2.0, 4.0}));  // C; the epoch at 3 s has none
  EXPECT_EQ(s[0].points[3].y, 1.03);
  EXPECT_EQ(xs(s[1]), QVector<double>({0.0, 2.0, 4.0}));  // Ct
  EXPECT_EQ(fids(s[1]), QVector<QgsFeatureId>({p.gps1, p.gps2, p.odo2}));
}

// Positions with the bound95_m column: at chainage 10, 30 and 40 a bound, at 20 NULL (a gap
// in the band), and an epoch without a position (left out).
QgsVectorLayer* boundedPositionsLayer(const QVariant& b10, const QVariant& b30) {
  QgsVectorLayer* layer = memoryLayer(
      "Point?crs=EPSG:27700&field=time:string&field=chainage:double&field=source:string&"
      "field=raw_distance_m:double&field=bound95_m:double",
      "positions");
  addFeature(layer, "Point(530010 180000)", {"2024-03-12T09:00:00", 10.0, "gps", 2.5, b10});
  addFeature(layer, "Point(530030 180000)", {"2024-03-12T09:00:01", 30.0, "odometer", 12.0, b30});
  addFeature(layer, "Point(530020 180000)", {"2024-03-12T09:00:02", 20.0, "gps", 4.0, kNull});
  addFeature(layer, "", {"2024-03-12T09:00:03", kNull, "none", kNull, kNull});
  addFeature(layer, "Point(530040 180000)", {"2024-03-12T09:00:04", 40.0, "odometer", kNull, 8.0});
  return layer;
}

TEST_F(PanelTest, TheBound95BandFollowsChainageWithAGapWhereItIsNull) {
  const std::optional<PlotSeries> band =
      ommgps::plugin::bound95Band(*boundedPositionsLayer(3.0, 6.0));
  ASSERT_TRUE(band.has_value());
  EXPECT_EQ(band->style, PlotSeries::Style::kBand);
  EXPECT_EQ(xs(*band), QVector<double>({10.0, 20.0, 30.0, 40.0}));
  ASSERT_EQ(band->points.size(), 4);
  EXPECT_EQ(band->points[0].y, 3.0);
  EXPECT_TRUE(std::isnan(band->points[1].y));  // NULL: a gap
  EXPECT_EQ(band->points[2].y, 6.0);
  EXPECT_EQ(band->points[3].y, 8.0);
}

TEST_F(PanelTest, NoBandWithoutTheBound95Column) {
  EXPECT_FALSE(ommgps::plugin::bound95Band(*positionsLayer().layer).has_value());
  QgsVectorLayer* all_null =
      memoryLayer("Point?crs=EPSG:27700&field=chainage:double&field=bound95_m:double", "positions");
  addFeature(all_null, "Point(530010 180000)", {10.0, kNull});
  EXPECT_FALSE(ommgps::plugin::bound95Band(*all_null).has_value());
}

TEST(PlotFrame, ABandIsOnePolygonPerRunBetweenGaps) {
  // x 0..100 -> 50..250 px, y -10..10 (ticks step 5) -> 110..10 px.
  const PlotFrame f(QRectF(50, 10, 200, 100), 0.0, 100.0, -10.0, 10.0);
  const double nan = std::nan("");
  // A single point before the gap makes no polygon; the run after it is 60..100.
  const QVector<QPolygonF> runs =
      ommgps::plugin::bandPolygons(f, {{0, 5}, {50, nan}, {60, 5}, {100, 10}});
  ASSERT_EQ(runs.size(), 1);
  // Upper edge +y left to right, then the lower edge -y back: y = 5 is 35 px, -5 is 85 px.
  EXPECT_EQ(runs[0], QPolygonF({{170, 35}, {250, 10}, {250, 110}, {170, 85}}));
}

TEST_F(PanelTest, TheErrorPlotDrawsTheBandBeneathThePointsAndScalesToIt) {
  QgsMapCanvas canvas;
  OmmgpsDock dock(QgsProject::instance(), &canvas);
  dock.showResults(boundedPositionsLayer(30.0, 6.0), nullptr, nullptr, EpochCounts());
  PlotWidget* plot = dock.errorPlot();
  plot->resize(400, 250);
  ASSERT_EQ(plot->series().size(), 3);  // the band, then GPS and odometer raw distances
  EXPECT_EQ(plot->series()[0].style, PlotSeries::Style::kBand);
  EXPECT_EQ(plot->series()[1].label,
            ommgps::plugin::rawDistanceAlongChainage(*boundedPositionsLayer(30.0, 6.0))[0].label);
  // The y axis reaches -30 (the band's lower edge): that pixel is inside the plot.
  const QPointF low = plot->pixelOf({10.0, -30.0, FID_NULL});
  EXPECT_TRUE(QRectF(QPointF(0, 0), QSizeF(plot->size())).contains(low));
  EXPECT_FALSE(plot->pointAt(plot->pixelOf({10.0, 30.0, FID_NULL})).has_value())
      << "the band's edge is not a point to pick";
}

// A line from one corner of the plot to the other leaves two corners free: the legend takes
// the top right unless the line runs through it, and never hides a point.
TEST_F(PanelTest, TheLegendTakesACornerTheDataLeaveFree) {
  for (const bool rising : {true, false}) {
    PlotWidget plot;
    plot.resize(400, 250);
    PlotSeries line(QStringLiteral("odometer scale"), Qt::blue);
    for (int i = 0; i <= 100; ++i)
      line.points.push_back({i * 1.0, rising ? i * 0.1 : 10 - i * 0.1});
    plot.setSeries({line});
    const QRectF legend = plot.legendRect();
    const QPointF middle = plot.pixelOf({50.0, 5.0, FID_NULL});
    EXPECT_EQ(legend.center().x() < middle.x(), rising);  // left of the middle if rising
    EXPECT_LT(legend.center().y(), middle.y());           // at the top either way
    for (const PlotPoint& p : line.points) EXPECT_FALSE(legend.contains(plot.pixelOf(p))) << p.x;
  }
  EXPECT_TRUE(PlotWidget().legendRect().isEmpty());  // no series, no legend
}

TEST_F(PanelTest, ALayerWithoutTheFieldsIsNamedNotPlotted) {
  QgsVectorLayer* wrong = memoryLayer("Point?crs=EPSG:27700&field=time:string", "not positions");
  try {
    ommgps::plugin::rawDistanceAlongChainage(*wrong);
    FAIL() << "no error";
  } catch (const ommgps::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'not positions'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'chainage'"), std::string::npos) << e.what();
  }
}

TEST_F(PanelTest, TablesShowTheStatisticsAndTheEpochs) {
  OmmgpsDock dock(QgsProject::instance(), nullptr);
  const Positions p = positionsLayer();
  dock.showResults(p.layer, beaconLayer(), statisticsLayer(), EpochCounts{600, 300, 100, 1000});
  EXPECT_TRUE(dock.status().isEmpty()) << dock.status().toStdString();
  const QTableWidget& a = *dock.accuracyTable();
  ASSERT_EQ(a.rowCount(), 6);
  ASSERT_EQ(a.columnCount(), 3);
  const char* expected[6][3] = {{"13", "12", "1"},      {"8.8", "5.2", "53.7"},
                                {"6.6", "3.6", "–"},    {"18.7", "11.2", "0.0"},
                                {"0.9", "0.9", "53.7"}, {"19.6", "12.2", "53.7"}};
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(a.item(r, c)->text(), QString::fromUtf8(expected[r][c])) << r << "," << c;
    }
  }
  EXPECT_EQ(a.horizontalHeaderItem(1)->text(), "95 % cut-off");
  const QTableWidget& e = *dock.epochTable();
  ASSERT_EQ(e.rowCount(), 4);
  EXPECT_EQ(e.item(0, 0)->text(), "600");
  EXPECT_EQ(e.item(0, 1)->text(), "60.0");
  EXPECT_EQ(e.item(1, 1)->text(), "30.0");
  EXPECT_EQ(e.item(2, 0)->text(), "100");
  EXPECT_EQ(e.item(3, 0)->text(), "1000");
  EXPECT_EQ(dock.errorPlot()->series().size(), 3);  // GPS, odometer, OMMGPS at the beacons
}

TEST_F(PanelTest, ClickingAPlotPointSelectsItsEpochAndPansTheMap) {
  QgsMapCanvas canvas;
  canvas.resize(300, 300);
  canvas.setDestinationCrs(QgsCoordinateReferenceSystem("EPSG:27700"));
  canvas.setExtent(QgsRectangle(529000, 179000, 529100, 179100));
  OmmgpsDock dock(QgsProject::instance(), &canvas);
  const Positions p = positionsLayer();
  dock.showResults(p.layer, nullptr, nullptr, EpochCounts());
  PlotWidget* plot = dock.errorPlot();
  plot->resize(400, 250);
  const PlotPoint target = plot->series()[0].points[1];  // the GPS epoch at chainage 20
  ASSERT_EQ(target.fid, p.gps2);
  const QPointF at = plot->pixelOf(target);
  click(plot, at + QPointF(2, -2));  // within the pick radius
  EXPECT_EQ(p.layer->selectedFeatureIds(), QgsFeatureIds({p.gps2}));
  EXPECT_NEAR(canvas.center().x(), 530020.0, 1e-6);
  EXPECT_NEAR(canvas.center().y(), 180000.0, 1e-6);
  click(plot, QPointF(1, 1));  // in the margin: nothing changes
  EXPECT_EQ(p.layer->selectedFeatureIds(), QgsFeatureIds({p.gps2}));

  PlotWidget* factor = dock.factorPlot();  // the C plot picks an epoch by time
  factor->resize(400, 250);
  click(factor, factor->pixelOf(factor->series()[0].points[3]));
  EXPECT_EQ(p.layer->selectedFeatureIds(), QgsFeatureIds({p.odo2}));
}

// --- A whole run through the provider on a simulated trip ---

template <typename T>
T* child(const OmmgpsDock& dock, const char* name) {
  T* widget = dock.findChild<T*>(QString::fromLatin1(name));
  EXPECT_NE(widget, nullptr) << name;
  return widget;
}

bool hasAlgorithm(const char* id) {
  EXPECT_TRUE(ommgps::plugin::registerProvider());
  return QgsApplication::processingRegistry()->algorithmById(id) != nullptr;
}

// The sample route driven under open sky by the simulator, picked in the dock's widgets as
// a user would, with the output into a GeoPackage.
class PanelRunTest : public PanelTest {
 protected:
  void SetUp() override {
    if (!hasAlgorithm("ommgps:matchtrip")) GTEST_SKIP() << "ommgps:matchtrip is not available";
    const auto route_file = ommgps::test::sourceDir() / "data" / "sample-route.geojson";
    dir_ = ommgps::test::scratchDir("panel-run");
    auto scenario = ommgps::sim::presetParameters("open-sky");
    scenario.seed = 3;
    summary_ = ommgps::sim::simulateTrip(
        scenario, ommgps::io::readRouteLine(route_file.string(), {}), std::nullopt, dir_ / "trip");
    auto* route = new QgsVectorLayer(QString::fromStdString(route_file.string()), "route", "ogr");
    auto* dtm = new QgsRasterLayer(file(Files::kDtm), "dtm", "gdal");
    ASSERT_TRUE(route->isValid() && dtm->isValid());
    QgsProject::instance()->addMapLayers({route, dtm});

    dock_ = std::make_unique<OmmgpsDock>(QgsProject::instance(), nullptr);
    child<QgsMapLayerComboBox>(*dock_, "route")->setLayer(route);
    child<QgsMapLayerComboBox>(*dock_, "dtm")->setLayer(dtm);
    child<QgsFileWidget>(*dock_, "observations")->setFilePath(file(Files::kObservations));
    child<QgsFileWidget>(*dock_, "navigation")->setFilePath(file(Files::kNavigation));
    child<QgsFileWidget>(*dock_, "odometer")->setFilePath(file(Files::kOdometer));
    child<QgsDoubleSpinBox>(*dock_, "pulses_per_metre")
        ->setValue(scenario.odometer.pulses_per_metre);
    child<QgsFileWidget>(*dock_, "output")
        ->setFilePath(QString::fromStdString((dir_ / "result.gpkg").string()));
  }

  using Files = ommgps::sim::TripFiles;
  QString file(const char* name) const {
    return QString::fromStdString((dir_ / "trip" / name).string());
  }

  // Presses Run (then Cancel at once if asked), checks it returned with the task running,
  // and waits: whether the run succeeded, or nothing if it did not end in time.
  std::optional<bool> pressRun(bool then_cancel = false) {
    std::optional<bool> outcome;
    QEventLoop loop;
    QObject::connect(dock_.get(), &OmmgpsDock::runFinished, &loop, [&](bool success) {
      outcome = success;
      loop.quit();
    });
    QTimer::singleShot(280000, &loop, &QEventLoop::quit);
    dock_->runTrip();
    EXPECT_TRUE(dock_->tripRun()->running()) << dock_->status().toStdString();
    if (then_cancel) dock_->cancelTrip();
    if (dock_->tripRun()->running()) loop.exec();
    return outcome;
  }
  bool runAndWait() {
    const std::optional<bool> outcome = pressRun();
    EXPECT_TRUE(outcome.has_value()) << "the run did not finish in time";
    EXPECT_TRUE(outcome.value_or(false)) << dock_->status().toStdString();
    return outcome.value_or(false);
  }

  void expectPositionsShown() {
    const auto& r = dock_->tripRun()->results();
    ASSERT_TRUE(r.positions);
    EXPECT_EQ(QgsProject::instance()->mapLayer(r.positions->id()), r.positions.data());
    EXPECT_EQ(r.positions->featureCount(), summary_.epochs);
    EXPECT_EQ(r.match.value("TOTAL_EPOCHS").toLongLong(), summary_.epochs);
    EXPECT_EQ(r.positions->renderer()->type(), "categorizedSymbol");  // styled by the algorithm
    const QTableWidget& epochs = *dock_->epochTable();
    EXPECT_EQ(epochs.item(3, 0)->text(), QString::number(summary_.epochs));
    EXPECT_EQ(epochs.item(0, 0)->text(), r.match.value("GPS_EPOCHS").toString());
    EXPECT_EQ(epochs.item(1, 0)->text(), r.match.value("ODOMETER_EPOCHS").toString());
    const auto& series = dock_->errorPlot()->series();
    ASSERT_GE(series.size(), 2);
    EXPECT_GT(series[0].points.size(), summary_.epochs / 2);  // open sky: GPS most of the time
    EXPECT_LE(series[0].points.size(), r.match.value("GPS_EPOCHS").toInt());
    // The default tight estimator's odometer scale, alone: C and Ct are NULL under it, so
    // the legend does not name them.
    const auto& factors = dock_->factorPlot()->series();
    ASSERT_EQ(factors.size(), 1);
    EXPECT_EQ(factors[0].label.toStdString(), "odometer scale (tight estimator)");
    EXPECT_GT(factors[0].points.size(), summary_.epochs / 2);
    for (const auto& p : factors[0].points) EXPECT_NEAR(p.y, 1.0, 0.05);
  }

  std::filesystem::path dir_;
  ommgps::sim::TripSummary summary_;
  std::unique_ptr<OmmgpsDock> dock_;
};

// The dock after a run as a picture, for the plugin's documentation: only when the
// environment names a file (OMMGPS_PANEL_SCREENSHOT).
void saveScreenshot(OmmgpsDock& dock) {
  const QString path = qEnvironmentVariable("OMMGPS_PANEL_SCREENSHOT");
  if (path.isEmpty()) return;
  dock.findChild<QTabWidget*>()->setCurrentIndex(1);
  dock.resize(460, 980);
  dock.show();
  QApplication::processEvents();
  EXPECT_TRUE(dock.grab().save(path)) << path.toStdString();
}

QString sinkOf(const QVariant& parameter) {
  return parameter.value<QgsProcessingOutputLayerDefinition>().sink.staticValue().toString();
}

TEST_F(PanelTest, ParametersFollowTheInputsAndTheOutputGeoPackage) {
  if (!hasAlgorithm("ommgps:matchtrip") || !hasAlgorithm("ommgps:evaluatebeacons")) {
    GTEST_SKIP() << "ommgps:matchtrip or ommgps:evaluatebeacons is not available";
  }
  auto* registry = QgsApplication::processingRegistry();
  ommgps::plugin::TripInputs in;
  in.route_layer = "route-id";
  in.fixes_layer = "fixes-id";  // a fix layer instead of RINEX files
  in.fix_time_field = "utc";
  in.odometer = "/trip/odometer.csv";
  in.beacons = "/trip/beacons.csv";
  in.geopackage = "/out/trip4.gpkg";
  QgsProject* project = QgsProject::instance();
  const QVariantMap m = ommgps::plugin::matchTripParameters(
      in, *registry->algorithmById("ommgps:matchtrip"), project);
  EXPECT_EQ(m["INPUT"].toString(), "route-id");
  EXPECT_EQ(m["FIXES"].toString(), "fixes-id");
  EXPECT_EQ(m["FIX_TIME_FIELD"].toString(), "utc");
  EXPECT_FALSE(m.contains("OBSERVATIONS"));
  EXPECT_FALSE(m.contains("PULSES_PER_METRE"));  // 0: an odometer in metres
  EXPECT_FALSE(m.contains("DTM"));
  EXPECT_EQ(sinkOf(m["OUTPUT"]), "ogr:dbname='/out/trip4.gpkg' table=\"positions\" (geom)");
  EXPECT_EQ(sinkOf(m["RAW_FIXES"]), "ogr:dbname='/out/trip4.gpkg' table=\"raw_fixes\" (geom)");
  EXPECT_EQ(m["OUTPUT"].value<QgsProcessingOutputLayerDefinition>().destinationProject, project);
  EXPECT_FALSE(m.contains("REPORT"));  // optional outputs stay off, as in the dialog

  const QVariantMap e = ommgps::plugin::evaluateBeaconsParameters(
      in, "positions-id", "raw-id", *registry->algorithmById("ommgps:evaluatebeacons"), project);
  EXPECT_EQ(e["POSITIONS"].toString(), "positions-id");
  EXPECT_EQ(e["RAW_FIXES"].toString(), "raw-id");
  EXPECT_EQ(e["BEACONS"].toString(), "/trip/beacons.csv");
  EXPECT_EQ(e["INPUT"].toString(), "route-id");  // beacons located on the match's R
  EXPECT_FALSE(e["REVERSE"].toBool());
  EXPECT_EQ(sinkOf(e["OUTPUT"]),
            "ogr:dbname='/out/trip4_beacons.gpkg' table=\"beacon_accuracy\" (geom)");
  EXPECT_EQ(sinkOf(e["STATISTICS"]), "ogr:dbname='/out/trip4_beacons.gpkg' table=\"statistics\"");
  EXPECT_EQ(e["OUTPUT_HTML"].toString(), "/out/trip4_beacons_report.html");  // beside it

  in.geopackage.clear();  // temporary layers
  const QVariantMap t = ommgps::plugin::matchTripParameters(
      in, *registry->algorithmById("ommgps:matchtrip"), project);
  EXPECT_EQ(sinkOf(t["OUTPUT"]), QgsProcessing::TEMPORARY_OUTPUT);
  EXPECT_EQ(sinkOf(t["RAW_FIXES"]), QgsProcessing::TEMPORARY_OUTPUT);
}

TEST_F(PanelRunTest, WithoutBeaconsMatchesTheTripAndShowsItsEpochs) {
  ASSERT_TRUE(runAndWait());
  expectPositionsShown();
  saveScreenshot(*dock_);
  // The tight estimator's +-bound95_m band, then the GPS epochs: every epoch of the trip used
  // GPS, so no odometer series; no beacon series.
  EXPECT_EQ(dock_->errorPlot()->series().size(), 2);
  EXPECT_EQ(dock_->errorPlot()->series()[0].style, PlotSeries::Style::kBand);
  EXPECT_EQ(dock_->accuracyTable()->item(1, 0)->text(), "–");
}

TEST_F(PanelRunTest, WithBeaconsAlsoEvaluatesAndFillsTheTables) {
  if (!hasAlgorithm("ommgps:evaluatebeacons")) {
    GTEST_SKIP() << "ommgps:evaluatebeacons is not available";
  }
  child<QgsFileWidget>(*dock_, "beacons")->setFilePath(file(Files::kBeacons));
  ASSERT_TRUE(runAndWait());
  expectPositionsShown();
  const auto& r = dock_->tripRun()->results();
  ASSERT_TRUE(r.statistics && r.beacon_accuracy);
  EXPECT_EQ(QgsProject::instance()->mapLayer(r.statistics->id()), r.statistics.data());
  EXPECT_EQ(dock_->accuracyTable()->item(1, 0)->text(),
            QString::number(r.evaluation.value("MEAN_ERROR").toDouble(), 'f', 1));
  // Given the match's route, the evaluation locates the beacons as Match trip does.
  EXPECT_GT(r.match.value("MEAN_ERROR").toDouble(), 0.0);
  EXPECT_NEAR(r.evaluation.value("MEAN_ERROR").toDouble(), r.match.value("MEAN_ERROR").toDouble(),
              1e-9);
  EXPECT_EQ(dock_->accuracyTable()->item(1, 2)->text(),
            QString::number(r.evaluation.value("GPS_ONLY_MEAN_ERROR").toDouble(), 'f', 1));
  // The bound95_m band, GPS (no odometer epoch), OMMGPS, GPS only.
  const auto& series = dock_->errorPlot()->series();
  ASSERT_EQ(series.size(), 4);
  EXPECT_EQ(series[2].points.size(), r.beacon_accuracy->featureCount());
  EXPECT_GT(series[3].points.size(), 0);
}

TEST_F(PanelRunTest, CancelStopsTheRunAndSaysSo) {
  EXPECT_EQ(pressRun(true), std::optional<bool>(false));
  EXPECT_TRUE(dock_->status().contains("cancel")) << dock_->status().toStdString();
  EXPECT_FALSE(dock_->tripRun()->running());
}

// QGIS closing the panel (or quitting) while a trip runs: the run is cancelled, and waited
// for where it had started, and nothing it finishes reaches the destroyed panel.
// closed: called once the panel is gone, before waiting for the tasks to end.
void closeMidRun(
    std::unique_ptr<OmmgpsDock>& dock, bool started, const std::function<void()>& closed = [] {}) {
  QgsTaskManager* tasks = QgsApplication::taskManager();
  dock->runTrip();
  ASSERT_TRUE(dock->tripRun()->running()) << dock->status().toStdString();
  const auto running = [&] {
    const auto active = tasks->activeTasks();
    return std::any_of(active.begin(), active.end(), [](QgsTask* t) {
      return qobject_cast<QgsProcessingAlgRunnerTask*>(t) && t->status() == QgsTask::Running;
    });
  };
  QElapsedTimer waited;
  waited.start();
  while (started && !running() && waited.elapsed() < 20000) QCoreApplication::processEvents();
  EXPECT_EQ(running(), started);
  dock.reset();
  closed();
  for (waited.restart(); tasks->countActiveTasks() > 0 && waited.elapsed() < 20000;)
    QCoreApplication::processEvents();
  EXPECT_EQ(tasks->countActiveTasks(), 0);
}

// A task that holds the task manager's only thread until released.
class BlockingTask : public QgsTask {
 public:
  BlockingTask() : QgsTask(QStringLiteral("blocker")) {}
  bool run() override { return release.tryAcquire(1, 30000); }  // bounded, should a test fail
  QSemaphore release;
};

// Its cancel deletes a task that had not started, which the panel then waited for: a crash.
// The pool's only thread is held, so that the run's task is queued for sure.
TEST_F(PanelRunTest, ClosingThePanelBeforeItsTaskStartsCancelsIt) {
  QThreadPool* pool = QThreadPool::globalInstance();
  const int threads = pool->maxThreadCount();
  pool->setMaxThreadCount(1);
  auto* blocker = new BlockingTask;
  QgsApplication::taskManager()->addTask(blocker);
  QElapsedTimer waited;
  waited.start();
  while (blocker->status() != QgsTask::Running && waited.elapsed() < 20000)
    QCoreApplication::processEvents();
  ASSERT_EQ(blocker->status(), QgsTask::Running);
  closeMidRun(dock_, false, [&] { blocker->release.release(); });
  pool->setMaxThreadCount(threads);
}

TEST_F(PanelRunTest, ClosingThePanelWhileItsTaskRunsCancelsAndWaitsForIt) {
  closeMidRun(dock_, true);
}

TEST_F(PanelRunTest, AMissingInputIsRefusedBeforeAnyTaskStarts) {
  child<QgsMapLayerComboBox>(*dock_, "route")->setLayer(nullptr);
  dock_->runTrip();
  EXPECT_FALSE(dock_->tripRun()->running());
  EXPECT_TRUE(dock_->status().contains("INPUT")) << dock_->status().toStdString();
}

}  // namespace
