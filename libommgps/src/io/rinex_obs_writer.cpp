#include "ommgps/io/rinex_obs_writer.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "rinex_text.hpp"
#include "text_file.hpp"

namespace ommgps::io {
namespace {

using rinex_text::headerLine;

std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string formatted(const char* format, ...) {
  char buf[128];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

std::string obsTypeLines(gnss::System system, const std::vector<std::string>& codes) {
  std::string text;
  for (size_t i = 0; i < codes.size(); i += 13) {
    std::string line = i == 0 ? formatted("%c  %3zu", static_cast<char>(system), codes.size())
                              : std::string(6, ' ');
    for (size_t j = i; j < std::min(codes.size(), i + 13); ++j) line += " " + codes[j];
    text += headerLine(line, "SYS / # / OBS TYPES");
  }
  return text;
}

std::string headerText(const RinexObsHeader& h, const GpsTime& first) {
  std::string t =
      headerLine("     3.04           OBSERVATION DATA    M: MIXED", "RINEX VERSION / TYPE");
  t += rinex_text::programLine(h.program, first);
  t += headerLine(h.marker, "MARKER NAME");
  t += headerLine("GROUND_CRAFT", "MARKER TYPE");
  t += headerLine(formatted("%-20s%-40s", "OMMGPS", "OMMGPS"), "OBSERVER / AGENCY");
  t += headerLine(formatted("%-20s%-20.20s%-20s", "0", h.receiver_type.c_str(), "0"),
                  "REC # / TYPE / VERS");
  t += headerLine(formatted("%-20s%-20.20s", "0", h.antenna_type.c_str()), "ANT # / TYPE");
  const Vec3& p = h.approx_position;
  t += headerLine(formatted("%14.4f%14.4f%14.4f", p.x(), p.y(), p.z()), "APPROX POSITION XYZ");
  t += headerLine(formatted("%14.4f%14.4f%14.4f", 0.0, 0.0, 0.0), "ANTENNA: DELTA H/E/N");
  for (const auto& [system, codes] : h.obs_types) t += obsTypeLines(system, codes);
  t += headerLine("DBHZ", "SIGNAL STRENGTH UNIT");
  t += headerLine(formatted("%10.3f", h.interval_s), "INTERVAL");
  const CalendarTime c = first.calendar();
  t += headerLine(formatted("%6d%6d%6d%6d%6d%13.7f     GPS", c.year, c.month, c.day, c.hour,
                            c.minute, c.second),
                  "TIME OF FIRST OBS");
  for (const auto& entry : h.obs_types) {
    t += headerLine(formatted("%c", static_cast<char>(entry.first)), "SYS / PHASE SHIFT");
  }
  t += headerLine(formatted("%6d", h.leap_seconds), "LEAP SECONDS");
  return t + headerLine("", "END OF HEADER");
}

std::string satelliteLine(const gnss::SatObservation& s, const std::vector<std::string>& codes) {
  std::string line = s.sat.str();
  for (const auto& code : codes) {
    const gnss::Signal* found = nullptr;
    for (const auto& sig : s.signals) {
      if (code == sig.code) found = &sig;
    }
    if (!found) {
      line += std::string(16, ' ');
      continue;
    }
    line += formatted("%14.3f", found->value);
    line += found->lli ? static_cast<char>('0' + found->lli % 10) : ' ';
    line += found->ssi ? static_cast<char>('0' + found->ssi % 10) : ' ';
  }
  line.erase(line.find_last_not_of(' ') + 1);
  return line + "\n";
}

std::string epochText(const gnss::ObservationEpoch& e, const RinexObsHeader& h) {
  std::string sats;
  int count = 0;
  for (const auto& s : e.sats) {
    const auto codes = h.obs_types.find(s.sat.system);
    if (codes == h.obs_types.end()) continue;
    sats += satelliteLine(s, codes->second);
    ++count;
  }
  const CalendarTime c = e.time.calendar();
  return formatted("> %04d %02d %02d %02d %02d%11.7f  %d%3d\n", c.year, c.month, c.day, c.hour,
                   c.minute, c.second, e.flag, count) +
         sats;
}

}  // namespace

void writeRinexObs(const std::string& path, const RinexObsHeader& header,
                   const std::vector<gnss::ObservationEpoch>& epochs) {
  if (epochs.empty()) throw std::runtime_error("no epochs to write to " + path);
  std::string text = headerText(header, epochs.front().time);
  for (const auto& e : epochs) text += epochText(e, header);
  writeTextFile(path, text, "RINEX observation file");
}

}  // namespace ommgps::io
