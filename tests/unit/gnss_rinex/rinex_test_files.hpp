#pragma once
// Where the RINEX tests find their inputs: the real files of ../shared/data and the small
// hand-made ones of tests/data/rinex, and small helpers the RINEX tests share.

#include <cstring>
#include <string>

#include "../../test_support.hpp"
#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/observation.hpp"

namespace ommgps::test {

inline std::string rinexTestFile(const std::string& name) {
  return (sourceDir() / "tests" / "data" / "rinex" / name).string();
}

inline std::string sharedFile(const std::string& relative) {
  return (sharedData() / relative).string();
}

inline GpsTime gpst(int y, int mo, int d, int h, int mi, double s) {
  return GpsTime::fromCalendar({y, mo, d, h, mi, s});
}

// The signal of a satellite with a RINEX 3 code, nullptr if it has none.
inline const gnss::Signal* signal(const gnss::SatObservation& sat, const char* code) {
  for (const gnss::Signal& s : sat.signals)
    if (std::strncmp(s.code, code, 3) == 0) return &s;
  return nullptr;
}

}  // namespace ommgps::test
