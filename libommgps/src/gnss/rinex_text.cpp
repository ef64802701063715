#include "rinex_text.hpp"

#include <cstdint>
#include <cstdlib>

#include "ommgps/core/input_error.hpp"

namespace ommgps::gnss::rinex {

std::string_view column(std::string_view line, size_t start, size_t width) {
  if (start >= line.size()) return {};
  return line.substr(start, width);
}

std::string_view trim(std::string_view text) {
  const size_t first = text.find_first_not_of(' ');
  if (first == std::string_view::npos) return {};
  const size_t last = text.find_last_not_of(' ');
  return text.substr(first, last - first + 1);
}

bool isBlank(std::string_view text) {
  return trim(text).empty();
}

bool parseInt64(std::string_view field, int64_t& out) {
  field = trim(field);
  const size_t sign = !field.empty() && (field[0] == '-' || field[0] == '+') ? 1 : 0;
  if (field.size() == sign || field.size() > 19 + sign) return false;
  uint64_t value = 0;  // 19 digits fit; past INT64_MAX (or -INT64_MIN) is refused below
  for (size_t i = sign; i < field.size(); ++i) {
    if (field[i] < '0' || field[i] > '9') return false;
    value = value * 10 + static_cast<uint64_t>(field[i] - '0');
  }
  const bool negative = field[0] == '-';
  if (value > static_cast<uint64_t>(INT64_MAX) + (negative ? 1 : 0)) return false;
  out = negative ? -static_cast<int64_t>(value - 1) - 1 : static_cast<int64_t>(value);
  return true;
}

bool parseInt(std::string_view field, int& out) {
  int64_t value = 0;
  if (!parseInt64(field, value) || value < INT32_MIN || value > INT32_MAX) return false;
  out = static_cast<int>(value);
  return true;
}

bool parseReal(std::string_view field, double& out) {
  field = trim(field);
  if (field.empty() || field.size() > 40) return false;
  char buf[48];
  for (size_t i = 0; i < field.size(); ++i)
    buf[i] = (field[i] == 'D' || field[i] == 'd') ? 'E' : field[i];
  buf[field.size()] = '\0';
  char* end = nullptr;
  out = std::strtod(buf, &end);
  return end == buf + field.size();
}

bool parseFixed(std::string_view field, double& out) {
  field = trim(field);
  if (field.empty() || field.size() > 17) return false;
  size_t i = 0;
  const bool negative = field[0] == '-';
  if (field[0] == '-' || field[0] == '+') i = 1;
  long long mantissa = 0;
  size_t dot = field.size();  // the first '.', if any
  // One test per digit: a RINEX value is some 12 digits and a point, and this runs for every
  // observation of the file.
  for (; i < field.size(); ++i) {
    const unsigned digit = static_cast<unsigned char>(field[i]) - unsigned{'0'};
    if (digit < 10) {
      mantissa = mantissa * 10 + digit;
    } else if (field[i] != '.' || dot != field.size()) {
      return false;
    } else {
      dot = i;
    }
  }
  const size_t decimals = dot == field.size() ? 0 : field.size() - dot - 1;
  const size_t digits = field.size() - (negative || field[0] == '+') - (dot != field.size());
  if (digits == 0) return false;
  static const double kPow10[] = {1,   1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7, 1e8,
                                  1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16};
  // Both operands are exact doubles (mantissa < 2^53), so the quotient is correctly rounded.
  const double value = static_cast<double>(mantissa) / kPow10[decimals];
  out = negative ? -value : value;
  return true;
}

std::string_view headerLabel(std::string_view line) {
  const std::string_view label = column(line, 60, 20);
  const size_t last = label.find_last_not_of(' ');
  return last == std::string_view::npos ? std::string_view{} : label.substr(0, last + 1);
}

double rinexVersion(std::string_view line, const std::string& source, long line_number) {
  if (headerLabel(line) != "RINEX VERSION / TYPE")
    throw InputError(source, line_number,
                     "expected the RINEX VERSION / TYPE record (label in columns 61-80)");
  double version = 0.0;
  const std::string_view field = column(line, 0, 9);
  if (!parseReal(field, version))
    throw InputError(source, line_number, "expected the RINEX version number in columns 1-9");
  if (version < 2.0 || version >= 4.0)
    throw InputError(
        source, line_number,
        "unsupported RINEX version " + std::string(trim(field)) + ": expected 2.xx or 3.xx");
  return version;
}

std::string defaultTimeSystem(char sys) {
  switch (sys) {
    case 'R':
      return "GLO";
    case 'E':
      return "GAL";
    case 'C':
      return "BDT";
    case 'J':
      return "QZS";
    case 'I':
      return "IRN";
    default:
      return "GPS";
  }
}

bool isKnownTimeSystem(std::string_view name) {
  return name == "GPS" || name == "GLO" || name == "GAL" || name == "BDT" || name == "QZS" ||
         name == "IRN";
}

GpsTime toGpsTime(const CalendarTime& t, std::string_view time_system) {
  constexpr double kBdtBehindGpst = 14.0;                // BDT = GPST - 14 s (BDS ICD 2.1, 1.3)
  if (time_system == "GLO") return GpsTime::fromUtc(t);  // RINEX GLO is UTC(SU), not +3 h
  if (time_system == "BDT") return GpsTime::fromCalendar(t) + kBdtBehindGpst;
  return GpsTime::fromCalendar(t);  // GAL, QZS and IRN are steered to GPST's second
}

int fullYear(int two_digit_year) {
  return two_digit_year < 80 ? 2000 + two_digit_year : 1900 + two_digit_year;
}

}  // namespace ommgps::gnss::rinex
