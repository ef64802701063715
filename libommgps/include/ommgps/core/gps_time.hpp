#pragma once
// GPS time (GPST): the one time scale used inside OMMGPS. UTC appears only at the edges
// (timestamps with a zone in CSV files, NMEA), converted with the leap-second table.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ommgps {

struct CalendarTime {
  int year = 1980, month = 1, day = 6, hour = 0, minute = 0;
  double second = 0.0;
};

class GpsTime {
 public:
  static constexpr int64_t kSecondsPerWeek = 604800;
  static constexpr int64_t kEpochPosix = 315964800;  // the GPS epoch in POSIX seconds

  GpsTime() = default;
  // Seconds since the GPS epoch 1980-01-06T00:00:00 GPST, split so that sub-nanosecond
  // resolution survives over decades.
  GpsTime(int64_t whole_seconds, double fraction);

  static GpsTime fromWeekTow(int week, double tow);
  static GpsTime fromCalendar(const CalendarTime& gpst);
  static GpsTime fromUtc(const CalendarTime& utc);
  // POSIX seconds (UTC since 1970-01-01, leap seconds not counted), as GTFS-realtime and
  // Unix logs give times; from 1980 on.
  static GpsTime fromPosix(double seconds);
  // ISO 8601 "YYYY-MM-DD[T ]hh:mm:ss[.fff][Z|+hh:mm|-hh:mm]". With a zone it is UTC
  // (converted with leap seconds), without one it is GPS time. nullopt if malformed.
  static std::optional<GpsTime> parseIso(std::string_view text);

  int week() const;
  double tow() const;             // seconds of week
  CalendarTime calendar() const;  // in GPS time
  CalendarTime utcCalendar() const;
  std::string iso(int decimals = 3) const;  // GPS time scale, no zone designator

  int64_t wholeSeconds() const { return whole_; }
  double fraction() const { return frac_; }

  GpsTime operator+(double seconds) const;
  GpsTime operator-(double seconds) const { return *this + (-seconds); }
  double operator-(const GpsTime& other) const;  // seconds
  bool operator<(const GpsTime& o) const { return (*this - o) < 0.0; }
  bool operator>(const GpsTime& o) const { return o < *this; }
  bool operator<=(const GpsTime& o) const { return !(o < *this); }
  bool operator>=(const GpsTime& o) const { return !(*this < o); }
  bool operator==(const GpsTime& o) const { return whole_ == o.whole_ && frac_ == o.frac_; }
  bool operator!=(const GpsTime& o) const { return !(*this == o); }

 private:
  int64_t whole_ = 0;
  double frac_ = 0.0;  // in [0, 1)
};

// The arithmetic is inline: orbits, clocks and the filters do it for every satellite and
// epoch, and a call each cost more than the arithmetic.
inline GpsTime::GpsTime(int64_t whole_seconds, double fraction) {
  const double fl = std::floor(fraction);
  whole_ = whole_seconds + static_cast<int64_t>(fl);
  frac_ = fraction - fl;
  if (frac_ >= 1.0) {  // rounding of fraction - floor(fraction) can give exactly 1
    frac_ = 0.0;
    ++whole_;
  }
}

inline GpsTime GpsTime::operator+(double seconds) const {
  const double whole = std::floor(seconds);
  return GpsTime(whole_ + static_cast<int64_t>(whole), frac_ + (seconds - whole));
}

inline double GpsTime::operator-(const GpsTime& other) const {
  return static_cast<double>(whole_ - other.whole_) + (frac_ - other.frac_);
}

// GPST - UTC in whole seconds at a UTC instant given as seconds since the GPS epoch
// counted in UTC. Valid from 1980 on; the table ends with the 2017-01-01 leap second.
int leapSecondsAtUtc(int64_t utc_seconds_since_gps_epoch);

}  // namespace ommgps
