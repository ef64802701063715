#include "ommgps/simulation/atmosphere_errors.hpp"

#include <algorithm>
#include <cmath>

#include "ommgps/gnss/klobuchar.hpp"
#include "ommgps/gnss/saastamoinen.hpp"

namespace ommgps::sim {

TrueAtmosphere::TrueAtmosphere(const AtmosphereOptions& options,
                               const gnss::KlobucharParameters& broadcast, Rng rng)
    : options_(options), truth_(broadcast), rng_(rng) {
  const double scale = std::max(0.2, rng_.normal(options.iono_scale_mean, options.iono_scale_sd));
  for (double& a : truth_.alpha) a *= scale;
  residual_m_ = rng_.normal(0.0, options.iono_residual_sd_m);
  humidity_ = rng_.uniform(options.humidity_min, options.humidity_max);
  tropo_scale_ = 1.0 + rng_.normal(0.0, options.tropo_scale_sd);
}

void TrueAtmosphere::advance(double dt_s) {
  const double phi = std::exp(-dt_s / options_.iono_residual_time_s);
  residual_m_ = phi * residual_m_ +
                std::sqrt(1.0 - phi * phi) * rng_.normal(0.0, options_.iono_residual_sd_m);
}

double TrueAtmosphere::ionosphere(const Geodetic& receiver, const AzEl& azel,
                                  const GpsTime& t) const {
  const double semicircles = azel.elevation / kPi;
  const double obliquity = 1.0 + 16.0 * std::pow(0.53 - semicircles, 3);  // Klobuchar's F
  return std::max(0.0, gnss::klobucharDelay(truth_, receiver, azel, t) + obliquity * residual_m_);
}

double TrueAtmosphere::troposphere(double latitude_rad, double height_m,
                                   double elevation_rad) const {
  return tropo_scale_ * gnss::saastamoinenDelay(latitude_rad, height_m, elevation_rad, {humidity_});
}

}  // namespace ommgps::sim
