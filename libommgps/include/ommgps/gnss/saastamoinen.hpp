#pragma once
// Saastamoinen tropospheric delay with a standard atmosphere (ALGORITHMS.md 7.6 [S]).

#include "ommgps/core/geodesy.hpp"

namespace ommgps::gnss {

struct StandardAtmosphere {
  double relative_humidity = 0.7;  // 0..1, ALGORITHMS.md 7.6 [S]
};

// Slant delay (m) at the receiver's latitude and height (m; -100 m .. 10 km, else 0) for
// a satellite at `elevation_rad` (> 0, else 0). The zenith delays are mapped by 1/cos z.
double saastamoinenDelay(double latitude_rad, double height_m, double elevation_rad,
                         const StandardAtmosphere& atmosphere = {});

}  // namespace ommgps::gnss
