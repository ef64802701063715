#include "ommgps/simulation/pseudorange_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "ommgps/gnss/ephemeris_kepler.hpp"
#include "ommgps/gnss/klobuchar.hpp"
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

// Thermal noise grows as C/N0 falls: sigma(cn0) = sigma(45 dB-Hz) * this.
double noiseScale(double cn0_dbhz) {
  return std::pow(10.0, (45.0 - cn0_dbhz) / 20.0);
}

constexpr double kBeidouB1iHz = 1561.098e6;
constexpr int kLliLossOfLock = 1;  // RINEX LLI bit 0: lost lock, cycle slip possible
// A new arc's ambiguity is any integer: receivers start their count anywhere.
constexpr double kAmbiguitySpanCycles = 1e6;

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

double carrierHz(gnss::System system) {
  return system == gnss::System::Beidou ? kBeidouB1iHz : gnss::kGpsL1Hz;
}

std::vector<std::string> observationCodes(gnss::System system) {
  if (system == gnss::System::Beidou) return {"C2I", "L2I", "D2I", "S2I"};  // RINEX 3.03+
  return {"C1C", "L1C", "D1C", "S1C"};
}

PseudorangeModel::PseudorangeModel(const ReceiverOptions& options, const gnss::NavigationStore& nav,
                                   std::vector<gnss::SatId> satellites, Rng rng)
    : options_(options), nav_(nav), satellites_(std::move(satellites)), rng_(rng) {}

PseudorangeModel::Streams& PseudorangeModel::streams(gnss::System system) {
  auto it = streams_.find(system);
  if (it == streams_.end()) {
    const std::string name(1, static_cast<char>(system));
    // GPS code keeps the model's own stream, as it drew before other signals were simulated.
    Rng code = system == gnss::System::Gps ? rng_ : rng_.fork("code-" + name);
    it = streams_.emplace(system, Streams{code, rng_.fork("carrier-" + name)}).first;
  }
  return it->second;
}

double PseudorangeModel::multipath(const gnss::SatId& sat, double elevation, Rng& rng) {
  const double sigma = options_.multipath_los_m * std::pow(std::cos(elevation), 2);
  const double phi = std::exp(-1.0 / options_.multipath_time_s);
  double& m = multipath_m_[sat];
  m = phi * m + std::sqrt(1.0 - phi * phi) * rng.normal(0.0, sigma);
  return m;
}

std::optional<SignalTruth> PseudorangeModel::truthOf(const gnss::KeplerEphemeris& eph,
                                                     const Transmission& tx, const GpsTime& t_rx,
                                                     const AntennaState& antenna, const AzEl& azel,
                                                     const TrueAtmosphere& atmosphere) const {
  // Rates by a central difference of the whole transmission solution, the antenna moving on.
  constexpr double h = 0.05;  // s
  const auto before = transmission(eph, t_rx - h, antenna.ecef - h * antenna.velocity);
  const auto after = transmission(eph, t_rx + h, antenna.ecef + h * antenna.velocity);
  if (!before || !after) return std::nullopt;
  const double ratio = gnss::kGpsL1Hz / carrierHz(eph.sat.system);
  SignalTruth t;
  t.range_m = tx.range_m;
  t.range_rate_mps = (after->range_m - before->range_m) / (2.0 * h);
  t.satellite_clock_s = tx.clock_s;
  t.satellite_clock_drift = (after->clock_s - before->clock_s) / (2.0 * h);
  t.iono_m = atmosphere.ionosphere(antenna.geodetic, azel, t_rx) * (ratio * ratio);
  t.tropo_m =
      atmosphere.troposphere(antenna.geodetic.lat, antenna.orthometric_height_m, azel.elevation);
  return t;
}

std::optional<SatelliteLook> PseudorangeModel::receive(const gnss::SatId& sat, const GpsTime& t_rx,
                                                       const ReceiverClockSample& clock,
                                                       const Surroundings& where,
                                                       gnss::SatObservation& obs) {
  const gnss::KeplerEphemeris* eph = nav_.kepler(sat, t_rx);
  if (!eph) return std::nullopt;
  const auto tx = transmission(*eph, t_rx, where.antenna.ecef);
  if (!tx) return std::nullopt;
  SatelliteLook look;
  look.sat = sat;
  look.azel = azimuthElevation(where.antenna.geodetic, tx->satellite - where.antenna.ecef);
  if (look.azel.elevation < options_.elevation_min_deg * kDegToRad) return std::nullopt;
  Rng& rng = streams(sat.system).code;
  const SignalPath path =
      where.canyon.trace(where.antenna.street, look.azel.azimuth, look.azel.elevation);
  look.path = path.kind;
  const double mp = multipath(sat, look.azel.elevation, rng);  // runs for every visible satellite
  look.cn0_dbhz =
      options_.cn0_horizon_dbhz +
      (options_.cn0_zenith_dbhz - options_.cn0_horizon_dbhz) * std::sin(look.azel.elevation) +
      rng.normal(0.0, options_.cn0_sd_db) -
      (path.kind == PathKind::Reflected ? options_.cn0_nlos_loss_db : 0.0);
  look.tracked = path.kind != PathKind::Blocked && look.cn0_dbhz >= options_.cn0_track_min_dbhz;
  if (!look.tracked) return look;
  const auto truth = truthOf(*eph, *tx, t_rx, where.antenna, look.azel, where.atmosphere);
  if (!truth) return std::nullopt;
  look.truth = *truth;
  look.truth.canyon_m =
      path.kind == PathKind::Reflected
          ? path.extra_path_m - options_.nlos_diffuse_mean_m * std::log(1.0 - rng.uniform())
          : mp;
  const double thermal = options_.code_sigma_45dbhz_m * noiseScale(look.cn0_dbhz) * rng.normal();
  const double pseudorange = look.truth.range_m +
                             kSpeedOfLight * (clock.bias_s - look.truth.satellite_clock_s) +
                             look.truth.iono_m + look.truth.tropo_m + look.truth.canyon_m + thermal;
  const auto codes = observationCodes(sat.system);
  obs.sat = sat;
  obs.signals = {signal(codes[0].c_str(), pseudorange, strengthIndicator(look.cn0_dbhz))};
  carrier(look, clock, obs);
  obs.signals.push_back(signal(codes[3].c_str(), look.cn0_dbhz, 0));
  return look;
}

void PseudorangeModel::carrier(SatelliteLook& look, const ReceiverClockSample& clock,
                               gnss::SatObservation& obs) {
  Rng& rng = streams(look.sat.system).carrier;
  const auto codes = observationCodes(look.sat.system);
  const SignalTruth& t = look.truth;
  const double lambda = kSpeedOfLight / carrierHz(look.sat.system);
  const double scale = noiseScale(look.cn0_dbhz);
  const bool los = look.path == PathKind::LineOfSight;
  const double rate_sigma =
      los ? options_.doppler_sigma_45dbhz_mps * scale
          : std::hypot(options_.doppler_sigma_45dbhz_mps * scale, options_.doppler_nlos_sigma_mps);
  const double rate = t.range_rate_mps + kSpeedOfLight * (clock.drift - t.satellite_clock_drift) +
                      rate_sigma * rng.normal();
  if (los) {
    const auto [arc, fresh] = ambiguity_.try_emplace(look.sat, 0.0);
    if (fresh) arc->second = std::round(rng.uniform(-kAmbiguitySpanCycles, kAmbiguitySpanCycles));
    look.phase = true;
    look.lost_lock = fresh;
    look.truth.ambiguity_cycles = arc->second;
    const double phase_m = t.range_m + kSpeedOfLight * (clock.bias_s - t.satellite_clock_s) +
                           t.tropo_m - t.iono_m +
                           options_.phase_sigma_45dbhz_m * scale * rng.normal();
    gnss::Signal l = signal(codes[1].c_str(), phase_m / lambda + arc->second, 0);
    l.lli = fresh ? kLliLossOfLock : 0;
    obs.signals.push_back(l);
  }
  obs.signals.push_back(signal(codes[2].c_str(), -rate / lambda, 0));
}

ReceivedEpoch PseudorangeModel::observe(const GpsTime& tag, const ReceiverClockSample& clock,
                                        const AntennaState& antenna, const UrbanCanyon& canyon,
                                        const TrueAtmosphere& atmosphere) {
  ReceivedEpoch out;
  out.epoch.time = tag;
  const GpsTime t_rx = tag - clock.bias_s;
  const Surroundings where{antenna, canyon, atmosphere};
  for (const auto& sat : satellites_) {
    gnss::SatObservation obs;
    const auto look = receive(sat, t_rx, clock, where, obs);
    if (!look || !look->phase) ambiguity_.erase(sat);  // the arc ends; the next one slips
    if (!look) continue;
    out.looks.push_back(*look);
    if (look->tracked) out.epoch.sats.push_back(std::move(obs));
  }
  return out;
}

}  // namespace ommgps::sim
