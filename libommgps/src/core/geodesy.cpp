#include "ommgps/core/geodesy.hpp"

#include <algorithm>
#include <cmath>

namespace ommgps {

Vec3 geodeticToEcef(const Geodetic& g) {
  const double s = std::sin(g.lat), c = std::cos(g.lat);
  const double nu = wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * s * s);
  return {(nu + g.h) * c * std::cos(g.lon), (nu + g.h) * c * std::sin(g.lon),
          (nu * (1.0 - wgs84::kE2) + g.h) * s};
}

Geodetic ecefToGeodetic(const Vec3& r) {
  const double p2 = r.x() * r.x() + r.y() * r.y();
  Geodetic g;
  double z = r.z(), zk = 0.0, nu = wgs84::kA;
  for (int i = 0; i < 20 && std::fabs(z - zk) >= 1e-5; ++i) {
    zk = z;
    const double sinp = z / std::sqrt(p2 + z * z);
    nu = wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * sinp * sinp);
    z = r.z() + nu * wgs84::kE2 * sinp;
  }
  g.lat = p2 > 1e-12 ? std::atan(z / std::sqrt(p2)) : (r.z() > 0.0 ? kPi / 2.0 : -kPi / 2.0);
  g.lon = p2 > 1e-12 ? std::atan2(r.y(), r.x()) : 0.0;
  g.h = std::sqrt(p2 + z * z) - nu;
  return g;
}

Eigen::Matrix3d enuRotation(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Eigen::Matrix3d m;
  m << -so, co, 0.0, -sl * co, -sl * so, cl, cl * co, cl * so, sl;
  return m;
}

AzEl azimuthElevation(const Geodetic& rx, const Vec3& los) {
  return azimuthElevation(enuRotation(rx.lat, rx.lon), los);
}

AzEl azimuthElevation(const Eigen::Matrix3d& enu_rotation, const Vec3& los) {
  const Vec3 enu = enu_rotation * los;
  AzEl ae;
  ae.azimuth = std::atan2(enu.x(), enu.y());
  if (ae.azimuth < 0.0) ae.azimuth += 2.0 * kPi;
  ae.elevation = std::asin(std::clamp(enu.z() / enu.norm(), -1.0, 1.0));
  return ae;
}

double wrapAngle(double a) {
  a = std::fmod(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

}  // namespace ommgps
