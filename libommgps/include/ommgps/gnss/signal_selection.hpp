#pragma once
// Which pseudorange feeds single-frequency SPP, per system: the one place this choice is
// made. The first code of the list that the satellite has (non-zero) wins:
//
//   GPS      C1C  C1W  C1X  C1P  C1L  C1S   L1 C/A first (the paper's "C1"; P1 if that is
//                                           all a receiver gives, ALGORITHMS.md 7.1)
//   GLONASS  C1C  C1P                       G1 C/A, then P
//   Galileo  C1C  C1X  C1B                  E1 pilot (C), data+pilot (X), data (B)
//   BeiDou   C2I  C2X  C1P  C1X  C1D        B1I (the broadcast TGD1 refers to it), then B1C
//   QZSS     C1C  C1X  C1L  C1S             L1 C/A, then L1C
//   SBAS     C1C
//   NavIC    C5A  C5X                       L5 SPS
//
// These are the L1-band signals whose broadcast clocks and group delays the single-
// frequency SPP of ALGORITHMS.md section 7 assumes; no other band is used.
//
// precision_first (SppOptions::precision_code_first, on by default, issue 15) puts GPS's
// C1W and GLONASS's C1P first where a receiver tracks them. The GPS LNAV clock and its
// TGD are those of the P(Y) code (IS-GPS-200 20.3.3.3.3.2); a C/A pseudorange carries on
// top the satellite's P1-C1 code bias, up to +-0.3 m, constant for hours, which only the
// CNAV ISC or an external DCB file would remove. On ESBC 2020-177 (a geodetic receiver
// with C1W) the GPS horizontal p50 falls from 0.728 m to 0.532 m (rnx2rtkp, on C1C: 0.728
// m); G1 P before C/A moves GLONASS's from 1.697 m to 1.620 m.

#include <optional>
#include <string>
#include <vector>

#include "ommgps/gnss/observation.hpp"

namespace ommgps::gnss {

// The priority list above for one system.
const std::vector<std::string>& pseudorangePriority(System sys, bool precision_first = false);

struct SelectedPseudorange {
  std::string code;  // e.g. "C1C"
  double pseudorange_m = 0.0;
  std::optional<double> snr_dbhz;    // matching S code (C1C -> S1C), else any S of band 1
  int lli = 0;                       // code LLI OR matching phase LLI (C1C -> L1C)
  int ssi = 0;                       // of the code observation (0 if blank)
  std::optional<double> doppler_hz;  // matching D code (C1C -> D1C), else any D of the band
};

// The best pseudorange of a satellite by the priority above; nullopt if it has none.
std::optional<SelectedPseudorange> selectPseudorange(const SatObservation& sat,
                                                     bool precision_first = false);

}  // namespace ommgps::gnss
