#include "ommgps/core/gps_time.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace ommgps {
namespace {

constexpr int64_t kSecondsPerDay = 86400;

// Days from 1970-01-01 for a proleptic Gregorian date (Howard Hinnant's algorithm).
constexpr int64_t daysFromCivil(int y, int m, int d) {
  y -= m <= 2;
  const int64_t era = (y >= 0 ? y : y - 399) / 400;
  const int64_t yoe = y - era * 400;
  const int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

void civilFromDays(int64_t z, int& y, int& m, int& d) {
  z += 719468;
  const int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const int64_t doe = z - era * 146097;
  const int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const int64_t mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + era * 400 + (m <= 2));
}

// constexpr: a GpsTime made during another file's static initialisation needs it already.
constexpr int64_t kGpsEpochDays = daysFromCivil(1980, 1, 6);
static_assert(kGpsEpochDays == 3657, "1980-01-06 is day 3657 of the Unix epoch");

int64_t secondsSinceGpsEpoch(int y, int mo, int d, int h, int mi) {
  return (daysFromCivil(y, mo, d) - kGpsEpochDays) * kSecondsPerDay + h * 3600 + mi * 60;
}

struct LeapSecond {
  int year, month, gps_minus_utc;
};
// Dates (UTC, first day of the month) from which GPST - UTC takes the given value.
constexpr std::array<LeapSecond, 18> kLeapSeconds{{{1981, 7, 1},
                                                   {1982, 7, 2},
                                                   {1983, 7, 3},
                                                   {1985, 7, 4},
                                                   {1988, 1, 5},
                                                   {1990, 1, 6},
                                                   {1991, 1, 7},
                                                   {1992, 7, 8},
                                                   {1993, 7, 9},
                                                   {1994, 7, 10},
                                                   {1996, 1, 11},
                                                   {1997, 7, 12},
                                                   {1999, 1, 13},
                                                   {2006, 1, 14},
                                                   {2009, 1, 15},
                                                   {2012, 7, 16},
                                                   {2015, 7, 17},
                                                   {2017, 1, 18}}};

CalendarTime calendarFrom(int64_t whole, double frac) {
  int64_t days = whole / kSecondsPerDay;
  int64_t sod = whole % kSecondsPerDay;
  if (sod < 0) {
    sod += kSecondsPerDay;
    --days;
  }
  CalendarTime c;
  civilFromDays(days + kGpsEpochDays, c.year, c.month, c.day);
  c.hour = static_cast<int>(sod / 3600);
  c.minute = static_cast<int>(sod % 3600 / 60);
  c.second = static_cast<double>(sod % 60) + frac;
  return c;
}

bool parseDigits(std::string_view s, size_t pos, size_t n, int& out) {
  if (pos + n > s.size()) return false;
  out = 0;
  for (size_t i = pos; i < pos + n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    out = out * 10 + (s[i] - '0');
  }
  return true;
}

}  // namespace

int leapSecondsAtUtc(int64_t utc_seconds) {
  int leap = 0;
  for (const auto& l : kLeapSeconds) {
    if (utc_seconds >= secondsSinceGpsEpoch(l.year, l.month, 1, 0, 0)) leap = l.gps_minus_utc;
  }
  return leap;
}

GpsTime GpsTime::fromWeekTow(int week, double tow) {
  return GpsTime(static_cast<int64_t>(week) * kSecondsPerWeek, 0.0) + tow;
}

GpsTime GpsTime::fromCalendar(const CalendarTime& c) {
  return GpsTime(secondsSinceGpsEpoch(c.year, c.month, c.day, c.hour, c.minute), 0.0) + c.second;
}

GpsTime GpsTime::fromUtc(const CalendarTime& c) {
  const GpsTime as_if_gps = fromCalendar(c);
  return as_if_gps + leapSecondsAtUtc(as_if_gps.wholeSeconds());
}

GpsTime GpsTime::fromPosix(double seconds) {
  const double whole = std::floor(seconds);
  const GpsTime as_if_gps(static_cast<int64_t>(whole) - kEpochPosix, seconds - whole);
  return as_if_gps + leapSecondsAtUtc(as_if_gps.wholeSeconds());
}

std::optional<GpsTime> GpsTime::parseIso(std::string_view s) {
  CalendarTime c;
  int sec = 0;
  if (!parseDigits(s, 0, 4, c.year) || s.size() < 19 || s[4] != '-' ||
      !parseDigits(s, 5, 2, c.month) || s[7] != '-' || !parseDigits(s, 8, 2, c.day) ||
      (s[10] != 'T' && s[10] != ' ') || !parseDigits(s, 11, 2, c.hour) || s[13] != ':' ||
      !parseDigits(s, 14, 2, c.minute) || s[16] != ':' || !parseDigits(s, 17, 2, sec)) {
    return std::nullopt;
  }
  if (c.month < 1 || c.month > 12 || c.day < 1 || c.day > 31 || c.hour > 23 || c.minute > 59 ||
      sec > 60) {
    return std::nullopt;
  }
  size_t pos = 19;
  double frac = 0.0;
  if (pos < s.size() && s[pos] == '.') {
    double scale = 0.1;
    ++pos;
    const size_t start = pos;
    while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') {
      frac += (s[pos] - '0') * scale;
      scale *= 0.1;
      ++pos;
    }
    if (pos == start) return std::nullopt;
  }
  c.second = sec + frac;
  if (pos == s.size()) return fromCalendar(c);
  int offset_minutes = 0;
  if (s[pos] == 'Z' && pos + 1 == s.size()) {
    offset_minutes = 0;
  } else if (s[pos] == '+' || s[pos] == '-') {
    int oh = 0, om = 0;
    const bool colon = pos + 3 < s.size() && s[pos + 3] == ':';
    if (!parseDigits(s, pos + 1, 2, oh) || !parseDigits(s, pos + (colon ? 4 : 3), 2, om) ||
        pos + (colon ? 6 : 5) != s.size() || oh > 23 || om > 59) {
      return std::nullopt;
    }
    offset_minutes = (s[pos] == '-' ? -1 : 1) * (oh * 60 + om);
  } else {
    return std::nullopt;
  }
  return fromUtc(c) - offset_minutes * 60.0;
}

int GpsTime::week() const {
  int64_t w = whole_ / kSecondsPerWeek;
  if (whole_ % kSecondsPerWeek < 0) --w;
  return static_cast<int>(w);
}

double GpsTime::tow() const {
  return static_cast<double>(whole_ - static_cast<int64_t>(week()) * kSecondsPerWeek) + frac_;
}

CalendarTime GpsTime::calendar() const {
  return calendarFrom(whole_, frac_);
}

CalendarTime GpsTime::utcCalendar() const {
  // The leap count at the UTC instant equals the count at (GPST - count) except inside
  // the leap second itself, which UTC calendars cannot name anyway.
  int leap = leapSecondsAtUtc(whole_);
  leap = leapSecondsAtUtc(whole_ - leap);
  return calendarFrom(whole_ - leap, frac_);
}

namespace {
// A number zero-padded to width digits, as printf's %0*d. The ISO text is written for
// every output row, where snprintf took a tenth of a trip's CPU time.
char* digits(char* out, long value, int width) {
  if (value < 0) {
    *out++ = '-';
    --width;  // the sign counts in the width
  }
  char tmp[24];
  const char* end = std::to_chars(tmp, tmp + sizeof tmp, value < 0 ? -value : value).ptr;
  out = std::fill_n(out, std::max(0, width - static_cast<int>(end - tmp)), '0');
  return std::copy(static_cast<const char*>(tmp), end, out);
}
}  // namespace

std::string GpsTime::iso(int decimals) const {
  // Round once, on the whole time, so 59.9996 s prints as the next minute.
  const double scale = std::pow(10.0, decimals);
  const double rounded = std::round(frac_ * scale) / scale;
  const GpsTime t(whole_, rounded);
  const CalendarTime c = calendarFrom(t.whole_, 0.0);
  char buf[64];
  char* p = digits(buf, c.year, 4);
  *p++ = '-';
  p = digits(p, c.month, 2);
  *p++ = '-';
  p = digits(p, c.day, 2);
  *p++ = 'T';
  p = digits(p, c.hour, 2);
  *p++ = ':';
  p = digits(p, c.minute, 2);
  *p++ = ':';
  p = digits(p, static_cast<int>(c.second), 2);
  if (decimals > 0) {
    char fbuf[32];  // "0.ddd": the fraction after its leading 0
    const auto r = std::to_chars(fbuf, fbuf + sizeof fbuf, t.frac_, std::chars_format::fixed,
                                 std::min(decimals, 20));
    p = std::copy(fbuf + 1, r.ptr, p);
  }
  return std::string(buf, p);
}

}  // namespace ommgps
