#pragma once
// Broadcast navigation records as decoded from RINEX navigation files. Field names follow
// IS-GPS-200 / the RINEX 3.05 layout; units are SI with angles in radians.

#include <array>
#include <optional>
#include <vector>

#include "ommgps/gnss/observation.hpp"

namespace ommgps::gnss {

// GPS, Galileo, BeiDou and QZSS: Keplerian elements with harmonic corrections.
struct KeplerEphemeris {
  SatId sat;
  GpsTime toc;  // clock reference time (GPST; BeiDou BDT converted to GPST)
  GpsTime toe;  // ephemeris reference time (GPST)
  double af0 = 0, af1 = 0, af2 = 0;
  int iode = 0, iodc = 0;
  double crs = 0, delta_n = 0, m0 = 0;
  double cuc = 0, e = 0, cus = 0, sqrt_a = 0;
  double cic = 0, omega0 = 0, cis = 0;
  double i0 = 0, crc = 0, omega = 0, omega_dot = 0, idot = 0;
  double accuracy = 0;  // URA / SISA, m
  int health = 0;
  double tgd[2] = {0, 0};       // GPS TGD | Galileo BGD E5a/E1, E5b/E1 | BeiDou TGD1, TGD2 (s)
  int week = 0;                 // continuous GPS week of toe
  double transmission_tow = 0;  // s of week
  double fit_interval_h = 0;    // GPS fit interval, h (0 where not given)
  int data_sources = 0;         // Galileo: I/NAV or F/NAV bits
};

// GLONASS: state vector in PZ-90 at tb, integrated numerically.
struct GlonassEphemeris {
  SatId sat;
  GpsTime toe;                                // tb converted to GPST
  double tau_n = 0;                           // -TauN, s (RINEX sign convention: clock bias)
  double gamma_n = 0;                         // +GammaN
  std::array<double, 3> pos{}, vel{}, acc{};  // m, m/s, m/s^2 (PZ-90)
  int health = 0;
  int frequency_number = 0;
  double age = 0;      // days
  GpsTime frame_time;  // tk, message frame time, converted to GPST
};

// Ionosphere parameters from a navigation header.
struct KlobucharParameters {
  std::array<double, 4> alpha{}, beta{};
};

struct NavigationData {
  std::vector<KeplerEphemeris> kepler;
  std::vector<GlonassEphemeris> glonass;
  std::optional<KlobucharParameters> klobuchar;  // GPS; absent where the header has none
  std::optional<KlobucharParameters> beidou_klobuchar;
  int leap_seconds = 0;  // from the header where given, else 0
};

}  // namespace ommgps::gnss
