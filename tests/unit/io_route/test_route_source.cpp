// Route lines from OGR layers: travel order, CRS rules and every bad case named.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/io/route_source.hpp"
#include "ommgps/io/vector_writer.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::io;

namespace {
std::string data(const char* name) {
  return (test::testData() / "geo" / name).string();
}

// The InputError message readRouteLine gives, or "" if it accepts the input.
std::string refusal(const std::string& path, const RouteSourceOptions& o) {
  try {
    readRouteLine(path, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

RouteSourceOptions where(const std::string& filter) {
  RouteSourceOptions o;
  o.where = filter;
  return o;
}
}  // namespace

TEST(RouteSource, JoinsMultiPartLinesInTravelOrder) {
  const RouteLine r = readRouteLine(data("two-part-route.geojson"), where("route_id = 'A'"));
  const geo::Polyline expected{
      {530000, 180000}, {530100, 180000}, {530100, 180200}, {530300, 180200}};
  EXPECT_EQ(r.vertices, expected);
  EXPECT_EQ(r.crs_name, "OSGB36 / British National Grid");
  EXPECT_DOUBLE_EQ(geo::length2d(r.vertices), 500.0);
  EXPECT_EQ(r.max_gap_m, 0.0);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("1 part(s) reversed"), std::string::npos);
  EXPECT_NE(r.description.find("1 feature(s), 3 part(s)"), std::string::npos) << r.description;

  RouteSourceOptions back = where("route_id = 'A'");
  back.reverse = true;
  const RouteLine rev = readRouteLine(data("two-part-route.geojson"), back);
  EXPECT_EQ(rev.vertices.front(), Vec2(530300, 180200));
  EXPECT_EQ(rev.vertices.back(), Vec2(530000, 180000));
}

TEST(RouteSource, FeaturesOfALayerAreJoinedAcrossTheGap) {
  const RouteLine r = readRouteLine(data("two-part-route.geojson"), {});
  ASSERT_EQ(r.vertices.size(), 6u);
  // B starts 1063 m from A's end at (530300, 180200): bridged, and said.
  EXPECT_NEAR(r.max_gap_m, (Vec2(531000, 181000) - Vec2(530300, 180200)).norm(), 1e-9);
}

TEST(RouteSource, GeographicLayerIsRefusedNamingTheUtmZone) {
  const std::string msg = refusal(data("lonlat-route.geojson"), {});
  EXPECT_NE(msg.find("geographic"), std::string::npos) << msg;
  EXPECT_NE(msg.find("EPSG:32630"), std::string::npos) << msg;

  RouteSourceOptions utm;
  utm.crs = "utm";
  const RouteLine r = readRouteLine(data("lonlat-route.geojson"), utm);
  EXPECT_EQ(r.crs_name, "WGS 84 / UTM zone 30N");
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("EPSG:32630"), std::string::npos);
  const geo::CrsTransform t("EPSG:4326", "EPSG:32630");
  EXPECT_LT((r.vertices[1] - *t.forward(Vec2(-0.1300, 51.5150))).norm(), 1e-6);

  RouteSourceOptions bng;
  bng.crs = "EPSG:27700";
  const RouteLine b = readRouteLine(data("lonlat-route.geojson"), bng);
  // The same line in two grids: lengths agree to their scale factors (a few 1e-4).
  EXPECT_NEAR(geo::length2d(b.vertices) / geo::length2d(r.vertices), 1.0, 1e-3);
}

TEST(RouteSource, ReadsTheNamedLayerOfAGeoPackage) {
  const auto path = (test::scratchDir("route-gpkg") / "layers.gpkg").string();
  {
    VectorWriter w(path, "EPSG:27700");
    const int stops = w.addLayer("stops", GeometryType::kPoint, {});
    w.addPoint(stops, {530000, 180000, 0}, {});
    const int lines =
        w.addLayer("lines", GeometryType::kLineString, {{"name", FieldType::kString}});
    w.addLine(lines, {{0, 0, 0}, {10, 0, 0}}, {std::string("short")});
    w.addLine(lines, {{0, 0, 0}, {0, 300, 0}, {400, 300, 0}}, {std::string("long")});
    w.commit();
  }
  RouteSourceOptions o = where("name = 'long'");
  o.layer = "lines";
  EXPECT_DOUBLE_EQ(geo::length2d(readRouteLine(path, o).vertices), 700.0);
  // Without a layer name the first line layer is taken; both features join.
  EXPECT_EQ(readRouteLine(path, {}).vertices.size(), 4u);
  o.layer = "nope";
  const std::string msg = refusal(path, o);
  EXPECT_NE(msg.find("no layer 'nope'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'stops', 'lines'"), std::string::npos) << msg;
}

TEST(RouteSource, BadInputIsNamed) {
  const auto expectRefused = [](const std::string& path, const RouteSourceOptions& o,
                                const std::string& part) {
    const std::string msg = refusal(path, o);
    EXPECT_NE(msg.find(part), std::string::npos) << "got: '" << msg << "'";
  };
  expectRefused(data("missing.geojson"), {}, "missing.geojson: no such file");
  expectRefused(
      data("points.geojson"), {},
      "feature 0 of " + data("points.geojson") + " layer 'stops': is a Point, not a line");
  expectRefused(data("empty.geojson"), {}, "layer 'nothing': has no features");
  expectRefused(data("two-part-route.geojson"), where("route_id = 'Z'"),
                "has no features matching");
  expectRefused(data("two-part-route.geojson"), where("no_such_field = 1"),
                "cannot apply the filter");
  RouteSourceOptions bad_crs;
  bad_crs.crs = "EPSG:999999";
  expectRefused(data("two-part-route.geojson"), bad_crs, "EPSG:999999");
  bad_crs.crs = "EPSG:4326";
  expectRefused(data("two-part-route.geojson"), bad_crs, "is not a projected CRS");
}

// A GeoJSON route of straight features in EPSG:27700, each with the accuracy_m given
// ("null" for none), written to a scratch file.
static std::string routeWithAccuracies(const std::string& name,
                                       const std::vector<std::string>& values) {
  const auto path = (test::scratchDir("route-accuracy") / (name + ".geojson")).string();
  std::ofstream out(path);
  out << R"({"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"EPSG:27700"}},)"
      << R"("features":[)";
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double y = 100.0 * static_cast<double>(k);
    out << (k ? "," : "") << R"({"type":"Feature","properties":{"accuracy_m":)" << values[k]
        << R"(},"geometry":{"type":"LineString","coordinates":[[0,)" << y << "],[0," << y + 100
        << "]]}}";
  }
  out << "]}";
  return path;
}

TEST(RouteSource, TheLineStatesItsOwnErrorInAccuracyM) {
  EXPECT_EQ(readRouteLine(routeWithAccuracies("three", {"1.5", "null", "3"}), {}).accuracy_m,
            3.0);  // the largest: the line is as good as its worst part
  EXPECT_EQ(readRouteLine(routeWithAccuracies("exact", {"0"}), {}).accuracy_m, 0.0);
  EXPECT_FALSE(readRouteLine(routeWithAccuracies("unset", {"null"}), {}).accuracy_m);
  EXPECT_FALSE(readRouteLine(data("two-part-route.geojson"), {}).accuracy_m);
  // Held as text, as a GeoJSON string: read as the number it is, or refused, never 0.
  EXPECT_EQ(readRouteLine(routeWithAccuracies("text", {"\"0.5\""}), {}).accuracy_m, 0.5);
  const std::string words = routeWithAccuracies("words", {"\"good\""});
  EXPECT_EQ(refusal(words, {}),
            "feature 0 of " + words + " layer 'words': has accuracy_m 'good': expected metres");
  const std::string bad = routeWithAccuracies("negative", {"1", "-1"});
  EXPECT_EQ(refusal(bad, {}), "feature 1 of " + bad +
                                  " layer 'negative': has accuracy_m -1: expected the line's own "
                                  "error in metres, 0 or more");
}
