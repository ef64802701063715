#pragma once
// Text pieces shared by the RINEX 3 writers (private to io).

#include <cstdio>
#include <string>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::io::rinex_text {

// A header line: content in columns 1-60, the label from column 61.
inline std::string headerLine(std::string content, const char* label) {
  content.resize(60, ' ');
  return content + label + "\n";
}

// "PGM / RUN BY / DATE", dated with a given instant so that the same trip gives the same bytes.
inline std::string programLine(const std::string& program, const GpsTime& date) {
  const CalendarTime c = date.utcCalendar();
  char buf[80];
  std::snprintf(buf, sizeof buf, "%-20.20s%-20.20s%04d%02d%02d %02d%02d%02d UTC", program.c_str(),
                "OMMGPS", c.year, c.month, c.day, c.hour, c.minute, static_cast<int>(c.second));
  return headerLine(buf, "PGM / RUN BY / DATE");
}

}  // namespace ommgps::io::rinex_text
