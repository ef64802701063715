#include "ommgps/gnss/ephemeris_kepler.hpp"

#include <algorithm>
#include <cmath>

#include "ommgps/gnss/satellite_position.hpp"

namespace ommgps::gnss {
namespace {

constexpr int kMaxKeplerIterations = 30;             // IS-GPS-200 practice; e < 0.03 needs ~4
constexpr double kKeplerTolerance = 1e-13;           // rad
constexpr double kBeidouGeoTilt = -5.0 * kDegToRad;  // BeiDou ICD 5.2.4.12
constexpr double kBdtMinusGpst = -14.0;              // s, BDT = GPST - 14 s

// Seconds of the system's week at toe, the term the ICDs multiply by the Earth rate.
double toeSecondsOfWeek(const KeplerEphemeris& eph) {
  return eph.sat.system == System::Beidou ? (eph.toe + kBdtMinusGpst).tow() : eph.toe.tow();
}

std::optional<double> eccentricAnomaly(double mean_anomaly, double e) {
  double E = mean_anomaly;
  for (int i = 0; i < kMaxKeplerIterations; ++i) {
    const double step = (E - e * std::sin(E) - mean_anomaly) / (1.0 - e * std::cos(E));
    E -= step;
    if (std::fabs(step) < kKeplerTolerance) return E;
  }
  return std::nullopt;
}

// Earth-fixed position from the orbital-plane coordinates (x', y') and inclination.
Vec3 earthFixed(const KeplerEphemeris& eph, const KeplerConstants& k, double tk, double xp,
                double yp, double inc) {
  const double toes = toeSecondsOfWeek(eph);
  if (!isBeidouGeo(eph.sat)) {
    const double node = eph.omega0 + (eph.omega_dot - k.omega_e) * tk - k.omega_e * toes;
    const double cn = std::cos(node), sn = std::sin(node), ci = std::cos(inc);
    return {xp * cn - yp * ci * sn, xp * sn + yp * ci * cn, yp * std::sin(inc)};
  }
  // GEO: position in a frame fixed at toe, tilted by -5 deg about X, then rotated by the
  // Earth's turn since toe about Z.
  const double node = eph.omega0 + eph.omega_dot * tk - k.omega_e * toes;
  const double cn = std::cos(node), sn = std::sin(node), ci = std::cos(inc);
  const Vec3 g(xp * cn - yp * ci * sn, xp * sn + yp * ci * cn, yp * std::sin(inc));
  const double ct = std::cos(kBeidouGeoTilt), st = std::sin(kBeidouGeoTilt);
  const Vec3 tilted(g.x(), ct * g.y() + st * g.z(), -st * g.y() + ct * g.z());
  const double ce = std::cos(k.omega_e * tk), se = std::sin(k.omega_e * tk);
  return {ce * tilted.x() + se * tilted.y(), -se * tilted.x() + ce * tilted.y(), tilted.z()};
}

}  // namespace

KeplerConstants keplerConstants(System system) {
  switch (system) {
    case System::Galileo:
      return {3.986004418e14, 7.2921151467e-5};  // Galileo OS SIS ICD
    case System::Beidou:
      return {3.986004418e14, 7.2921150e-5};  // BeiDou ICD (CGCS2000)
    default:
      return {3.9860050e14, 7.2921151467e-5};  // IS-GPS-200, IS-QZSS
  }
}

bool isBeidouGeo(const SatId& sat) {
  return sat.system == System::Beidou && (sat.prn <= 5 || sat.prn >= 59);
}

std::optional<EphemerisState> keplerState(const KeplerEphemeris& eph, const GpsTime& t) {
  const KeplerConstants k = keplerConstants(eph.sat.system);
  const double a = eph.sqrt_a * eph.sqrt_a;
  const double tk = t - eph.toe;  // continuous time: no week-crossover fix needed
  const double n = std::sqrt(k.gm / (a * a * a)) + eph.delta_n;
  const auto E = eccentricAnomaly(eph.m0 + n * tk, eph.e);
  if (!E) return std::nullopt;
  const double sinE = std::sin(*E), cosE = std::cos(*E);
  const double phi = std::atan2(std::sqrt(1.0 - eph.e * eph.e) * sinE, cosE - eph.e) + eph.omega;
  const double s2 = std::sin(2.0 * phi), c2 = std::cos(2.0 * phi);
  const double u = phi + eph.cus * s2 + eph.cuc * c2;
  const double r = a * (1.0 - eph.e * cosE) + eph.crs * s2 + eph.crc * c2;
  const double inc = eph.i0 + eph.cis * s2 + eph.cic * c2 + eph.idot * tk;

  EphemerisState state;
  state.position = earthFixed(eph, k, tk, r * std::cos(u), r * std::sin(u), inc);
  // F e sqrt(A) sin E with F = -2 sqrt(GM) / c^2 of the system.
  state.relativity_s = -2.0 * std::sqrt(k.gm * a) * eph.e * sinE / (kSpeedOfLight * kSpeedOfLight);
  state.clock_s = keplerClockPolynomial(eph, t) + state.relativity_s;
  return state;
}

double keplerClockPolynomial(const KeplerEphemeris& eph, const GpsTime& t) {
  const double dt = t - eph.toc;
  return eph.af0 + dt * (eph.af1 + dt * eph.af2);
}

bool isGalileoInav(const KeplerEphemeris& eph) {
  return (eph.data_sources & (0x1 | 0x4 | 0x200)) != 0;
}

namespace {

constexpr int kGalileoE1bFlags = 0x007;    // E1-B DVS and HS
constexpr int kGalileoE5aFlags = 0x038;    // E5a DVS and HS
constexpr double kGalileoMinSisaM = 0.01;  // m, the SISA index's resolution: 0 is no sigma
constexpr double kGalileoMaxSisaM = 6.0;   // m, index 125; 126-254 spare, 255 NAPA

// "E1-B signal in test (HS 3), data not valid (DVS)" from one signal's three flags.
std::string galileoSignalText(const char* signal, int dvs, int hs) {
  static const char* const kHs[] = {"OK", "out of service", "extended operations mode", "in test"};
  std::string out;
  if (hs != 0)
    out = std::string(signal) + " signal " + kHs[hs] + " (HS " + std::to_string(hs) + ")";
  if (dvs != 0) out += (out.empty() ? std::string(signal) + " " : ", ") + "data not valid (DVS)";
  return out;
}

}  // namespace

int signalHealth(const KeplerEphemeris& eph) {
  if (eph.sat.system != System::Galileo) return eph.health;
  return eph.health & (isGalileoInav(eph) ? kGalileoE1bFlags : kGalileoE5aFlags);
}

std::string signalHealthText(const KeplerEphemeris& eph) {
  const int h = signalHealth(eph);
  if (h == 0) return "";
  if (eph.sat.system != System::Galileo) return "SV health " + std::to_string(h);
  return isGalileoInav(eph) ? galileoSignalText("E1-B", h & 1, (h >> 1) & 3)
                            : galileoSignalText("E5a", (h >> 3) & 1, (h >> 4) & 3);
}

double broadcastSigma(const KeplerEphemeris& eph) {
  if (eph.accuracy < 0.0) return 0.0;
  if (eph.sat.system != System::Galileo) return nominalUra(eph.accuracy);
  return eph.accuracy <= kGalileoMaxSisaM ? std::max(eph.accuracy, kGalileoMinSisaM) : 0.0;
}

double singleFrequencyGroupDelay(const KeplerEphemeris& eph) {
  switch (eph.sat.system) {
    case System::Galileo:
      return isGalileoInav(eph) ? eph.tgd[1] : eph.tgd[0];
    default:
      return eph.tgd[0];  // GPS/QZSS TGD, BeiDou TGD1 (B1I)
  }
}

}  // namespace ommgps::gnss
