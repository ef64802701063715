#pragma once
// The "true" atmosphere of a trip, which the broadcast models remove only in part: the
// ionosphere is Klobuchar with perturbed amplitude plus a slowly varying vertical residual;
// the troposphere is Saastamoinen with the trip's own humidity and a zenith scale error.

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/ephemeris.hpp"
#include "ommgps/simulation/random.hpp"

namespace ommgps::sim {

struct AtmosphereOptions {
  double iono_scale_mean = 1.3;       // true / broadcast Klobuchar amplitude [R]
  double iono_scale_sd = 0.2;         // its spread between trips [R]
  double iono_residual_sd_m = 0.8;    // m, vertical residual (Gauss-Markov) [R]
  double iono_residual_time_s = 900;  // s, its correlation time [R]
  double humidity_min = 0.4;          // true relative humidity, uniform between these [R]
  double humidity_max = 0.95;         // [R]
  double tropo_scale_sd = 0.02;       // zenith delay error of the standard atmosphere [R]
};

class TrueAtmosphere {
 public:
  TrueAtmosphere(const AtmosphereOptions& options, const gnss::KlobucharParameters& broadcast,
                 Rng rng);

  void advance(double dt_s);  // moves the ionospheric residual on
  double ionosphere(const Geodetic& receiver, const AzEl& azel, const GpsTime& t) const;  // m, L1
  // m; height_m orthometric.
  double troposphere(double latitude_rad, double height_m, double elevation_rad) const;

 private:
  AtmosphereOptions options_;
  gnss::KlobucharParameters truth_;
  double residual_m_ = 0.0;
  double humidity_ = 0.7;
  double tropo_scale_ = 1.0;
  Rng rng_;
};

}  // namespace ommgps::sim
