#include "ommgps/gnss/rinex_navigation_reader.hpp"

#include <cmath>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/gnss/line_source.hpp"
#include "ommgps/gnss/rinex_observation_codes.hpp"
#include "rinex_text.hpp"

namespace ommgps::gnss {
namespace {

using rinex::column;

constexpr double kWeek = 604800.0;  // s
constexpr double kDay = 86400.0;    // s
constexpr double kKm = 1000.0;
constexpr double kBdtBehindGpst = 14.0;  // s, BDT = GPST - 14 s
constexpr size_t kFieldWidth = 19;       // D19.12
constexpr int kKeplerOrbitLines = 7;     // broadcast orbit lines after the epoch line
constexpr int kGlonassOrbitLines = 3;

// One navigation record: its lines and where it starts.
struct Record {
  long first_line = 0;
  std::vector<std::string> lines;
};

// Integer fields written as reals ("3.100000000000e+01").
int asInt(double field) {
  return static_cast<int>(std::lround(field));
}

// t moved by whole periods to within half a period of reference.
GpsTime nearest(GpsTime t, const GpsTime& reference, double period) {
  while (t - reference > period / 2) t = t - period;
  while (reference - t > period / 2) t = t + period;
  return t;
}

class NavigationFileReader {
 public:
  NavigationFileReader(const std::string& path, NavigationData& data, DefectTally& defects)
      : lines_(openTextLines(path)), path_(path), data_(data), defects_(defects) {}

  void read() {
    readHeader();
    Record record;
    while (nextRecord(record)) decode(record);
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(path_, lines_->lineNumber(), problem);
  }
  bool rinex3() const { return version_ >= 3.0; }

  void readHeader();
  void readVersionLine(const std::string& line);
  void readHeaderLine(const std::string& line);
  bool nextRecord(Record& record);
  bool isRecordStart(const std::string& line) const {
    return rinex3() ? line[0] != ' ' : !rinex::isBlank(column(line, 0, 2));
  }
  void decode(const Record& record);
  bool values(const Record& record, std::vector<double>& v) const;
  bool epoch(const Record& record, SatId& sat, CalendarTime& toc) const;
  void decodeKepler(const SatId& sat, const CalendarTime& toc, const std::vector<double>& v);
  void decodeGlonass(const SatId& sat, const CalendarTime& toc, const std::vector<double>& v);

  std::unique_ptr<LineSource> lines_;
  std::string path_;
  NavigationData& data_;
  DefectTally& defects_;
  double version_ = 0.0;
  char file_system_ = 'G';
  std::optional<std::array<double, 4>> gps_alpha_, gps_beta_, bds_alpha_, bds_beta_;
  std::string pending_;  // the start line of the next record, once seen
  long pending_line_ = 0;
  bool has_pending_ = false;
};

void NavigationFileReader::readHeader() {
  std::string line;
  if (!lines_->next(line))
    throw InputError(path_, 1, "empty file: expected a RINEX VERSION / TYPE record");
  readVersionLine(line);
  while (true) {
    if (!lines_->next(line))
      throw InputError(path_, lines_->lineNumber() + 1, "file ends before END OF HEADER");
    if (rinex::headerLabel(line) == "END OF HEADER") break;
    readHeaderLine(line);
  }
  auto klobuchar = [](const auto& alpha, const auto& beta) -> std::optional<KlobucharParameters> {
    if (!alpha || !beta) return std::nullopt;
    return KlobucharParameters{*alpha, *beta};
  };
  if (!data_.klobuchar) data_.klobuchar = klobuchar(gps_alpha_, gps_beta_);
  if (!data_.beidou_klobuchar) data_.beidou_klobuchar = klobuchar(bds_alpha_, bds_beta_);
}

void NavigationFileReader::readVersionLine(const std::string& line) {
  version_ = rinex::rinexVersion(line, path_, 1);
  const char type = line.size() > 20 ? line[20] : ' ';
  if (rinex3()) {
    file_system_ = line.size() > 40 && line[40] != ' ' ? line[40] : 'G';
    if (type != 'N')
      fail(std::string("expected a navigation file ('N' in column 21), found '") + type + "'");
  } else if (type == 'N' || type == 'G' || type == 'H') {
    file_system_ = type == 'N' ? 'G' : type == 'G' ? 'R' : 'S';
  } else {
    fail(std::string("expected a navigation file ('N', 'G' or 'H' in column 21), found '") + type +
         "'");
  }
}

void NavigationFileReader::readHeaderLine(const std::string& line) {
  const std::string_view label = rinex::headerLabel(line);
  auto four = [&](size_t first, const char* what) {
    std::array<double, 4> v{};
    for (size_t i = 0; i < 4; ++i)
      if (!rinex::parseReal(column(line, first + 12 * i, 12), v[i]))
        fail(std::string("expected four numbers (4D12.4) in ") + what);
    return v;
  };
  if (label == "ION ALPHA") {
    gps_alpha_ = four(2, "ION ALPHA");
  } else if (label == "ION BETA") {
    gps_beta_ = four(2, "ION BETA");
  } else if (label == "IONOSPHERIC CORR") {
    const std::string_view kind = column(line, 0, 4);
    if (kind == "GPSA") gps_alpha_ = four(5, "IONOSPHERIC CORR GPSA");
    if (kind == "GPSB") gps_beta_ = four(5, "IONOSPHERIC CORR GPSB");
    if (kind == "BDSA") bds_alpha_ = four(5, "IONOSPHERIC CORR BDSA");
    if (kind == "BDSB") bds_beta_ = four(5, "IONOSPHERIC CORR BDSB");
  } else if (label == "LEAP SECONDS") {
    int leap = 0;
    if (!rinex::parseInt(column(line, 0, 6), leap))
      fail("expected the leap seconds (I6) in columns 1-6");
    if (data_.leap_seconds == 0) data_.leap_seconds = leap;
  }
}

bool NavigationFileReader::nextRecord(Record& record) {
  record.lines.clear();
  std::string line;
  if (has_pending_) {
    record.lines.push_back(std::move(pending_));
    record.first_line = pending_line_;
    has_pending_ = false;
  }
  while (lines_->next(line)) {
    if (rinex::isBlank(line)) continue;
    if (isRecordStart(line)) {
      if (!record.lines.empty()) {
        pending_ = std::move(line);
        pending_line_ = lines_->lineNumber();
        has_pending_ = true;
        return true;
      }
      record.first_line = lines_->lineNumber();
    } else if (record.lines.empty()) {
      fail(rinex3() ? "expected the first line of a navigation record (satellite in columns 1-3)"
                    : "expected the first line of a navigation record (PRN in columns 1-2)");
    }
    record.lines.push_back(std::move(line));
  }
  return !record.lines.empty();
}

bool NavigationFileReader::epoch(const Record& record, SatId& sat, CalendarTime& toc) const {
  const std::string& l = record.lines[0];
  int prn = 0, year = 0;
  double second = 0;
  bool ok;
  if (rinex3()) {
    ok =
        systemFromLetter(l[0], sat.system) && rinex::parseInt(column(l, 1, 2), prn) &&
        rinex::parseInt(column(l, 4, 4), year) && rinex::parseInt(column(l, 9, 2), toc.month) &&
        rinex::parseInt(column(l, 12, 2), toc.day) && rinex::parseInt(column(l, 15, 2), toc.hour) &&
        rinex::parseInt(column(l, 18, 2), toc.minute) && rinex::parseReal(column(l, 21, 2), second);
  } else {
    systemFromLetter(file_system_, sat.system);
    ok = rinex::parseInt(column(l, 0, 2), prn) && rinex::parseInt(column(l, 2, 3), year) &&
         rinex::parseInt(column(l, 5, 3), toc.month) && rinex::parseInt(column(l, 8, 3), toc.day) &&
         rinex::parseInt(column(l, 11, 3), toc.hour) &&
         rinex::parseInt(column(l, 14, 3), toc.minute) &&
         rinex::parseReal(column(l, 17, 5), second);
    year = rinex::fullYear(year);
  }
  sat.prn = prn;
  toc.year = year;
  toc.second = second;
  return ok && prn > 0 && toc.month >= 1 && toc.month <= 12 && toc.day >= 1 && toc.day <= 31 &&
         toc.hour >= 0 && toc.hour <= 23 && toc.minute >= 0 && toc.minute <= 59 && second >= 0 &&
         second < 61;
}

// The D19.12 fields of a record in order: 3 on the epoch line, 4 on each orbit line.
// Blank or cut-off fields are 0 (RINEX spares); false if a field is not a number.
bool NavigationFileReader::values(const Record& record, std::vector<double>& v) const {
  v.clear();
  const size_t first_at = rinex3() ? 23 : 22, orbit_at = rinex3() ? 4 : 3;
  for (size_t l = 0; l < record.lines.size(); ++l) {
    const size_t n = l == 0 ? 3 : 4, start = l == 0 ? first_at : orbit_at;
    for (size_t k = 0; k < n; ++k) {
      const std::string_view field = column(record.lines[l], start + kFieldWidth * k, kFieldWidth);
      double x = 0.0;
      if (!rinex::isBlank(field) && !rinex::parseReal(field, x)) return false;
      v.push_back(x);
    }
  }
  return true;
}

void NavigationFileReader::decode(const Record& record) {
  SatId sat;
  CalendarTime toc;
  std::vector<double> v;
  const long at = record.first_line;
  if (!epoch(record, sat, toc)) return defects_.add(rinex_defect::kBadNavigationRecord, at);
  if (sat.system == System::Sbas || sat.system == System::Navic)
    return defects_.add(rinex_defect::kUnsupportedNavigationSystem, at);
  const bool glonass = sat.system == System::Glonass;
  const int needed = 1 + (glonass ? kGlonassOrbitLines : kKeplerOrbitLines);
  if (static_cast<int>(record.lines.size()) < needed)
    return defects_.add(rinex_defect::kTruncatedNavigationRecord, at);
  if (!values(record, v)) return defects_.add(rinex_defect::kBadNavigationRecord, at);
  // The reference time (Kepler toe, GLONASS tk) is seconds of a week or day: beyond two
  // weeks it is no such time, and nearest() would turn one period at a time for hours.
  if (!(std::fabs(v[glonass ? 2 : 11]) <= 2.0 * kWeek))
    return defects_.add(rinex_defect::kBadNavigationRecord, at);
  if (glonass)
    decodeGlonass(sat, toc, v);
  else
    decodeKepler(sat, toc, v);
}

void NavigationFileReader::decodeKepler(const SatId& sat, const CalendarTime& toc,
                                        const std::vector<double>& v) {
  KeplerEphemeris e;
  e.sat = sat;
  const bool beidou = sat.system == System::Beidou;
  e.toc = rinex::toGpsTime(toc, beidou ? "BDT" : "GPS");
  e.af0 = v[0], e.af1 = v[1], e.af2 = v[2];
  e.iode = asInt(v[3]);
  e.crs = v[4], e.delta_n = v[5], e.m0 = v[6];
  e.cuc = v[7], e.e = v[8], e.cus = v[9], e.sqrt_a = v[10];
  // toe from its seconds of week in the week of toc: immune to 10-bit week fields.
  const double toe_sow = v[11] + (beidou ? kBdtBehindGpst : 0.0);
  e.toe = nearest(GpsTime::fromWeekTow(e.toc.week(), toe_sow), e.toc, kWeek);
  e.week = e.toe.week();
  e.cic = v[12], e.omega0 = v[13], e.cis = v[14];
  e.i0 = v[15], e.crc = v[16], e.omega = v[17], e.omega_dot = v[18];
  e.idot = v[19];
  if (sat.system == System::Galileo) e.data_sources = asInt(v[20]);
  e.accuracy = v[23];
  e.health = asInt(v[24]);
  e.tgd[0] = v[25];
  e.tgd[1] = sat.system == System::Galileo || beidou ? v[26] : 0.0;
  if (sat.system == System::Gps || sat.system == System::Qzss) e.iodc = asInt(v[26]);
  e.transmission_tow = v[27];
  if (beidou) e.iodc = asInt(v[28]);                        // AODC
  if (sat.system == System::Gps) e.fit_interval_h = v[28];  // QZSS gives a flag there
  data_.kepler.push_back(e);
}

void NavigationFileReader::decodeGlonass(const SatId& sat, const CalendarTime& toc,
                                         const std::vector<double>& v) {
  GlonassEphemeris g;
  g.sat = sat;
  g.toe = GpsTime::fromUtc(toc);
  g.tau_n = v[0];
  g.gamma_n = v[1];
  // tk counts seconds of the UTC day (RINEX 2) or UTC week (RINEX 3) of the record.
  const double leap = g.toe - GpsTime::fromCalendar(toc);
  const GpsTime utc_as_gps = GpsTime::fromCalendar(toc);
  const GpsTime day_start = GpsTime::fromCalendar({toc.year, toc.month, toc.day, 0, 0, 0.0});
  const GpsTime frame_utc =
      rinex3() ? nearest(GpsTime::fromWeekTow(utc_as_gps.week(), v[2]), utc_as_gps, kWeek)
               : nearest(day_start + v[2], utc_as_gps, kDay);
  g.frame_time = frame_utc + leap;
  for (int i = 0; i < 3; ++i) {
    g.pos[i] = v[3 + 4 * i] * kKm;
    g.vel[i] = v[4 + 4 * i] * kKm;
    g.acc[i] = v[5 + 4 * i] * kKm;
  }
  g.health = asInt(v[6]);
  g.frequency_number = asInt(v[10]);
  g.age = v[14];
  data_.glonass.push_back(g);
}

}  // namespace

void RinexNavigationReader::read(const std::string& path) {
  NavigationFileReader(path, data_, defects_).read();
}

NavigationData readRinexNavigation(const std::string& path, DefectTally* defects) {
  RinexNavigationReader reader;
  reader.read(path);
  if (defects != nullptr) *defects = reader.defects();
  return reader.release();
}

}  // namespace ommgps::gnss
