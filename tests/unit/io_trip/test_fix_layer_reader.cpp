// Fixes from a point layer OGR reads: the time field as ISO text or as POSIX seconds (a
// number, as GTFS-realtime vehicle positions give it), against times written here by hand.
#include <gtest/gtest.h>

#include <fstream>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/io/fix_layer_reader.hpp"
#include "test_support.hpp"

using namespace ommgps;

namespace {

std::string writeGeoJson(const std::string& name, const std::string& features) {
  const auto path = test::scratchDir("fix-layer-" + name) / "fixes.geojson";
  std::ofstream(path) << "{\"type\":\"FeatureCollection\",\"features\":[" << features << "]}";
  return path.string();
}

std::string point(const std::string& time, double lon, double lat) {
  return "{\"type\":\"Feature\",\"properties\":{\"t\":" + time +
         "},\"geometry\":{\"type\":\"Point\",\"coordinates\":[" + std::to_string(lon) + "," +
         std::to_string(lat) + "]}}";
}

std::vector<gnss::PositionFix> readAll(const std::string& path) {
  io::FixLayerReader reader(path, "t");
  std::vector<gnss::PositionFix> out;
  for (gnss::PositionFix f; reader.next(f);) out.push_back(f);
  return out;
}

}  // namespace

TEST(FixLayerReader, ANumericTimeIsPosixSecondsInUtc) {
  const auto fixes = readAll(writeGeoJson("posix", point("1771257515", -77.0526, 38.9238) + "," +
                                                       point("1771257545.5", -77.0526, 38.9243)));
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_EQ(fixes[0].time.iso(), "2026-02-16T15:58:53.000");  // 15:58:35 UTC + 18 s
  EXPECT_DOUBLE_EQ(fixes[1].time - fixes[0].time, 30.5);
  EXPECT_NEAR(fixes[0].lat / kDegToRad, 38.9238, 1e-9);
  EXPECT_NEAR(fixes[0].lon / kDegToRad, -77.0526, 1e-9);
}

TEST(FixLayerReader, IsoTextAndANumberGiveTheSameTime) {
  const auto iso = readAll(writeGeoJson("iso", point("\"2026-02-16T15:58:35Z\"", -77.0, 38.9)));
  ASSERT_EQ(iso.size(), 1u);
  EXPECT_EQ(iso[0].time.iso(), "2026-02-16T15:58:53.000");
}

TEST(FixLayerReader, APosixTimeBeforeGpsTimeIsSkippedAndCounted) {
  io::FixLayerReader reader(
      writeGeoJson("early", point("86400", -77.0, 38.9) + "," + point("1771257515", -77.0, 38.9)),
      "t");
  gnss::PositionFix f;
  ASSERT_TRUE(reader.next(f));
  EXPECT_EQ(f.time.iso(), "2026-02-16T15:58:53.000");
  EXPECT_FALSE(reader.next(f));
  EXPECT_EQ(reader.defects().count("feature without a valid time"), 1);
}
