#pragma once
// Satellite position and clock from Keplerian broadcast elements: GPS/QZSS (IS-GPS-200
// 20.3.3.4.3), Galileo (OS SIS ICD 5.1.1) and BeiDou (B1I ICD 5.2.4, including the GEO
// frame rotation). ALGORITHMS.md 7.2 [S].

#include <optional>
#include <string>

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

// The SV health bits that concern a single-frequency user of the first civil signal. GPS,
// QZSS, BeiDou: the whole word. Galileo (RINEX 3.05 SV health: bit 0 E1-B DVS, bits 1-2
// E1-B HS, bit 3 E5a DVS, 4-5 E5a HS, 6 E5b DVS, 7-8 E5b HS): an I/NAV record's E1-B
// flags, the signal measured; an F/NAV record carries only E5a's, the other signal of the
// clock it gives the E1 user. Non-zero: the record is not used.
int signalHealth(const KeplerEphemeris& eph);

// Why signalHealth() rejects the record, e.g. "E1-B signal in test (HS 3)"; "" if it does not.
std::string signalHealthText(const KeplerEphemeris& eph);

// The broadcast orbit and clock sigma of the record (m): Galileo's SISA is that sigma
// itself (OS SIS ICD 5.1.11), the others' URA the nominal value of its index. 0 where the
// record gives none (a negative value: Galileo NAPA, "no accuracy prediction available").
double broadcastSigma(const KeplerEphemeris& eph);

}  // namespace ommgps::gnss
