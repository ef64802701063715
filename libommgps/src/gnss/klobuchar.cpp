#include "ommgps/gnss/klobuchar.hpp"

#include <algorithm>
#include <cmath>

namespace ommgps::gnss {
namespace {
double polynomial(const std::array<double, 4>& c, double x) {
  return c[0] + x * (c[1] + x * (c[2] + x * c[3]));
}
}  // namespace

double klobucharDelay(const KlobucharParameters& k, const Geodetic& receiver, const AzEl& azel,
                      const GpsTime& t) {
  // The ICD works in semicircles, except the azimuth that enters cos/sin in radians.
  const double el = azel.elevation / kPi;
  const double psi = 0.0137 / (el + 0.11) - 0.022;  // Earth-centred angle to the pierce point
  const double lat_i = std::clamp(receiver.lat / kPi + psi * std::cos(azel.azimuth), -0.416, 0.416);
  const double lon_i = receiver.lon / kPi + psi * std::sin(azel.azimuth) / std::cos(lat_i * kPi);
  const double lat_m = lat_i + 0.064 * std::cos((lon_i - 1.617) * kPi);  // geomagnetic
  double local = std::fmod(43200.0 * lon_i + t.tow(), 86400.0);
  if (local < 0.0) local += 86400.0;
  const double slant = 1.0 + 16.0 * std::pow(0.53 - el, 3);
  const double amplitude = std::max(0.0, polynomial(k.alpha, lat_m));
  const double period = std::max(72000.0, polynomial(k.beta, lat_m));
  const double x = 2.0 * kPi * (local - 50400.0) / period;
  const double night = 5e-9;  // s, the constant night-time delay
  const double delay =
      std::fabs(x) < 1.57 ? night + amplitude * (1.0 - x * x / 2.0 + x * x * x * x / 24.0) : night;
  return kSpeedOfLight * slant * delay;
}

}  // namespace ommgps::gnss
