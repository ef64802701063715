#pragma once
// Satellite position and clock from Keplerian broadcast elements: GPS/QZSS (IS-GPS-200
// 20.3.3.4.3), Galileo (OS SIS ICD 5.1.1) and BeiDou (B1I ICD 5.2.4, including the GEO
// frame rotation). ALGORITHMS.md 7.2 [S].

#include <optional>

#include "ommgps/gnss/ephemeris.hpp"
#include "ommgps/gnss/ephemeris_state.hpp"

namespace ommgps::gnss {

// Gravitational constant and Earth rotation rate of the system's ICD.
struct KeplerConstants {
  double gm;       // m^3/s^2
  double omega_e;  // rad/s
};
KeplerConstants keplerConstants(System system);

// BeiDou GEO satellites (PRN 1-5 and 59-63) use the rotated-frame algorithm.
bool isBeidouGeo(const SatId& sat);

// Position and clock at GPST t. nullopt where Kepler's equation does not converge.
std::optional<EphemerisState> keplerState(const KeplerEphemeris& eph, const GpsTime& t);

// af0 + af1 dt + af2 dt^2 with dt = t - toc (week crossover handled by continuous time).
double keplerClockPolynomial(const KeplerEphemeris& eph, const GpsTime& t);

// Group delay (s) to subtract from the clock for a single-frequency user of the system's
// first civil signal: GPS/QZSS L1 C/A TGD; Galileo E1 BGD(E1,E5a) for F/NAV clocks and
// BGD(E1,E5b) for I/NAV clocks; BeiDou B1I TGD1.
double singleFrequencyGroupDelay(const KeplerEphemeris& eph);

// True where the Galileo record carries an I/NAV clock (RINEX data-source bits 0, 2, 9).
bool isGalileoInav(const KeplerEphemeris& eph);

}  // namespace ommgps::gnss
