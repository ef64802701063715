#pragma once
// WGS84 ellipsoid, geodetic <-> ECEF, local ENU frames, azimuth and elevation.

#include <Eigen/Core>

namespace ommgps {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

namespace wgs84 {
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);
constexpr double kOmegaEarth = 7.2921151467e-5;  // rad/s, IS-GPS-200
}  // namespace wgs84

constexpr double kSpeedOfLight = 299792458.0;  // m/s
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

struct Geodetic {
  double lat = 0.0;  // rad
  double lon = 0.0;  // rad
  double h = 0.0;    // ellipsoidal height, m
};

Vec3 geodeticToEcef(const Geodetic& g);
// Iterative; below 1e-12 rad in a few iterations for any point outside the Earth's core.
Geodetic ecefToGeodetic(const Vec3& ecef);

// Rows are the east, north and up unit vectors at (lat, lon): enu = R * (ecef delta).
Eigen::Matrix3d enuRotation(double lat, double lon);

struct AzEl {
  double azimuth = 0.0;    // rad, [0, 2 pi), clockwise from north
  double elevation = 0.0;  // rad
};
AzEl azimuthElevation(const Geodetic& receiver, const Vec3& line_of_sight_unit);
// The same with the receiver's enuRotation given: who looks at many satellites from one
// place computes it once.
AzEl azimuthElevation(const Eigen::Matrix3d& enu_rotation, const Vec3& line_of_sight_unit);

// Angle wrapped to (-pi, pi].
double wrapAngle(double rad);

}  // namespace ommgps
