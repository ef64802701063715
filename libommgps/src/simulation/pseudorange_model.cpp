#include "ommgps/simulation/pseudorange_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "ommgps/gnss/ephemeris_kepler.hpp"
#include "ommgps/gnss/satellite_position.hpp"

namespace ommgps::sim {
namespace {

gnss::Signal signal(const char* code, double value, int ssi) {
  gnss::Signal s;
  std::memcpy(s.code, code, 3);
  s.value = value;
  s.ssi = ssi;
  return s;
}

int strengthIndicator(double cn0) {
  return std::clamp(static_cast<int>(cn0 / 6.0), 1, 9);
}

}  // namespace

std::optional<Transmission> transmission(const gnss::KeplerEphemeris& eph, const GpsTime& t_rx,
                                         const Vec3& receiver) {
  Transmission out;
  double flight = 0.075;  // s, a first guess of the signal's time of flight
  for (int i = 0; i < 4; ++i) {
    const auto state = gnss::keplerState(eph, t_rx - flight);
    if (!state) return std::nullopt;
    out.satellite = state->position;
    out.clock_s = state->clock_s - gnss::singleFrequencyGroupDelay(eph);
    out.range_m = gnss::sagnacRange(out.satellite, receiver);
    flight = out.range_m / kSpeedOfLight;
  }
  return out;
}

PseudorangeModel::PseudorangeModel(const ReceiverOptions& options, const gnss::NavigationStore& nav,
                                   std::vector<gnss::SatId> satellites, Rng rng)
    : options_(options), nav_(nav), satellites_(std::move(satellites)), rng_(rng) {}

double PseudorangeModel::multipath(const gnss::SatId& sat, double elevation) {
  const double sigma = options_.multipath_los_m * std::pow(std::cos(elevation), 2);
  const double phi = std::exp(-1.0 / options_.multipath_time_s);
  double& m = multipath_m_[sat];
  m = phi * m + std::sqrt(1.0 - phi * phi) * rng_.normal(0.0, sigma);
  return m;
}

ReceivedEpoch PseudorangeModel::observe(const GpsTime& tag, double clock_bias_s,
                                        const AntennaState& antenna, const UrbanCanyon& canyon,
                                        const TrueAtmosphere& atmosphere) {
  ReceivedEpoch out;
  out.epoch.time = tag;
  const GpsTime t_rx = tag - clock_bias_s;
  const double mask = options_.elevation_min_deg * kDegToRad;
  for (const auto& sat : satellites_) {
    const gnss::KeplerEphemeris* eph = nav_.kepler(sat, t_rx);
    if (!eph) continue;
    const auto tx = transmission(*eph, t_rx, antenna.ecef);
    if (!tx) continue;
    SatelliteLook look{sat, azimuthElevation(antenna.geodetic, tx->satellite - antenna.ecef)};
    if (look.azel.elevation < mask) continue;
    const SignalPath path = canyon.trace(antenna.street, look.azel.azimuth, look.azel.elevation);
    look.path = path.kind;
    const double mp = multipath(sat, look.azel.elevation);  // runs for every visible satellite
    look.cn0_dbhz =
        options_.cn0_horizon_dbhz +
        (options_.cn0_zenith_dbhz - options_.cn0_horizon_dbhz) * std::sin(look.azel.elevation) +
        rng_.normal(0.0, options_.cn0_sd_db) -
        (path.kind == PathKind::Reflected ? options_.cn0_nlos_loss_db : 0.0);
    look.tracked = path.kind != PathKind::Blocked && look.cn0_dbhz >= options_.cn0_track_min_dbhz;
    out.looks.push_back(look);
    if (!look.tracked) continue;
    const double canyon_error =
        path.kind == PathKind::Reflected
            ? path.extra_path_m - options_.nlos_diffuse_mean_m * std::log(1.0 - rng_.uniform())
            : mp;
    const double thermal = options_.code_sigma_45dbhz_m *
                           std::pow(10.0, (45.0 - look.cn0_dbhz) / 20.0) * rng_.normal();
    const double pseudorange =
        tx->range_m + kSpeedOfLight * (clock_bias_s - tx->clock_s) +
        atmosphere.ionosphere(antenna.geodetic, look.azel, t_rx) +
        atmosphere.troposphere(antenna.geodetic.lat, antenna.orthometric_height_m,
                               look.azel.elevation) +
        canyon_error + thermal;
    gnss::SatObservation obs;
    obs.sat = sat;
    obs.signals = {signal("C1C", pseudorange, strengthIndicator(look.cn0_dbhz)),
                   signal("S1C", look.cn0_dbhz, 0)};
    out.epoch.sats.push_back(obs);
  }
  return out;
}

}  // namespace ommgps::sim
