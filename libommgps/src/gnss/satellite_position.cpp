#include "ommgps/gnss/satellite_position.hpp"

#include <array>
#include <cmath>

#include "ommgps/gnss/ephemeris_glonass.hpp"
#include "ommgps/gnss/ephemeris_kepler.hpp"

namespace ommgps::gnss {
namespace {

constexpr int kClockIterations = 2;  // 7.3: the clock changes t_tx by < 1 ms, twice is exact

// A satellite clock offset beyond this is no clock (real ones are under a millisecond): a
// record claiming one (a huge or infinite polynomial term) would send the orbit models
// arbitrarily far from the reference time.
constexpr double kMaxClockOffset_s = 1.0;

template <typename ClockFn>
std::optional<GpsTime> iterateTransmissionTime(const GpsTime& signal_time, ClockFn clock) {
  double dt = 0.0;
  for (int i = 0; i < kClockIterations; ++i) {
    dt = clock(signal_time - dt);
    if (!(std::fabs(dt) <= kMaxClockOffset_s)) return std::nullopt;  // NaN too
  }
  return signal_time - dt;
}

std::optional<SatelliteAtTransmission> fromKepler(const KeplerEphemeris& eph, const GpsTime& t,
                                                  const SatelliteModel& model) {
  // 0 m (old RINEX 2 files) is covered by URA index 0; negative (Galileo NAPA) and a SISA
  // beyond the index table are unknown.
  const double broadcast = broadcastSigma(eph);
  const double sigma = broadcast > 0.0 ? broadcast : model.unknown_accuracy_sigma_m;
  if (sigma <= 0.0) return std::nullopt;
  const auto state = keplerState(eph, t);
  if (!state) return std::nullopt;
  SatelliteAtTransmission s;
  s.sat = eph.sat;
  s.transmission_time = t;
  s.position = state->position;
  s.velocity = state->velocity;
  s.clock_drift = state->clock_drift;
  s.clock_s = state->clock_s - (model.use_relativity ? 0.0 : state->relativity_s) -
              (model.use_group_delay ? singleFrequencyGroupDelay(eph) : 0.0);
  s.variance_m2 = sigma * sigma;
  return s;
}

SatelliteAtTransmission fromGlonass(const GlonassEphemeris& eph, const GpsTime& t,
                                    const SatelliteModel& model) {
  SatelliteAtTransmission s;
  s.sat = eph.sat;
  s.transmission_time = t;
  const EphemerisState state = glonassState(eph, t);
  s.position = state.position;
  s.velocity = state.velocity;
  s.clock_s = state.clock_s;
  s.clock_drift = state.clock_drift;
  s.variance_m2 = model.glonass_sigma_m * model.glonass_sigma_m;
  s.glonass_frequency = eph.frequency_number;
  return s;
}

}  // namespace

double nominalUra(double accuracy_m) {
  static constexpr std::array<double, 15> kUra = {2.4,   3.4,   4.85,   6.85,   9.65,
                                                  13.65, 24.0,  48.0,   96.0,   192.0,
                                                  384.0, 768.0, 1536.0, 3072.0, 6144.0};
  for (double u : kUra) {
    if (accuracy_m <= u) return u;
  }
  return 0.0;
}

BroadcastRecord broadcastRecord(const NavigationStore& nav, const SatId& sat,
                                const GpsTime& signal_time) {
  if (sat.system == System::Glonass) return {nullptr, nav.glonass(sat, signal_time)};
  return {nav.kepler(sat, signal_time), nullptr};
}

std::optional<GpsTime> transmissionTime(const BroadcastRecord& record, const GpsTime& signal_time) {
  if (record.glonass) {
    return iterateTransmissionTime(
        signal_time, [&](const GpsTime& t) { return glonassClock(*record.glonass, t); });
  }
  return iterateTransmissionTime(
      signal_time, [&](const GpsTime& t) { return keplerClockPolynomial(*record.kepler, t); });
}

std::optional<SatelliteAtTransmission> satelliteAt(const BroadcastRecord& record, const GpsTime& t,
                                                   const SatelliteModel& model) {
  if (record.glonass) return fromGlonass(*record.glonass, t, model);
  return fromKepler(*record.kepler, t, model);
}

std::optional<SatelliteAtTransmission> satelliteAtTransmission(const NavigationStore& nav,
                                                               const SatId& sat,
                                                               const GpsTime& receive_time,
                                                               double pseudorange_m,
                                                               const SatelliteModel& model) {
  const GpsTime signal_time = receive_time - pseudorange_m / kSpeedOfLight;
  const BroadcastRecord record = broadcastRecord(nav, sat, signal_time);
  if (!record) return std::nullopt;
  const auto t_tx = transmissionTime(record, signal_time);
  if (!t_tx) return std::nullopt;
  return satelliteAt(record, *t_tx, model);
}

double sagnacRange(const Vec3& satellite, const Vec3& receiver, Vec3* unit_los) {
  const Vec3 d = satellite - receiver;
  const double r = d.norm();
  if (unit_los) *unit_los = d / r;
  return r + wgs84::kOmegaEarth * (satellite.x() * receiver.y() - satellite.y() * receiver.x()) /
                 kSpeedOfLight;
}

}  // namespace ommgps::gnss
