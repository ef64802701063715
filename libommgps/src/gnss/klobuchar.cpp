#include "ommgps/gnss/klobuchar.hpp"

#include <algorithm>
#include <cmath>

namespace ommgps::gnss {
namespace {
double polynomial(const std::array<double, 4>& c, double x) {
  return c[0] + x * (c[1] + x * (c[2] + x * c[3]));
}
constexpr double kBdsEarthRadiusM = 6378e3;  // BDS ICD 5.2.4.7
constexpr double kBdsShellHeightM = 375e3;
constexpr double kBdtMinusGpstS = -14.0;
constexpr double kNightDelayS = 5e-9;  // s, the constant night-time delay of both models
constexpr double kDayS = 86400.0;
}  // namespace

double beidouKlobucharDelay(const KlobucharParameters& k, const Geodetic& receiver,
                            const AzEl& azel, const GpsTime& t) {
  const double ratio_cos =
      kBdsEarthRadiusM / (kBdsEarthRadiusM + kBdsShellHeightM) * std::cos(azel.elevation);
  const double psi = kPi / 2 - azel.elevation - std::asin(ratio_cos);
  const double lat_m = std::asin(std::sin(receiver.lat) * std::cos(psi) +
                                 std::cos(receiver.lat) * std::sin(psi) * std::cos(azel.azimuth));
  const double lon_m =
      receiver.lon + std::asin(std::sin(psi) * std::sin(azel.azimuth) / std::cos(lat_m));
  const double bdt_of_day = std::fmod((t + kBdtMinusGpstS).tow(), kDayS);
  double local = std::fmod(bdt_of_day + lon_m * 43200.0 / kPi, kDayS);
  if (local < 0.0) local += kDayS;
  const double lat_sc = std::fabs(lat_m / kPi);
  const double amplitude = std::max(0.0, polynomial(k.alpha, lat_sc));
  const double period = std::clamp(polynomial(k.beta, lat_sc), 72000.0, 172800.0);
  const double vertical =
      std::fabs(local - 50400.0) < period / 4
          ? kNightDelayS + amplitude * std::cos(2 * kPi * (local - 50400.0) / period)
          : kNightDelayS;
  return kSpeedOfLight * vertical / std::sqrt(1.0 - ratio_cos * ratio_cos);
}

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
  const double night = kNightDelayS;
  const double delay =
      std::fabs(x) < 1.57 ? night + amplitude * (1.0 - x * x / 2.0 + x * x * x * x / 24.0) : night;
  return kSpeedOfLight * slant * delay;
}

}  // namespace ommgps::gnss
