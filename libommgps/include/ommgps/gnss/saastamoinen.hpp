#pragma once
// Saastamoinen tropospheric delay with a standard atmosphere (ALGORITHMS.md 7.6 [S]).

#include <optional>

#include "ommgps/core/geodesy.hpp"

namespace ommgps::gnss {

struct StandardAtmosphere {
  double relative_humidity = 0.7;  // 0..1, ALGORITHMS.md 7.6 [S]
};

// Slant delay (m) at the receiver's latitude and height (m; -100 m .. 10 km, else 0) for
// a satellite at `elevation_rad` (> 0, else 0). The zenith delays are mapped by 1/cos z.
double saastamoinenDelay(double latitude_rad, double height_m, double elevation_rad,
                         const StandardAtmosphere& atmosphere = {});

// The same in two steps, for many satellites seen from one receiver: its zenith delay (m,
// hydrostatic and wet; nullopt outside -100 m .. 10 km), then that mapped to an elevation.
std::optional<double> saastamoinenZenith(double latitude_rad, double height_m,
                                         const StandardAtmosphere& atmosphere = {});
double saastamoinenSlant(const std::optional<double>& zenith_m, double elevation_rad);

}  // namespace ommgps::gnss
