#pragma once
// One receiver epoch of code observations, as the RINEX readers deliver it and the solver
// consumes it. Every signal of a satellite is kept under its RINEX 3 code so the solver
// can choose by priority (see gnss/signal_selection.hpp).

#include <string>
#include <vector>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::gnss {

enum class System : char {
  Gps = 'G',
  Glonass = 'R',
  Galileo = 'E',
  Beidou = 'C',
  Qzss = 'J',
  Sbas = 'S',
  Navic = 'I',
};

struct SatId {
  System system = System::Gps;
  int prn = 0;
  bool operator==(const SatId& o) const { return system == o.system && prn == o.prn; }
  bool operator!=(const SatId& o) const { return !(*this == o); }
  bool operator<(const SatId& o) const {
    return system != o.system ? system < o.system : prn < o.prn;
  }
  std::string str() const;  // "G05"
};

struct Signal {
  char code[4] = {0, 0, 0, 0};  // RINEX 3 observation code, e.g. "C1C", "L1C", "S1C"
  double value = 0.0;           // m for code, cycles for phase, dB-Hz for S
  int lli = 0;                  // loss-of-lock indicator (0 if blank)
  int ssi = 0;                  // signal-strength indicator 1..9 (0 if blank)
};

struct SatObservation {
  SatId sat;
  std::vector<Signal> signals;
};

struct ObservationEpoch {
  GpsTime time;  // receiver time tag, GPS time scale
  int flag = 0;  // RINEX epoch flag (0 OK, 1 power failure, 6 cycle slips ...)
  double receiver_clock_offset = 0.0;  // s, where the file gives one
  std::vector<SatObservation> sats;
};

}  // namespace ommgps::gnss
