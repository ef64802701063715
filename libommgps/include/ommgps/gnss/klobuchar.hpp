#pragma once
// Klobuchar broadcast ionosphere model (IS-GPS-200 20.3.3.5.2.5; ALGORITHMS.md 7.5 [S]).

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/ephemeris.hpp"

namespace ommgps::gnss {

constexpr double kGpsL1Hz = 1575.42e6;

// Slant ionospheric group delay on GPS L1 (m) for a receiver at `receiver` (lat/lon used)
// looking at `azel`, at GPST t. Scale by (f_L1 / f)^2 for another frequency.
double klobucharDelay(const KlobucharParameters& k, const Geodetic& receiver, const AzEl& azel,
                      const GpsTime& t);

}  // namespace ommgps::gnss
