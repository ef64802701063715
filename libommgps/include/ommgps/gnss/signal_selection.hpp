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

#include <optional>
#include <string>
#include <vector>

#include "ommgps/gnss/observation.hpp"

namespace ommgps::gnss {

// The priority list above for one system.
const std::vector<std::string>& pseudorangePriority(System sys);

struct SelectedPseudorange {
  std::string code;  // e.g. "C1C"
  double pseudorange_m = 0.0;
  std::optional<double> snr_dbhz;    // matching S code (C1C -> S1C), else any S of band 1
  int lli = 0;                       // code LLI OR matching phase LLI (C1C -> L1C)
  int ssi = 0;                       // of the code observation (0 if blank)
  std::optional<double> doppler_hz;  // matching D code (C1C -> D1C), else any D of the band
};

// The best pseudorange of a satellite by the priority above; nullopt if it has none.
std::optional<SelectedPseudorange> selectPseudorange(const SatObservation& sat);

}  // namespace ommgps::gnss
