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

// BeiDou's own Klobuchar model (BDS-SIS-ICD-B1I 3.0, 5.2.4.7): slant ionospheric delay on
// B1I (m), no frequency scaling needed, from the eight BDS parameters (RINEX 3 header
// IONOSPHERIC CORR BDSA/BDSB). It differs from the GPS one: the pierce point is on a
// 375 km shell of a 6378 km Earth, the polynomials take the pierce point's geographic
// latitude, the period is capped at 172800 s and the day runs in BDT (GPST - 14 s).
double beidouKlobucharDelay(const KlobucharParameters& k, const Geodetic& receiver,
                            const AzEl& azel, const GpsTime& t);

}  // namespace ommgps::gnss
