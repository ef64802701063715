// "Route line from GTFS shape" against QGIS's own coordinate transform of the shape's
// points, from a feed's zip and from its shapes.txt, and on the feeds users get wrong; and
// the AVL case in QGIS: a real WMATA trip's pings, a delimited text layer of the agency's
// GTFS-realtime CSV, matched on that line as `ommgps match` matches them.

#include <gtest/gtest.h>
#include <qgscoordinatetransform.h>
#include <qgsproject.h>
#include <qgsvectorlayer.h>

#include <cpl_vsi.h>

#include <QDateTime>
#include <QUrl>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>

#include "../../test_support.hpp"
#include "processing_harness.hpp"

namespace {

using ommgps::test::runAlgorithm;

// Shape s1 out of sequence order, and a second shape.
const char* kShapes =
    "shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence\n"
    "s1,51.5000,-0.1300,3\n"
    "s2,51.0000,-0.1000,1\n"
    "s1,51.5010,-0.1300,1\n"
    "s2,51.0010,-0.1000,2\n"
    "s1,51.5010,-0.1290,2\n";
const QgsPointXY kS1[] = {{-0.1300, 51.5010}, {-0.1290, 51.5010}, {-0.1300, 51.5000}};

class RouteFromGtfsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ommgps::test::scratchDir(
        "plugin-gtfs-" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::ofstream(dir_ / "shapes.txt") << kShapes;
    VSILFILE* f = VSIFOpenL(("/vsizip/" + zip() + "/shapes.txt").c_str(), "wb");
    ASSERT_NE(f, nullptr);
    VSIFWriteL(kShapes, 1, std::strlen(kShapes), f);
    VSIFCloseL(f);
  }
  void TearDown() override { QgsProject::instance()->removeAllMapLayers(); }

  std::string zip() const { return (dir_ / "feed.zip").string(); }
  QVariantMap parameters(const std::string& feed, const QString& shape_id) const {
    return {{"FEED", QString::fromStdString(feed)},
            {"SHAPE_ID", shape_id},
            {"OUTPUT", QString::fromStdString((dir_ / "route.gpkg").string())}};
  }

  std::filesystem::path dir_;
};

// The output's one line against s1's points transformed by QGIS to `crs`.
void expectShapeS1(const ommgps::test::RunResult& run, const QString& crs) {
  ASSERT_TRUE(run.ok) << run.errors.toStdString();
  const auto layer = ommgps::test::openOutput(run.outputs.value("OUTPUT"));
  ASSERT_TRUE(layer);
  EXPECT_EQ(layer->crs().authid(), crs);
  ASSERT_EQ(layer->featureCount(), 1);
  QgsFeature f;
  layer->getFeatures().nextFeature(f);
  EXPECT_EQ(f.attribute("shape_id").toString(), "s1");
  EXPECT_EQ(f.attribute("vertices").toInt(), 3);
  const QgsCoordinateTransform to(QgsCoordinateReferenceSystem("EPSG:4326"), layer->crs(),
                                  QgsProject::instance());
  const QgsPolylineXY line = f.geometry().asPolyline();
  ASSERT_EQ(line.size(), 3);
  double length = 0.0;
  for (int k = 0; k < 3; ++k) {
    const QgsPointXY expected = to.transform(kS1[k]);
    EXPECT_NEAR(line[k].x(), expected.x(), 1e-3) << "vertex " << k;
    EXPECT_NEAR(line[k].y(), expected.y(), 1e-3) << "vertex " << k;
    if (k > 0) length += line[k].distance(line[k - 1]);
  }
  EXPECT_NEAR(f.attribute("length_m").toDouble(), length, 1e-6);
  EXPECT_NEAR(run.outputs.value("LENGTH").toDouble(), length, 1e-6);
}

TEST_F(RouteFromGtfsTest, AShapeOfAZipInItsUtmZoneInSequenceOrder) {
  expectShapeS1(runAlgorithm("routefromgtfs", parameters(zip(), "s1")), "EPSG:32630");
}

TEST_F(RouteFromGtfsTest, AShapeOfShapesTxtInTheCrsAsked) {
  QVariantMap p = parameters((dir_ / "shapes.txt").string(), " s1 ");
  p["TARGET_CRS"] = QStringLiteral("EPSG:32631");
  expectShapeS1(runAlgorithm("routefromgtfs", p), "EPSG:32631");
}

TEST_F(RouteFromGtfsTest, FeedsThatDoNotSayWhichShapeAreRefused) {
  auto run = runAlgorithm("routefromgtfs", parameters(zip(), ""));
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("holds 2 shapes: name the route's shape_id (it has s1, s2)"))
      << run.errors.toStdString();
  run = runAlgorithm("routefromgtfs", parameters(zip(), "s9"));
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("has no shape_id 's9'")) << run.errors.toStdString();
  EXPECT_FALSE(std::filesystem::exists(dir_ / "route.gpkg"));
  QVariantMap p = parameters(zip(), "s1");
  p["TARGET_CRS"] = QStringLiteral("EPSG:4326");
  run = runAlgorithm("routefromgtfs", p);
  EXPECT_FALSE(run.ok);
  EXPECT_TRUE(run.errors.contains("is not a projected CRS")) << run.errors.toStdString();
}

// The trip's pings as ommgps match reads fixes (time in UTC, lat, lon), in time order.
void writeFixesCsv(QgsVectorLayer& pings, const std::filesystem::path& csv) {
  std::map<qint64, QgsPointXY> by_time;
  QgsFeatureIterator it = pings.getFeatures();
  for (QgsFeature f; it.nextFeature(f);) {
    by_time.emplace(f.attribute("vehicle.timestamp").toLongLong(), f.geometry().asPoint());
  }
  std::ofstream out(csv);
  out.precision(12);
  out << "time,lat,lon\n";
  for (const auto& [t, p] : by_time) {
    out << QDateTime::fromSecsSinceEpoch(t, Qt::UTC).toString(Qt::ISODate).toStdString() << ','
        << p.y() << ',' << p.x() << '\n';
  }
}

// Time -> (x, y) of the positions CSV ommgps match writes (columns time, x, y first).
std::map<std::string, QgsPointXY> cliPositions(const std::filesystem::path& csv) {
  std::map<std::string, QgsPointXY> out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
    if (b == a + 1) continue;  // no position
    out[line.substr(0, a)] = {std::stod(line.substr(a + 1, b - a - 1)),
                              std::stod(line.substr(b + 1, c - b - 1))};
  }
  return out;
}

TEST_F(RouteFromGtfsTest, AnAvlTripOnItsShapeIsMatchedAsTheCommandLineMatchesIt) {
  OMMGPS_REQUIRE_SHARED("wmata-bus-avl-gtfs/wmata_gtfsrt_021626.csv");
  const auto data = ommgps::test::sharedData() / "wmata-bus-avl-gtfs";
  const auto feed = data / "gtfs" / "shapes.txt";
  QVariantMap p = parameters(feed.string(), "C53:51");
  const auto route = runAlgorithm("routefromgtfs", p);
  ASSERT_TRUE(route.ok) << route.errors.toStdString();
  EXPECT_NEAR(route.outputs.value("LENGTH").toDouble(), 15905.7, 0.1);  // as ommgps route says

  // The feed's pings as a user loads them: delimited text, longitude and latitude fields,
  // the trip (11407100, the feed's longest) picked by a filter, POSIX times.
  const QString uri =
      QUrl::fromLocalFile(QString::fromStdString((data / "wmata_gtfsrt_021626.csv").string()))
          .toString() +
      "?type=csv&xField=vehicle.position.longitude&yField=vehicle.position.latitude"
      "&crs=EPSG:4326&detectTypes=yes";
  auto* pings = new QgsVectorLayer(uri, "pings", "delimitedtext");
  ASSERT_TRUE(pings->isValid());
  pings->setSubsetString("\"vehicle.trip.trip_id\" = 11407100");
  ASSERT_EQ(pings->featureCount(), 263);  // the rows of that trip_id in the CSV
  QgsProject::instance()->addMapLayer(pings);
  const QVariantMap match = {{"INPUT", route.outputs.value("OUTPUT")},
                             {"FIXES", pings->id()},
                             {"FIX_TIME_FIELD", "vehicle.timestamp"},
                             {"ROUTE_OFFSET_M", 0.0},
                             {"OUTPUT", QString::fromStdString((dir_ / "pos.gpkg").string())},
                             {"RAW_FIXES", QString::fromStdString((dir_ / "raw.gpkg").string())}};
  const auto run = runAlgorithm("matchtrip", match);
  ASSERT_TRUE(run.ok) << run.errors.toStdString();

  writeFixesCsv(*pings, dir_ / "fixes.csv");
  const std::string command = std::string(OMMGPS_CLI) + " match --quiet --route '" + feed.string() +
                              "' --shape-id C53:51 --fixes '" + (dir_ / "fixes.csv").string() +
                              "' --param offset_m=0 --out '" + (dir_ / "cli.csv").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto cli = cliPositions(dir_ / "cli.csv");
  const auto positions = ommgps::test::openOutput(run.outputs.value("OUTPUT"));
  ASSERT_TRUE(positions);
  EXPECT_GT(cli.size(), 250u);
  std::size_t same = 0;
  QgsFeatureIterator it = positions->getFeatures();
  for (QgsFeature f; it.nextFeature(f);) {
    const auto c = cli.find(f.attribute("time").toString().toStdString());
    if (c == cli.end() || !f.hasGeometry()) continue;
    EXPECT_NEAR(f.geometry().asPoint().distance(c->second), 0.0, 1e-3) << c->first;
    ++same;
  }
  EXPECT_EQ(same, cli.size());
}

}  // namespace
