#include "ommgps/gnss/measurement_model.hpp"

#include <algorithm>
#include <cmath>

#include "ommgps/gnss/klobuchar.hpp"
#include "ommgps/gnss/saastamoinen.hpp"
#include "ommgps/gnss/signal_selection.hpp"

namespace ommgps::gnss {
namespace {

constexpr double kMinAprioriRadius = 1e6;  // m; closer to the geocentre means "no position"

bool plausible(const SatId& sat, double pr, const SppOptions& o) {
  const bool high = sat.system == System::Beidou || sat.system == System::Qzss;
  return pr >= o.pr_min_m && pr <= (high ? o.pr_max_high_orbit_m : o.pr_max_m);
}

}  // namespace

double carrierHz(const SatelliteAtTransmission& s) {
  switch (s.sat.system) {
    case System::Beidou:
      return 1561.098e6;
    case System::Glonass:
      return 1602.0e6 + 0.5625e6 * s.glonass_frequency;
    default:
      return kGpsL1Hz;
  }
}

std::vector<SppCandidate> MeasurementModel::candidates(const ObservationEpoch& epoch) const {
  std::vector<SppCandidate> out;
  out.reserve(epoch.sats.size());
  std::vector<SatId> seen;  // a few tens: a vector beats a set's node per satellite
  seen.reserve(epoch.sats.size());
  for (const auto& obs : epoch.sats) {
    if (std::find(o_.systems.begin(), o_.systems.end(), obs.sat.system) == o_.systems.end()) {
      continue;
    }
    // A duplicate record: keep the first (7.11).
    if (std::find(seen.begin(), seen.end(), obs.sat) != seen.end()) continue;
    seen.push_back(obs.sat);
    const auto sig = selectPseudorange(obs, o_.precision_code_first);
    if (!sig || !plausible(obs.sat, sig->pseudorange_m, o_)) continue;
    const auto sat = orbits_ ? orbits_->atTransmission(obs.sat, epoch.time, sig->pseudorange_m)
                             : satelliteAtTransmission(nav_, obs.sat, epoch.time,
                                                       sig->pseudorange_m, o_.satellite);
    if (sat) out.push_back({*sat, sig->pseudorange_m, sig->snr_dbhz.value_or(0.0), sig->code});
  }
  return out;
}

std::optional<double> MeasurementModel::ionosphere(const SatelliteAtTransmission& sat,
                                                   const Geodetic& geo, const AzEl& azel,
                                                   const GpsTime& t) const {
  // BeiDou's own parameters describe its own model on B1I; without them the GPS set,
  // scaled to the carrier, serves every system (as RTKLIB 2.4.3 does).
  if (sat.sat.system == System::Beidou && nav_.beidouKlobuchar()) {
    return beidouKlobucharDelay(*nav_.beidouKlobuchar(), geo, azel, t);
  }
  const auto& k = nav_.klobuchar();
  if (!k) return std::nullopt;
  const double scale = kGpsL1Hz / carrierHz(sat);
  return klobucharDelay(*k, geo, azel, t) * scale * scale;
}

double MeasurementModel::cn0Factor(double snr_dbhz) const {
  if (o_.cn0_ref_dbhz <= 0.0 || snr_dbhz <= 0.0 || snr_dbhz >= o_.cn0_ref_dbhz) return 1.0;
  return std::pow(10.0, (o_.cn0_ref_dbhz - snr_dbhz) / 10.0);
}

MeasurementModel::Receiver MeasurementModel::receiver(const Vec3& rx, const Geodetic& geo) const {
  return {rx, geo, enuRotation(geo.lat, geo.lon),
          saastamoinenZenith(geo.lat, geo.h, o_.atmosphere)};
}

std::vector<SppSatellite> MeasurementModel::evaluateAll(const std::vector<SppCandidate>& sats,
                                                        const GpsTime& t, const Vec3& rx) const {
  const Receiver r = receiver(rx, ecefToGeodetic(rx));
  std::vector<SppSatellite> out(sats.size());
  for (std::size_t i = 0; i < sats.size(); ++i) evaluate(sats[i], t, r, true, out[i]);
  return out;
}

void MeasurementModel::evaluate(const SppCandidate& c, const GpsTime& t, const Vec3& rx,
                                const Geodetic& geo, bool atmosphere, SppSatellite& u) const {
  evaluate(c, t, receiver(rx, geo), atmosphere, u);
}

void MeasurementModel::evaluate(const SppCandidate& c, const GpsTime& t, const Receiver& rx,
                                bool atmosphere, SppSatellite& u) const {
  u.sat = c.sat.sat;
  u.position = c.sat.position;
  u.clock_s = c.sat.clock_s;
  u.pseudorange_m = c.pseudorange_m;
  u.azel = azimuthElevation(rx.enu, (c.sat.position - rx.ecef).normalized());
  const bool models = atmosphere && rx.ecef.norm() > kMinAprioriRadius;
  double var_iono = 0.0;
  u.iono_m = 0.0;
  if (models && o_.use_ionosphere) {
    if (const auto iono = ionosphere(c.sat, rx.geo, u.azel, t)) {
      u.iono_m = *iono;
      // The factor is a fraction of the delay on GPS L1 (RTKLIB's ERR_BRDCI), whatever the
      // carrier: of the carrier's own delay it would put BeiDou's variance 3.6 % and
      // GLONASS's 7 % off (measured: 1 mm worse on ESBC's BeiDou p95, 2 cm on smartLoc's
      // G,R p95).
      const double l1_delay = u.iono_m * std::pow(carrierHz(c.sat) / kGpsL1Hz, 2);
      var_iono = std::pow(o_.iono_sigma_factor * l1_delay, 2);
    } else {
      var_iono = o_.iono_absent_sigma_m * o_.iono_absent_sigma_m;
    }
  }
  const double sin_el = std::sin(u.azel.elevation);
  u.tropo_m =
      models && o_.use_troposphere ? saastamoinenSlant(rx.tropo_zenith_m, u.azel.elevation) : 0.0;
  const double var_tropo =
      models && o_.use_troposphere ? std::pow(o_.tropo_sigma_m / (sin_el + 0.1), 2) : 0.0;
  u.corrected_pseudorange_m =
      c.pseudorange_m + kSpeedOfLight * c.sat.clock_s - u.iono_m - u.tropo_m;
  if (o_.weighting == SppWeighting::Uniform) {
    u.weight = 1.0;
    return;
  }
  const double s = std::max(sin_el, 0.05);  // no infinite sigma below the horizon
  const double elevation_term = o_.weighting == SppWeighting::ElevationLinear
                                    ? o_.sigma_b_m * o_.sigma_b_m / s
                                    : std::pow(o_.sigma_b_m / s, 2);
  const double system = c.sat.sat.system == System::Glonass ? o_.glonass_code_factor : 1.0;
  const double code =
      (o_.sigma_a_m * o_.sigma_a_m + elevation_term) * system * system * cn0Factor(c.snr_dbhz);
  const double var = code + o_.broadcast_variance_factor * c.sat.variance_m2 + var_iono +
                     var_tropo + o_.sigma_codebias_m * o_.sigma_codebias_m;
  u.weight = 1.0 / var;
}

}  // namespace ommgps::gnss
