#pragma once
// A synthetic constellation and error-free pseudoranges for solver tests: the truth is
// known exactly, so a solver that models the same physics must return it.

#include <vector>

#include "ommgps/gnss/klobuchar.hpp"
#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/saastamoinen.hpp"
#include "ommgps/gnss/satellite_position.hpp"

namespace ommgps::gnss::test {

inline GpsTime epochTime() {
  return GpsTime::fromWeekTow(1900, 345600.0);
}

// 24 satellites per system in 6 planes of 4, 55 deg inclination, near-circular.
inline std::vector<KeplerEphemeris> constellation(System system, const GpsTime& toe) {
  std::vector<KeplerEphemeris> out;
  for (int plane = 0; plane < 6; ++plane) {
    for (int slot = 0; slot < 4; ++slot) {
      KeplerEphemeris e;
      e.sat = {system, plane * 4 + slot + 1};
      e.toe = e.toc = toe;
      e.sqrt_a = system == System::Galileo ? 5440.6 : 5153.7;
      e.e = 0.004 + 0.001 * slot;
      e.i0 = 55.0 * kDegToRad;
      e.omega0 = plane * 60.0 * kDegToRad + (system == System::Galileo ? 0.4 : 0.0);
      e.m0 = slot * 90.0 * kDegToRad + plane * 15.0 * kDegToRad;
      e.omega = 0.3 * plane;
      e.af0 = 1e-5 * (slot - 1.5);
      e.af1 = 1e-12;
      e.iode = e.iodc = 7;
      e.accuracy = 2.0;
      e.tgd[0] = -5e-9;
      e.tgd[1] = -6e-9;
      e.data_sources = system == System::Galileo ? 0x201 : 0;
      out.push_back(e);
    }
  }
  return out;
}

inline KlobucharParameters berlinKlobuchar() {  // ION ALPHA/BETA of brdc1580.16n
  return {{0.6519e-08, 0.2235e-07, -0.5960e-07, -0.1192e-06},
          {0.8602e+05, 0.9830e+05, -0.6554e+05, -0.5243e+06}};
}

struct Truth {
  Vec3 position;
  std::map<System, double> clock_m;  // receiver clock per system, m
  bool atmosphere = false;           // add Klobuchar and Saastamoinen at the truth
};

// The pseudorange that makes the solver's model exact: the fixed point of
// P = range(sat(t_rx - P/c - dt_sv)) + c dt_r - c dt_sv + I + T.
inline double pseudorange(const NavigationStore& nav, const SatId& sat, const GpsTime& t,
                          const Truth& truth) {
  double p = 2.2e7;
  const Geodetic geo = ecefToGeodetic(truth.position);
  for (int i = 0; i < 8; ++i) {
    const auto s = satelliteAtTransmission(nav, sat, t, p);
    if (!s) return 0.0;
    Vec3 los;
    const double range = sagnacRange(s->position, truth.position, &los);
    double atmosphere = 0.0;
    if (truth.atmosphere) {
      const AzEl ae = azimuthElevation(geo, los);
      atmosphere = klobucharDelay(*nav.klobuchar(), geo, ae, t) +
                   saastamoinenDelay(geo.lat, geo.h, ae.elevation);
    }
    p = range + truth.clock_m.at(sat.system) - kSpeedOfLight * s->clock_s + atmosphere;
  }
  return p;
}

// Satellites above the elevation limit at the truth, one C1C pseudorange each.
inline ObservationEpoch observe(const NavigationStore& nav, const std::vector<SatId>& sats,
                                const GpsTime& t, const Truth& truth, double min_el_deg = 16.0) {
  ObservationEpoch epoch;
  epoch.time = t;
  const Geodetic geo = ecefToGeodetic(truth.position);
  for (const SatId& sat : sats) {
    const auto s = satelliteAtTransmission(nav, sat, t, 2.2e7);
    if (!s) continue;
    const AzEl ae = azimuthElevation(geo, (s->position - truth.position).normalized());
    if (ae.elevation < min_el_deg * kDegToRad) continue;
    SatObservation obs;
    obs.sat = sat;
    Signal sig;
    sig.code[0] = 'C', sig.code[1] = '1', sig.code[2] = 'C';
    sig.value = pseudorange(nav, sat, t, truth);
    obs.signals.push_back(sig);
    epoch.sats.push_back(obs);
  }
  return epoch;
}

}  // namespace ommgps::gnss::test
