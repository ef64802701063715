#include <gtest/gtest.h>

#include <cmath>

#include "ommgps/core/geodesy.hpp"

using namespace ommgps;

TEST(Geodesy, EquatorAndPoleHitTheEllipsoidAxes) {
  const Vec3 eq = geodeticToEcef({0.0, 0.0, 0.0});
  EXPECT_NEAR(eq.x(), 6378137.0, 1e-6);
  EXPECT_NEAR(eq.y(), 0.0, 1e-6);
  const Vec3 pole = geodeticToEcef({kPi / 2.0, 0.0, 100.0});
  EXPECT_NEAR(pole.z(), 6356752.314245 + 100.0, 1e-5);  // b = a (1 - f)
}

TEST(Geodesy, RoundTripIsSubMillimetre) {
  for (double lat : {-89.9, -51.5, 0.0, 35.7, 51.5, 89.9}) {
    for (double h : {-100.0, 0.0, 45.0, 20200e3}) {
      const Geodetic g{lat * kDegToRad, -0.13 * kDegToRad + lat * 0.01, h};
      const Geodetic back = ecefToGeodetic(geodeticToEcef(g));
      EXPECT_NEAR(back.lat, g.lat, 1e-11);
      EXPECT_NEAR(back.lon, g.lon, 1e-11);
      EXPECT_NEAR(back.h, g.h, 1e-4);
    }
  }
}

TEST(Geodesy, AzimuthElevationOfZenithAndEast) {
  const Geodetic rx{0.9, 0.2, 0.0};
  const Eigen::Matrix3d r = enuRotation(rx.lat, rx.lon);
  const Vec3 up = r.row(2).transpose();
  EXPECT_NEAR(azimuthElevation(rx, up).elevation, kPi / 2.0, 1e-12);
  const Vec3 east = r.row(0).transpose();
  const AzEl ae = azimuthElevation(rx, east);
  EXPECT_NEAR(ae.azimuth, kPi / 2.0, 1e-12);
  EXPECT_NEAR(ae.elevation, 0.0, 1e-12);
}

TEST(Geodesy, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-15);
}
