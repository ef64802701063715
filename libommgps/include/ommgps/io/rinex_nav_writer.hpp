#pragma once
// RINEX 3.04 navigation files of GPS, Galileo and BeiDou broadcast records (the simulator's
// output). Numbers are written in the D19.12 layout, about 13 significant digits; asWritten() gives
// the values a reader gets back, so that pseudoranges can be made consistent with the file
// as written rather than with the unrounded elements.

#include <string>

#include "ommgps/gnss/ephemeris.hpp"

namespace ommgps::io {

std::string formatNavNumber(double value);  // "%19.12E"
gnss::KeplerEphemeris asWritten(const gnss::KeplerEphemeris& record);
gnss::KlobucharParameters asWritten(const gnss::KlobucharParameters& klobuchar);

// Writes the Kepler records (GPS, Galileo and BeiDou; BeiDou in BDT) and, where present, the GPS
// Klobuchar header lines. `program` and `date` fill "PGM / RUN BY / DATE". Throws
// std::runtime_error where the file cannot be written.
void writeRinexNav(const std::string& path, const gnss::NavigationData& nav,
                   const std::string& program, const GpsTime& date);

}  // namespace ommgps::io
