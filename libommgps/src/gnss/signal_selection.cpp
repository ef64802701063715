#include "ommgps/gnss/signal_selection.hpp"

namespace ommgps::gnss {
namespace {

// code: three characters. Compared in place: strncmp's call was most of this search.
const Signal* findSignal(const SatObservation& sat, const char* code) {
  for (const Signal& s : sat.signals)
    if (s.code[0] == code[0] && s.code[1] == code[1] && s.code[2] == code[2]) return &s;
  return nullptr;
}

// The signal of another type on the same band, same tracking first (C1C -> S1C), else any
// (RINEX 2 gives S1 -> S1C also for the P1 -> C1W code).
const Signal* companion(const SatObservation& sat, const std::string& code, char type) {
  const char other[4] = {type, code[1], code[2], 0};
  if (const Signal* exact = findSignal(sat, other)) return exact;
  for (const Signal& s : sat.signals)
    if (s.code[0] == type && s.code[1] == code[1]) return &s;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& pseudorangePriority(System sys, bool precision_first) {
  static const std::vector<std::string> gps{"C1C", "C1W", "C1X", "C1P", "C1L", "C1S"};
  static const std::vector<std::string> gps_p{"C1W", "C1C", "C1X", "C1P", "C1L", "C1S"};
  static const std::vector<std::string> glonass{"C1C", "C1P"};
  static const std::vector<std::string> glonass_p{"C1P", "C1C"};
  static const std::vector<std::string> galileo{"C1C", "C1X", "C1B"};
  static const std::vector<std::string> beidou{"C2I", "C2X", "C1P", "C1X", "C1D"};
  static const std::vector<std::string> qzss{"C1C", "C1X", "C1L", "C1S"};
  static const std::vector<std::string> sbas{"C1C"};
  static const std::vector<std::string> navic{"C5A", "C5X"};
  switch (sys) {
    case System::Gps:
      return precision_first ? gps_p : gps;
    case System::Glonass:
      return precision_first ? glonass_p : glonass;
    case System::Galileo:
      return galileo;
    case System::Beidou:
      return beidou;
    case System::Qzss:
      return qzss;
    case System::Sbas:
      return sbas;
    case System::Navic:
      return navic;
  }
  return gps;
}

std::optional<SelectedPseudorange> selectPseudorange(const SatObservation& sat,
                                                     bool precision_first) {
  for (const std::string& code : pseudorangePriority(sat.sat.system, precision_first)) {
    const Signal* pr = findSignal(sat, code.c_str());
    if (pr == nullptr || pr->value == 0.0) continue;
    SelectedPseudorange out;
    out.code = code;
    out.pseudorange_m = pr->value;
    out.ssi = pr->ssi;
    out.lli = pr->lli;
    if (const Signal* phase = companion(sat, code, 'L')) out.lli |= phase->lli;
    if (const Signal* snr = companion(sat, code, 'S'); snr != nullptr && snr->value > 0.0)
      out.snr_dbhz = snr->value;
    if (const Signal* d = companion(sat, code, 'D'); d != nullptr && d->value != 0.0)
      out.doppler_hz = d->value;
    return out;
  }
  return std::nullopt;
}

}  // namespace ommgps::gnss
