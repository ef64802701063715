#pragma once
// A satellite as seen by one pseudorange: the transmission time from the receiver time tag
// and the pseudorange, the broadcast position and clock at that time, and the variance of
// the broadcast orbit and clock (ALGORITHMS.md 7.2-7.3 [S]).

#include <optional>

#include "ommgps/gnss/ephemeris_state.hpp"
#include "ommgps/gnss/navigation_store.hpp"

namespace ommgps::gnss {

struct SatelliteModel {
  bool use_group_delay = true;            // subtract TGD/BGD of the single frequency used [S]
  bool use_relativity = true;             // keep the F e sqrt(A) sin E clock term [S]
  double glonass_sigma_m = 5.0;           // m, GLONASS orbit+clock sigma (no URA broadcast) [S]
  double unknown_accuracy_sigma_m = 0.0;  // m, for a negative (unknown) URA; 0 = exclude [S]
};

struct SatelliteAtTransmission {
  SatId sat;
  GpsTime transmission_time;     // GPST, satellite clock removed
  Vec3 position = Vec3::Zero();  // m, ECEF of the transmission instant
  Vec3 velocity = Vec3::Zero();  // m/s, in that frame (the record's own derivative)
  double clock_s = 0.0;          // total satellite clock offset incl. relativity and TGD
  double clock_drift = 0.0;      // s/s, the broadcast clock's rate incl. relativity
  double variance_m2 = 0.0;      // orbit + clock (URA^2)
  int glonass_frequency = 0;     // GLONASS channel, else 0
};

// Transmission time t_tx = t_rx - P/c - dt_sv with dt_sv iterated on the clock polynomial
// (7.3), then position, velocity, full clock and its rate at t_tx. nullopt: no usable record, or
// URA unusable.
std::optional<SatelliteAtTransmission> satelliteAtTransmission(const NavigationStore& nav,
                                                               const SatId& sat,
                                                               const GpsTime& receive_time,
                                                               double pseudorange_m,
                                                               const SatelliteModel& model = {});

// The steps of satelliteAtTransmission, for who evaluates the record elsewhere than at t_tx
// (orbit_cache.hpp). The record that serves a signal sent at signal_time = t_rx - P/c, a
// Kepler or a GLONASS one; neither where the store has none.
struct BroadcastRecord {
  const KeplerEphemeris* kepler = nullptr;
  const GlonassEphemeris* glonass = nullptr;
  explicit operator bool() const { return kepler != nullptr || glonass != nullptr; }
  bool operator==(const BroadcastRecord& o) const {
    return kepler == o.kepler && glonass == o.glonass;
  }
};
BroadcastRecord broadcastRecord(const NavigationStore& nav, const SatId& sat,
                                const GpsTime& signal_time);
// t_tx of a signal sent at signal_time by the record's clock (7.3); nullopt: no clock.
std::optional<GpsTime> transmissionTime(const BroadcastRecord& record, const GpsTime& signal_time);
// The record's state at GPST t (a transmission time); nullopt where satelliteAtTransmission
// would give none.
std::optional<SatelliteAtTransmission> satelliteAt(const BroadcastRecord& record, const GpsTime& t,
                                                   const SatelliteModel& model = {});

// Nominal URA (m) of the index that covers a broadcast accuracy value (IS-GPS-200
// 20.3.3.3.1.3); 0 where the value is beyond index 14 ("use at own risk").
double nominalUra(double accuracy_m);

// Geometric range with the Earth's rotation during signal flight (Sagnac term), the one
// form used by the solver and by pseudorange corrections. unit_los: receiver to satellite.
double sagnacRange(const Vec3& satellite, const Vec3& receiver, Vec3* unit_los = nullptr);

}  // namespace ommgps::gnss
