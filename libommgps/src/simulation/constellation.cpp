#include "ommgps/simulation/constellation.hpp"

#include <cmath>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/gnss/ephemeris_kepler.hpp"

namespace ommgps::sim {
namespace {

struct Design {
  gnss::System system;
  int planes;
  double semi_major_m, inclination_deg, eccentricity_max, node_rate;  // node_rate rad/s
  double interval_s;
  int iod_modulus;
  double toe_offset_s;  // GPST of the system's whole reference times (BDT = GPST - 14 s)
};

constexpr double kBdtBehindGpst = 14.0;  // s

// BeiDou-3 MEO PRNs in launch order: C19-C30, C32-C37, C41-C46.
int beidouPrn(int k) {
  return k < 12 ? 19 + k : k < 18 ? 20 + k : 23 + k;
}

// One satellite's orbit and clock at the reference time t_ref (the trip start).
struct Orbit {
  gnss::SatId sat;
  double sqrt_a, e, i, omega, node, mean_anomaly, delta_n, idot, node_rate;
  double cuc, cus, crc, crs, cic, cis;
  double af0, af1, tgd[2];
  int iod_base;
};

Orbit drawOrbit(const Design& d, const ConstellationOptions& o, gnss::SatId sat, int plane,
                int slot, int slots, double node_origin, Rng& rng) {
  Orbit b{};
  b.sat = sat;
  b.sqrt_a = std::sqrt(d.semi_major_m + rng.uniform(-2000.0, 2000.0));
  b.e = rng.uniform(0.1, 1.0) * d.eccentricity_max;
  b.i = (d.inclination_deg + rng.uniform(-1.0, 1.0)) * kDegToRad;
  b.omega = rng.uniform(-kPi, kPi);
  b.node = wrapAngle(node_origin + 2.0 * kPi * plane / d.planes + rng.uniform(-0.02, 0.02));
  b.mean_anomaly =
      wrapAngle(2.0 * kPi * (slot + 0.3 * plane) / slots + rng.uniform(-0.08, 0.08) - b.omega);
  b.delta_n = rng.uniform(3e-9, 5.5e-9);
  b.idot = rng.uniform(-5e-10, 5e-10);
  b.node_rate = d.node_rate * (1.0 + rng.uniform(-0.05, 0.05));
  b.cuc = rng.uniform(-6e-6, 6e-6);
  b.cus = rng.uniform(-6e-6, 6e-6);
  b.crc = rng.uniform(150.0, 350.0) * (rng.chance(0.5) ? 1.0 : -1.0);
  b.crs = rng.uniform(-120.0, 120.0);
  b.cic = rng.uniform(-2e-7, 2e-7);
  b.cis = rng.uniform(-2e-7, 2e-7);
  b.af0 = rng.uniform(-o.clock_bias_max_s, o.clock_bias_max_s);
  b.af1 = rng.uniform(-o.clock_drift_max, o.clock_drift_max);
  b.tgd[0] = rng.uniform(-o.group_delay_max_s, o.group_delay_max_s);
  b.tgd[1] = rng.uniform(-o.group_delay_max_s, o.group_delay_max_s);
  b.iod_base = static_cast<int>(rng.next() % static_cast<uint64_t>(d.iod_modulus));
  return b;
}

// The record of an orbit at reference time toe: the elements propagated from t_ref, the node
// referred to the start of toe's week as the broadcast Omega0 is.
gnss::KeplerEphemeris record(const Orbit& b, const Design& d, const ConstellationOptions& o,
                             const GpsTime& t_ref, const GpsTime& toe, int index) {
  const double dt = toe - t_ref;
  const double weeks = static_cast<double>(toe.week() - t_ref.week());
  // The system's own seconds of week at toe differ from GPST's by this (BDT: 14 s).
  const double tow_shift = toe.tow() - (toe - d.toe_offset_s).tow();
  const gnss::KeplerConstants k = gnss::keplerConstants(d.system);
  const double a = b.sqrt_a * b.sqrt_a;
  const double n = std::sqrt(k.gm / (a * a * a)) + b.delta_n;
  gnss::KeplerEphemeris r;
  r.sat = b.sat;
  r.toe = r.toc = toe;
  r.week = toe.week();
  r.af0 = b.af0 + b.af1 * dt;
  r.af1 = b.af1;
  r.iode = r.iodc = (b.iod_base + index) % d.iod_modulus;
  r.crs = b.crs, r.crc = b.crc, r.cuc = b.cuc, r.cus = b.cus, r.cic = b.cic, r.cis = b.cis;
  r.delta_n = b.delta_n;
  r.m0 = wrapAngle(b.mean_anomaly + n * dt);
  r.e = b.e;
  r.sqrt_a = b.sqrt_a;
  r.omega0 =
      wrapAngle(b.node + b.node_rate * dt - k.omega_e * weeks * 604800.0 - k.omega_e * tow_shift);
  r.i0 = b.i + b.idot * dt;
  r.omega = b.omega;
  r.omega_dot = b.node_rate;
  r.idot = b.idot;
  r.accuracy = o.accuracy_m;
  r.health = 0;
  r.tgd[0] = b.tgd[0];
  r.tgd[1] = b.sat.system == gnss::System::Gps ? 0.0 : b.tgd[1];  // BGD E5b/E1, TGD2
  r.transmission_tow = toe.tow() - d.interval_s + 18.0;
  r.data_sources = b.sat.system == gnss::System::Galileo ? 517 : 0;  // I/NAV E1-B, E5b clocks
  return r;
}

void addSystem(const Design& d, int count, const ConstellationOptions& o, const GpsTime& start,
               double duration_s, Rng& rng, std::vector<gnss::KeplerEphemeris>& out) {
  const double node_origin = rng.uniform(-kPi, kPi);
  std::vector<Orbit> orbits;
  for (int k = 0; k < count; ++k) {
    const int plane = k % d.planes;
    const int slots = count / d.planes + (plane < count % d.planes ? 1 : 0);
    const int prn = d.system == gnss::System::Beidou ? beidouPrn(k) : k + 1;
    orbits.push_back(
        drawOrbit(d, o, {d.system, prn}, plane, k / d.planes, slots, node_origin, rng));
  }
  const auto step = static_cast<int64_t>(d.interval_s);
  const int64_t first = (start.wholeSeconds() / step - 1) * step;
  const int64_t last = (static_cast<int64_t>(start.wholeSeconds() + duration_s) / step + 2) * step;
  for (const Orbit& b : orbits) {
    int index = 0;
    for (int64_t toe = first; toe <= last; toe += step) {
      out.push_back(record(b, d, o, start, GpsTime(toe, 0.0) + d.toe_offset_s, index++));
    }
  }
}

}  // namespace

std::vector<gnss::KeplerEphemeris> generateEphemerides(const ConstellationOptions& o,
                                                       const GpsTime& start, double duration_s,
                                                       Rng& rng) {
  std::vector<gnss::KeplerEphemeris> out;
  const Design gps{gnss::System::Gps, 6,   26559.7e3, 55.0, 0.02, -8.1e-9,
                   o.gps_interval_s,  256, 0.0};
  Rng gps_rng = rng.fork("gps");
  addSystem(gps, static_cast<int>(o.gps_satellites), o, start, duration_s, gps_rng, out);
  if (o.galileo > 0.5) {
    const Design gal{gnss::System::Galileo, 3,    29599.8e3, 56.0, 0.002, -5.5e-9,
                     o.galileo_interval_s,  1024, 0.0};
    Rng gal_rng = rng.fork("galileo");
    addSystem(gal, static_cast<int>(o.galileo_satellites), o, start, duration_s, gal_rng, out);
  }
  if (o.beidou > 0.5) {
    const Design bds{gnss::System::Beidou, 3,  27906.1e3,     55.0, 0.003, -6.0e-9,
                     o.beidou_interval_s,  32, kBdtBehindGpst};
    Rng bds_rng = rng.fork("beidou");
    addSystem(bds, static_cast<int>(o.beidou_satellites), o, start, duration_s, bds_rng, out);
  }
  return out;
}

gnss::KlobucharParameters broadcastKlobuchar() {
  return {{1.1176e-08, 7.4506e-09, -5.9605e-08, -5.9605e-08},
          {9.0112e+04, 0.0, -1.9661e+05, -6.5536e+04}};
}

}  // namespace ommgps::sim
