#pragma once
// Private helpers shared by the RINEX readers: fixed-column fields, numbers, header labels
// and RINEX time systems. Not installed: src/gnss only.

#include <cstdint>
#include <string>
#include <string_view>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::gnss::rinex {

// Columns [start, start + width) of a line, shorter (or empty) where the line ends first.
std::string_view column(std::string_view line, size_t start, size_t width);
std::string_view trim(std::string_view text);
bool isBlank(std::string_view text);

// Strict parsers of a whole (trimmed) field; false if it is blank or not that number.
bool parseInt(std::string_view field, int& out);
bool parseInt64(std::string_view field, int64_t& out);
// Fortran reals, with 'D' or 'E' exponents, e.g. " -0.123456789012D-04", ".5e+09".
bool parseReal(std::string_view field, double& out);
// A fixed-decimal field (F14.3 observations): exact to the last digit, the same double
// that strtod gives, several times faster.
bool parseFixed(std::string_view field, double& out);

// The header label of a line (columns 61-80, trailing blanks removed).
std::string_view headerLabel(std::string_view line);

// The version in a RINEX VERSION / TYPE record, 2.xx or 3.xx; otherwise throws InputError
// naming source and line_number.
double rinexVersion(std::string_view line, const std::string& source, long line_number);

// RINEX time systems as named in TIME OF FIRST OBS: GPS, GLO, GAL, BDT, QZS, IRN.
// Default for a file of satellite system letter sys (RINEX 3.05 table A2 notes).
std::string defaultTimeSystem(char sys);
bool isKnownTimeSystem(std::string_view name);
// A calendar time in the named system, as GPS time.
GpsTime toGpsTime(const CalendarTime& t, std::string_view time_system);

// Two-digit RINEX 2 years: 80-99 are 1980-1999, 00-79 are 2000-2079.
int fullYear(int two_digit_year);

}  // namespace ommgps::gnss::rinex
