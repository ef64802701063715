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

// The satellite in its orbital plane: coordinates (x', y') and the inclination, with their
// rates.
struct InPlane {
  double xp, yp, inc;
  double xp_rate, yp_rate, inc_rate;
};

// The satellite in its orbital plane at tk (mean motion n, eccentric anomaly E), with the
// rates: dE/dt from Kepler's equation, the true anomaly's from dE/dt, the harmonic
// corrections' through 2 phi.
InPlane inPlane(const KeplerEphemeris& eph, double tk, double n, double sinE, double cosE) {
  const double a = eph.sqrt_a * eph.sqrt_a;
  const double phi = std::atan2(std::sqrt(1.0 - eph.e * eph.e) * sinE, cosE - eph.e) + eph.omega;
  const double s2 = std::sin(2.0 * phi), c2 = std::cos(2.0 * phi);
  const double u = phi + eph.cus * s2 + eph.cuc * c2;
  const double r = a * (1.0 - eph.e * cosE) + eph.crs * s2 + eph.crc * c2;
  const double one_minus_ecos = 1.0 - eph.e * cosE;
  const double anomaly_rate = n / one_minus_ecos;
  const double phi_rate = std::sqrt(1.0 - eph.e * eph.e) * anomaly_rate / one_minus_ecos;
  const double u_rate = phi_rate * (1.0 + 2.0 * (eph.cus * c2 - eph.cuc * s2));
  const double r_rate =
      a * eph.e * sinE * anomaly_rate + 2.0 * phi_rate * (eph.crs * c2 - eph.crc * s2);
  const double cu = std::cos(u), su = std::sin(u);
  InPlane o;
  o.xp = r * cu;
  o.yp = r * su;
  o.inc = eph.i0 + eph.cis * s2 + eph.cic * c2 + eph.idot * tk;
  o.xp_rate = r_rate * cu - r * su * u_rate;
  o.yp_rate = r_rate * su + r * cu * u_rate;
  o.inc_rate = eph.idot + 2.0 * phi_rate * (eph.cis * c2 - eph.cic * s2);
  return o;
}

struct Motion {
  Vec3 position, velocity;
};

// The plane point turned by the inclination and the node longitude (whose rate is
// node_rate), with its velocity.
Motion turnedByNode(const InPlane& o, double node, double node_rate) {
  const double cn = std::cos(node), sn = std::sin(node), ci = std::cos(o.inc);
  const double si = std::sin(o.inc);
  Motion m;
  m.position = {o.xp * cn - o.yp * ci * sn, o.xp * sn + o.yp * ci * cn, o.yp * si};
  const double yp_ci_rate = o.yp_rate * ci - o.yp * si * o.inc_rate;  // d(y' cos i)/dt
  m.velocity = {o.xp_rate * cn - yp_ci_rate * sn - node_rate * m.position.y(),
                o.xp_rate * sn + yp_ci_rate * cn + node_rate * m.position.x(),
                o.yp_rate * si + o.yp * ci * o.inc_rate};
  return m;
}

// Earth-fixed position and velocity from the orbital-plane coordinates.
Motion earthFixed(const KeplerEphemeris& eph, const KeplerConstants& k, double tk,
                  const InPlane& o) {
  const double toes = toeSecondsOfWeek(eph);
  if (!isBeidouGeo(eph.sat)) {
    const double node = eph.omega0 + (eph.omega_dot - k.omega_e) * tk - k.omega_e * toes;
    return turnedByNode(o, node, eph.omega_dot - k.omega_e);
  }
  // GEO: position in a frame fixed at toe, tilted by -5 deg about X, then rotated by the
  // Earth's turn since toe about Z.
  const double node = eph.omega0 + eph.omega_dot * tk - k.omega_e * toes;
  const Motion g = turnedByNode(o, node, eph.omega_dot);
  const double ct = std::cos(kBeidouGeoTilt), st = std::sin(kBeidouGeoTilt);
  const auto tilt = [&](const Vec3& v) {
    return Vec3(v.x(), ct * v.y() + st * v.z(), -st * v.y() + ct * v.z());
  };
  const Vec3 tilted = tilt(g.position), tilted_rate = tilt(g.velocity);
  const double ce = std::cos(k.omega_e * tk), se = std::sin(k.omega_e * tk);
  const auto turn = [&](const Vec3& v) {
    return Vec3(ce * v.x() + se * v.y(), -se * v.x() + ce * v.y(), v.z());
  };
  Motion m;
  m.position = turn(tilted);
  // The turn's own rate: omega_e times the turned point a quarter turn further.
  m.velocity = turn(tilted_rate) + k.omega_e * Vec3(m.position.y(), -m.position.x(), 0.0);
  return m;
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
  EphemerisState state;
  const Motion m = earthFixed(eph, k, tk, inPlane(eph, tk, n, sinE, cosE));
  state.position = m.position;
  state.velocity = m.velocity;
  // F e sqrt(A) sin E with F = -2 sqrt(GM) / c^2 of the system; its rate through dE/dt.
  const double f_e_sqrt_a_c2 = -2.0 * std::sqrt(k.gm * a) * eph.e;
  constexpr double kC2 = kSpeedOfLight * kSpeedOfLight;
  state.relativity_s = f_e_sqrt_a_c2 * sinE / kC2;
  state.clock_s = keplerClockPolynomial(eph, t) + state.relativity_s;
  state.clock_drift = eph.af1 + 2.0 * eph.af2 * (t - eph.toc) +
                      f_e_sqrt_a_c2 * cosE * n / (1.0 - eph.e * cosE) / kC2;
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
