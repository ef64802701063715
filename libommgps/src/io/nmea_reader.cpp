#include "ommgps/io/nmea_reader.hpp"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/input_error.hpp"

namespace ommgps::io {
namespace {

std::vector<std::string> splitFields(const std::string& body) {
  std::vector<std::string> f;
  size_t start = 0;
  for (size_t i = 0; i <= body.size(); ++i) {
    if (i == body.size() || body[i] == ',') {
      f.push_back(body.substr(start, i - start));
      start = i + 1;
    }
  }
  return f;
}

bool toNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

// A number in [lo, hi): the fields cast to int below (hhmmss, ddmm, ddmmyy, satellites) must
// be in range first, a cast of 1e100 being undefined behaviour.
bool toNumberIn(const std::string& s, double lo, double hi, double& out) {
  return toNumber(s, out) && out >= lo && out < hi;
}

// "ddmm.mmmm" / "dddmm.mmmm" with a hemisphere letter, to radians.
bool toAngle(const std::string& value, const std::string& hemisphere, char negative, char positive,
             double& rad) {
  double v = 0.0;
  if (!toNumberIn(value, 0.0, 18100.0, v) || hemisphere.size() != 1 ||
      (hemisphere[0] != negative && hemisphere[0] != positive)) {
    return false;
  }
  const double degrees = static_cast<int>(v / 100.0);
  const double minutes = v - degrees * 100.0;
  if (minutes >= 60.0) return false;
  rad = (degrees + minutes / 60.0) * kDegToRad * (hemisphere[0] == negative ? -1.0 : 1.0);
  return true;
}

// The sentence body between '$' and '*', if the line holds a printable one whose checksum
// (when present) matches. kind receives the reason otherwise.
std::optional<std::string> sentenceBody(const std::string& line, std::string& kind) {
  const size_t dollar = line.find('$');
  if (dollar == std::string::npos) {
    kind = line.empty() || line[0] == '#' ? "" : "not an NMEA sentence";
    return std::nullopt;
  }
  const size_t star = line.find('*', dollar);
  const std::string body =
      line.substr(dollar + 1, star == std::string::npos ? std::string::npos : star - dollar - 1);
  unsigned char sum = 0;
  for (const char c : body) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7e) {
      kind = "binary or corrupt sentence";
      return std::nullopt;
    }
    sum ^= u;
  }
  if (star == std::string::npos || star + 3 > line.size()) {
    kind = "sentence without checksum";
    return std::nullopt;
  }
  if (std::strtoul(line.substr(star + 1, 2).c_str(), nullptr, 16) != sum) {
    kind = "checksum mismatch";
    return std::nullopt;
  }
  return body;
}

}  // namespace

NmeaReader::NmeaReader(const std::string& path, std::optional<CalendarTime> utc_date)
    : path_(path), in_(path, std::ios::binary), date_(utc_date) {
  if (!in_) throw InputError(path, "cannot open the file for reading");
}

std::optional<GpsTime> NmeaReader::timeOfDay(const std::string& hhmmss) {
  double v = 0.0;
  if (!date_ || hhmmss.size() < 6 || !toNumberIn(hhmmss, 0.0, 240000.0, v)) return std::nullopt;
  const int hh = static_cast<int>(v / 10000.0), mm = static_cast<int>(v / 100.0) % 100;
  const double ss = v - hh * 10000.0 - mm * 100.0;
  if (hh > 23 || mm > 59 || ss >= 61.0) return std::nullopt;
  const double sod = hh * 3600.0 + mm * 60.0 + ss;
  // A GGA after midnight with no new RMC yet belongs to the next day.
  CalendarTime c = *date_;
  GpsTime t = GpsTime::fromUtc({c.year, c.month, c.day, 0, 0, 0.0}) + sod;
  if (last_seconds_of_day_ && sod + 43200.0 < *last_seconds_of_day_) t = t + 86400.0;
  last_seconds_of_day_ = sod;
  return t;
}

bool NmeaReader::handleGga(const std::string& body, gnss::PositionFix& out) {
  const auto f = splitFields(body);
  if (f.size() < 12) return defects_.add("malformed GGA", line_), false;
  seen_gga_ = true;
  if (f[6].empty() || f[6] == "0") return defects_.add("GGA without a fix", line_), false;
  const auto t = timeOfDay(f[1]);
  double alt = 0.0, sep = 0.0;
  if (!t) return defects_.add(date_ ? "malformed GGA" : "GGA before any RMC date", line_), false;
  if (!toAngle(f[2], f[3], 'S', 'N', out.lat) || !toAngle(f[4], f[5], 'W', 'E', out.lon)) {
    return defects_.add("malformed GGA", line_), false;
  }
  out.time = *t;
  out.height.reset();
  if (toNumber(f[9], alt) && toNumber(f[11], sep)) out.height = alt + sep;
  double v = 0.0;
  out.nsat = toNumberIn(f[7], 0.0, 1000.0, v) ? static_cast<int>(v) : -1;
  out.hdop = toNumber(f[8], v) ? v : std::nan("");
  out.pdop = std::nan("");
  return true;
}

bool NmeaReader::handleRmc(const std::string& body, gnss::PositionFix& out) {
  const auto f = splitFields(body);
  if (f.size() < 10 || f[9].size() != 6) return defects_.add("malformed RMC", line_), false;
  double ddmmyy = 0.0;
  if (!toNumberIn(f[9], 0.0, 1e6, ddmmyy)) return defects_.add("malformed RMC", line_), false;
  const int d = static_cast<int>(ddmmyy / 10000.0), m = static_cast<int>(ddmmyy / 100.0) % 100,
            y = static_cast<int>(ddmmyy) % 100;
  if (d < 1 || d > 31 || m < 1 || m > 12) return defects_.add("malformed RMC", line_), false;
  CalendarTime date{y < 80 ? 2000 + y : 1900 + y, m, d, 0, 0, 0.0};
  if (!date_ || date_->day != date.day || date_->month != date.month) last_seconds_of_day_.reset();
  date_ = date;
  if (seen_gga_) return false;  // GGA carries the fixes; RMC only dates them
  if (f[2] != "A") return defects_.add("RMC without a fix", line_), false;
  const auto t = timeOfDay(f[1]);
  if (!t || !toAngle(f[3], f[4], 'S', 'N', out.lat) || !toAngle(f[5], f[6], 'W', 'E', out.lon)) {
    return defects_.add("malformed RMC", line_), false;
  }
  out.time = *t;
  out.height.reset();
  out.nsat = -1;
  out.hdop = out.pdop = std::nan("");
  return true;
}

void NmeaReader::readSentence(const std::string& line) {
  std::string kind;
  const auto body = sentenceBody(line, kind);
  if (!body) {
    if (!kind.empty()) defects_.add(kind, line_);
    return;
  }
  const std::string type = body->size() >= 5 ? body->substr(2, 3) : "";
  gnss::PositionFix fix;
  const bool is_gga = type == "GGA";
  if (!(is_gga ? handleGga(*body, fix) : type == "RMC" && handleRmc(*body, fix))) return;
  fix.line = line_;
  // An RMC fix waits for the next one: a GGA of the same time replaces it (GGA has the
  // height and satellite count), whichever order the receiver writes them in.
  if (pending_rmc_ && !(is_gga && pending_rmc_->time == fix.time)) ready_.push_back(*pending_rmc_);
  pending_rmc_.reset();
  if (is_gga) {
    ready_.push_back(fix);
  } else {
    pending_rmc_ = fix;
  }
}

bool NmeaReader::next(gnss::PositionFix& out) {
  std::string line;
  for (;;) {
    while (ready_.empty()) {
      if (!std::getline(in_, line)) {
        // Zero fixes from a file with no line at all is a wrong file, not a quiet trip.
        if (line_ == 0) throw InputError(path_, "the file is empty: expected NMEA sentences");
        if (!pending_rmc_) return false;
        ready_.push_back(*pending_rmc_);
        pending_rmc_.reset();
        break;
      }
      ++line_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      readSentence(line);
    }
    const gnss::PositionFix fix = ready_.front();
    ready_.pop_front();
    if (last_emitted_ && fix.time <= *last_emitted_) {
      defects_.add("repeated or earlier time", fix.line);
      continue;
    }
    last_emitted_ = fix.time;
    out = fix;
    return true;
  }
}

}  // namespace ommgps::io
