#pragma once
// RINEX observation codes. Inside OMMGPS every signal is named by its RINEX 3 code
// (type C/L/D/S, band digit, tracking attribute letter); RINEX 2 names are mapped once,
// on reading, by the table below (after RINEX 2.11 section 10.1 and RINEX 3.05 5.1):
//
//   RINEX 2   GPS   GLONASS  Galileo  BeiDou(2.12)  QZSS(2.12)  SBAS
//   C1        C1C   C1C      C1X      -             C1C         C1C
//   P1        C1W   C1P      -        -             -           -
//   C2        C2X   C2C      -        C2I           C2X         -
//   P2        C2W   C2P      -        -             -           -
//   C5        C5X   -        C5X      -             C5X         C5X
//   C6        -     -        C6X      C6I           C6X         -
//   C7        -     -        C7X      C7I           -           -
//   C8        -     -        C8X      -             -           -
// The same for phase L, Doppler D and strength S (L1 -> L1C for GPS; L2 -> L2W, the
// band-2 phase of a RINEX 2 geodetic receiver being semi-codeless P(Y) tracking; GLONASS
// L1/L2 -> L1C/L2P). RINEX 2 C2 for GPS is L2C (spec 2.11), tracked as I+Q (X). RINEX 2
// Galileo signals carry no attribute, hence X. BeiDou "2" is B1I in RINEX 2.12 usage.

#include <string>
#include <string_view>

#include "ommgps/gnss/observation.hpp"

namespace ommgps::gnss {

// The RINEX 3 code for a RINEX 2 name recorded for a satellite of system sys; empty where
// the name means nothing for that system (e.g. P1 for Galileo).
std::string rinex3CodeFromRinex2(std::string_view rinex2_name, System sys);

// True for a RINEX 2 name known to the table (C1, P2, L1, S5, D7 ...), whatever system.
bool isKnownRinex2Name(std::string_view rinex2_name);

// The name RINEX 3.03 and later give a code that a file of `version` lists for system sys.
// RINEX 3.02 (only) named BeiDou B1I, 1561.098 MHz, band 1: C1I, L1Q, D1X, S1I ...; 3.01
// and 3.03 name it band 2, C2I (3.03 release notes: "changed the BeiDou B1 observation
// codes back to the RINEX 3.01 convention"), and 3.04 gave band 1 to B1C (C1D, C1P, C1X).
// Every other code is returned as it is.
std::string currentRinex3Code(std::string code, System sys, double version);

// True for a well-formed RINEX 3 code: type C/L/D/S/X, band 1-9, attribute letter.
bool isRinex3Code(std::string_view code);

// The system of a RINEX satellite letter ('G', 'R', ...; ' ' is GPS in RINEX 2), false if
// the letter is unknown.
bool systemFromLetter(char letter, System& sys);

}  // namespace ommgps::gnss
