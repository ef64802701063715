#pragma once
// RINEX broadcast navigation files read whole (they are small) into NavigationData:
// RINEX 2 GPS ('N') and GLONASS ('G'), RINEX 3 single-system or mixed (G, R, E, C, J;
// S and I records skipped and counted), plain or gzip. Several files merge into one set.
//
// Conversions, so that every time is GPST and every week continuous:
//  - GPS/QZSS toe from the toc's week (robust to 10-bit week fields), Galileo week = GPS
//    week (RINEX 3 aligns them), BeiDou BDT week + 1356 and BDT + 14 s;
//  - GLONASS tb and tk in UTC(SU) converted with the leap seconds of that date;
//  - positions km -> m; 'D' exponents and fields run together are read by column.
// Header: ION ALPHA/BETA (RINEX 2), IONOSPHERIC CORR GPSA/GPSB and BDSA/BDSB (RINEX 3),
// LEAP SECONDS. A malformed header or unsupported version throws InputError; a bad or
// truncated record is skipped and counted.

#include <string>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/gnss/ephemeris.hpp"
#include "ommgps/gnss/rinex_defects.hpp"

namespace ommgps::gnss {

class RinexNavigationReader {
 public:
  // Reads one file and appends its records; the first Klobuchar set and leap-second count
  // met are kept. Throws InputError (file, line, what was expected).
  void read(const std::string& path);

  const NavigationData& data() const { return data_; }
  NavigationData release() { return std::move(data_); }
  const DefectTally& defects() const { return defects_; }

 private:
  NavigationData data_;
  DefectTally defects_;
};

// One file, for the common case; defects, where given, receives the tally.
NavigationData readRinexNavigation(const std::string& path, DefectTally* defects = nullptr);

}  // namespace ommgps::gnss
