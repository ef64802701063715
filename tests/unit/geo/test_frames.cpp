// Frames and CRS transforms against the OS test vectors of ALGORITHMS.md section 1.1, PROJ
// itself, and geoid grids read independently as rasters.
#include <gtest/gtest.h>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/geo/frames.hpp"
#include "ommgps/geo/terrain.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::geo;

namespace {
double dms(double d, double m, double s) {
  return d + m / 60.0 + s / 3600.0;
}

std::string gridFolder() {
  return (test::sharedData() / "geoid-grids").string();
}

const Geodetic kLondon{51.5072 * kDegToRad, -0.1276 * kDegToRad, 0.0};  // README of geoid-grids
}  // namespace

TEST(CrsTransform, OsNationalGridTestVector) {
  // OSGB36 (Airy) latitude/longitude -> National Grid through PROJ's EPSG:27700.
  const CrsTransform tm("EPSG:4277", "EPSG:27700");
  const auto en = tm.forward(Vec2(dms(1, 43, 4.5177), dms(52, 39, 27.2531)));
  ASSERT_TRUE(en);
  EXPECT_NEAR(en->x(), 651409.903, 1e-3);
  EXPECT_NEAR(en->y(), 313177.270, 1e-3);
  const auto back = tm.inverse(*en);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->y(), dms(52, 39, 27.2531), 1e-10);
}

TEST(CrsTransform, OsHelmertWorkedExample) {
  const auto helmert = CrsTransform::pipeline(
      "+proj=helmert +x=-446.448 +y=125.157 +z=-542.060 +s=20.4894 +rx=-0.1502 +ry=-0.2470 "
      "+rz=-0.8421 +convention=position_vector");
  const auto osgb = helmert.forward(Vec3(3790644.900, -110149.210, 5111482.970));
  ASSERT_TRUE(osgb);
  EXPECT_NEAR(osgb->x(), 3790269.549, 2e-3);
  EXPECT_NEAR(osgb->y(), -110038.064, 2e-3);
  EXPECT_NEAR(osgb->z(), 5111050.261, 2e-3);
}

TEST(CrsTransform, DescribesAndPicksUtmZones) {
  const CrsInfo bng = describeCrs("EPSG:27700");
  EXPECT_EQ(bng.kind, CrsKind::kProjected);
  EXPECT_EQ(bng.id, "EPSG:27700");
  const CrsInfo compound = describeCrs("EPSG:7405");
  EXPECT_EQ(compound.kind, CrsKind::kCompound);
  EXPECT_EQ(compound.horizontal, CrsKind::kProjected);
  EXPECT_EQ(describeCrs("EPSG:4326").kind, CrsKind::kGeographic);
  EXPECT_EQ(utmEpsg(-0.13, 51.5), 32630);
  EXPECT_EQ(utmEpsg(-77.0, 38.9), 32618);
  EXPECT_EQ(utmEpsg(-34.85, -8.0), 32725);
  EXPECT_EQ(utmEpsg(179.99, 10.0), 32660);
  EXPECT_EQ(utmDescription(32630), "EPSG:32630 (WGS 84 / UTM zone 30N)");
  EXPECT_THROW(describeCrs("EPSG:999999"), InputError);
}

TEST(CrsTransform, DescribesTheMiddleOfTheAreaOfUse) {
  // EPSG's bounding boxes: 27700 49.75..61.01 N, 9 W..2.01 E; 3851 (NZCS2000) 55.95..25.88 S,
  // 160.6 E across the antimeridian to 171.2 W. A PROJ string has no area of use.
  const Vec2 bng = describeCrs("EPSG:27700").area_centre;
  EXPECT_NEAR(bng.x(), -3.495, 1e-12);
  EXPECT_NEAR(bng.y(), 55.38, 1e-12);
  const Vec2 nz = describeCrs("EPSG:3851").area_centre;
  EXPECT_NEAR(nz.x(), 174.7, 1e-12);
  EXPECT_NEAR(nz.y(), -40.915, 1e-12);
  EXPECT_EQ(describeCrs("+proj=utm +zone=30 +datum=WGS84 +type=crs").area_centre, Vec2(0, 0));
}

TEST(Frames, RoundTripsBelowAMillimetre) {
  const Frames f("EPSG:27700");
  for (double e = 525000; e <= 535000; e += 2500) {
    for (double n = 176000; n <= 186000; n += 2500) {
      for (double h : {0.0, 60.0, 300.0}) {
        const Vec3 ecef = f.toEcef({e, n}, h);
        const GridPoint g = f.fromEcef(ecef);
        EXPECT_LT((g.en - Vec2(e, n)).norm(), 1e-3);
        EXPECT_NEAR(g.h_ellipsoidal, h, 1e-3);
        EXPECT_LT((f.toEcef(g.en, g.h_ellipsoidal) - ecef).norm(), 1e-3);
      }
    }
  }
}

// Frames keeps its last conversion: asking for other points in between, or the same point
// again, must give what a Frames that never saw the others gives.
TEST(Frames, RepeatedAndAlternatingPointsGiveWhatAFreshFramesGives) {
  const Frames f("EPSG:27700");
  const Vec2 a(527000.0, 180005.0), b(531250.5, 183999.25);
  for (const Vec2& en : {a, a, b, a, b, b, a}) {
    const Frames fresh("EPSG:27700");
    const Geodetic g = f.geodeticAtOrthometric(en, 30.0);
    const Geodetic want = fresh.geodeticAtOrthometric(en, 30.0);
    EXPECT_EQ(g.lat, want.lat);
    EXPECT_EQ(g.lon, want.lon);
    EXPECT_EQ(g.h, want.h);
    EXPECT_EQ(f.geoidSeparation(en), fresh.geoidSeparation(en));
  }
  EXPECT_GT(std::abs(f.geodetic(a).lat - f.geodetic(b).lat), 1e-4);
}

TEST(Frames, MatchesProjAndTheWgs84Ellipsoid) {
  const Frames f("EPSG:27700");
  const CrsTransform direct("EPSG:4326", "EPSG:27700");
  const Geodetic g{kLondon.lat, kLondon.lon, 91.5};
  const GridPoint p = f.fromEcef(geodeticToEcef(g));
  const auto en = direct.forward(Vec2(g.lon * kRadToDeg, g.lat * kRadToDeg));
  ASSERT_TRUE(en);
  EXPECT_LT((p.en - *en).norm(), 1e-6);
  EXPECT_NEAR(p.h_ellipsoidal, 91.5, 1e-6);
  // Charing Cross area: BNG about (530 km, 180 km).
  EXPECT_NEAR(p.en.x(), 530000.0, 1500.0);
  EXPECT_NEAR(p.en.y(), 180400.0, 1500.0);
}

TEST(Frames, HelmertAgreesWithOstn15WithinOsBound) {
  OMMGPS_REQUIRE_SHARED("geoid-grids/uk_os_OSTN15_NTv2_OSGBtoETRS.tif");
  const Frames helmert("EPSG:27700");
  FramesOptions o;
  o.search_paths = {gridFolder()};
  const Frames ostn15("EPSG:27700", o);
  const Vec3 ecef = geodeticToEcef(kLondon);
  const double diff = (helmert.fromEcef(ecef).en - ostn15.fromEcef(ecef).en).norm();
  EXPECT_LT(diff, 3.5);   // OS: the Helmert is good to 3.5 m (95 %)
  EXPECT_GT(diff, 0.05);  // and really is a different transformation
  // EPSG's "OSGB36 to WGS 84 (9)" is the OSTN15 grid transformation, (6) the OS Helmert.
  EXPECT_NE(ostn15.horizontalOperation().find("OSGB36 to WGS 84 (9)"), std::string::npos)
      << ostn15.horizontalOperation();
  EXPECT_NE(helmert.horizontalOperation().find("OSGB36 to WGS 84 (6)"), std::string::npos)
      << helmert.horizontalOperation();
  const GridPoint back = ostn15.fromEcef(ostn15.toEcef({530000, 180000}, 50.0));
  EXPECT_LT((back.en - Vec2(530000, 180000)).norm(), 1e-3);
}

TEST(Frames, Osgm15MatchesTheGridReadAsARaster) {
  OMMGPS_REQUIRE_SHARED("geoid-grids/uk_os_OSGM15_GB.tif");
  FramesOptions o;
  o.search_paths = {gridFolder()};
  o.geoid = GeoidModel::parse("uk_os_OSGM15_GB.tif");
  const Frames f("EPSG:27700", o);
  EXPECT_TRUE(f.warnings().empty());
  const Terrain grid((test::sharedData() / "geoid-grids/uk_os_OSGM15_GB.tif").string(),
                     "EPSG:4258");
  const Vec2 en = f.toGrid(kLondon);
  const auto raster_n = grid.height(Vec2(kLondon.lon * kRadToDeg, kLondon.lat * kRadToDeg));
  ASSERT_TRUE(raster_n);
  EXPECT_NEAR(f.geoidSeparation(en), *raster_n, 1e-3);
  EXPECT_NEAR(f.geoidSeparation(en), 45.55, 0.05);  // gdallocationinfo, nearest cell
  EXPECT_NEAR(f.orthometricHeight(en, 70.0), 70.0 - *raster_n, 1e-3);
  // The antenna point at DTM height 24.5 m: the same lat/lon as geodetic(), h = H + N.
  const Geodetic g = f.geodeticAtOrthometric(en, 24.5);
  EXPECT_NEAR(g.h, 24.5 + *raster_n, 1e-3);
  EXPECT_NEAR(g.lat, kLondon.lat, 1e-9);
  EXPECT_NEAR(g.lon, kLondon.lon, 1e-9);
  EXPECT_LT((f.fromEcef(geodeticToEcef(g)).en - en).norm(), 1e-6);
}

TEST(Frames, CompoundCrsUsesItsOwnGeoid) {
  OMMGPS_REQUIRE_SHARED("geoid-grids/uk_os_OSGM15_GB.tif");
  FramesOptions o;
  o.search_paths = {gridFolder()};
  const Frames f("EPSG:7405", o);  // BNG + ODN height
  EXPECT_TRUE(f.warnings().empty()) << f.warnings().front();
  const Vec2 en = f.toGrid(kLondon);
  EXPECT_NEAR(f.geoidSeparation(en), 45.55, 0.05) << f.geoidDescription();
}

TEST(Frames, CompoundCrsWithoutItsGridFallsBackWithAWarning) {
  const Frames f("EPSG:7405");  // Debian's proj-data has no OSGM15
  ASSERT_FALSE(f.warnings().empty());
  EXPECT_NE(f.warnings().front().find("vertical datum"), std::string::npos);
  EXPECT_DOUBLE_EQ(f.geoidSeparation(f.toGrid(kLondon)), 46.0);
  EXPECT_NE(f.geoidDescription().find("fallback"), std::string::npos);
}

TEST(Frames, MissingGridFallsBackToTheConstantWithAWarning) {
  FramesOptions o;
  o.geoid = GeoidModel::parse("no_such_geoid.gtx");
  o.geoid.constant_m = 45.0;
  const Frames f("EPSG:27700", o);
  ASSERT_EQ(f.warnings().size(), 1u);
  EXPECT_NE(f.warnings().front().find("no_such_geoid.gtx"), std::string::npos);
  EXPECT_DOUBLE_EQ(f.geoidSeparation({530000, 180000}), 45.0);
  EXPECT_DOUBLE_EQ(f.geodeticAtOrthometric({530000, 180000}, 10.0).h, 55.0);
}

TEST(Frames, AutoUsesEgm96ForAPlainProjectedCrs) {
  const Frames f("EPSG:27700");
  EXPECT_NE(f.geoidDescription().find("egm96"), std::string::npos) << f.geoidDescription();
  EXPECT_NEAR(f.geoidSeparation(f.toGrid(kLondon)), 46.10, 0.15);  // README: nearest cell
}

TEST(Frames, GeoidOutsideItsGridIsCountedAndWarned) {
  OMMGPS_REQUIRE_SHARED("geoid-grids/uk_os_OSGM15_GB.tif");
  FramesOptions o;
  o.search_paths = {gridFolder()};
  o.geoid = GeoidModel::parse("uk_os_OSGM15_GB.tif");
  const Frames f("EPSG:32630", o);  // UTM 30N reaches Spain, outside OSGM15
  const Vec2 madrid = f.toGrid({40.4 * kDegToRad, -3.7 * kDegToRad, 0.0});
  EXPECT_DOUBLE_EQ(f.geoidSeparation(madrid), 46.0);
  ASSERT_EQ(f.warnings().size(), 1u);
  EXPECT_NE(f.warnings().front().find("1 point(s) outside"), std::string::npos);
}

TEST(Frames, ParsesGeoidChoices) {
  EXPECT_EQ(GeoidModel::parse("auto").kind, GeoidModel::Kind::kAuto);
  EXPECT_EQ(GeoidModel::parse("none").kind, GeoidModel::Kind::kNone);
  const GeoidModel c = GeoidModel::parse("45.25");
  EXPECT_EQ(c.kind, GeoidModel::Kind::kConstant);
  EXPECT_DOUBLE_EQ(c.constant_m, 45.25);
  EXPECT_EQ(GeoidModel::parse("egm96_15.gtx").grid, "egm96_15.gtx");
  FramesOptions none;
  none.geoid = GeoidModel::parse("none");
  EXPECT_DOUBLE_EQ(Frames("EPSG:27700", none).geoidSeparation({530000, 180000}), 0.0);
}

TEST(Frames, RefusesGeographicAndUnknownCrs) {
  try {
    Frames f("EPSG:4326");
    FAIL() << "a geographic CRS was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("UTM"), std::string::npos) << e.what();
  }
  try {
    Frames f("EPSG:999999");
    FAIL() << "an unknown CRS was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("EPSG:999999"), std::string::npos) << e.what();
  }
}
