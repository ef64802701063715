#include "ommgps/io/rinex_nav_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "rinex_text.hpp"
#include "text_file.hpp"

namespace ommgps::io {
namespace {

double parsed(const std::string& text) {
  return std::strtod(text.c_str(), nullptr);
}

std::string ionoNumber(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%12.4E", v);
  return buf;
}

// One "BROADCAST ORBIT" line: four spaces, then up to four D19.12 numbers.
std::string orbitLine(std::initializer_list<double> values) {
  std::string line = "    ";
  for (const double v : values) line += formatNavNumber(v);
  return line + "\n";
}

constexpr double kBdtBehindGpst = 14.0;       // s, BDT = GPST - 14 s
constexpr int kBdtWeekZeroInGpsWeeks = 1356;  // BDT week 0 began 2006-01-01, GPS week 1356

// A GPST instant in the system's own time scale, as RINEX writes BeiDou records.
GpsTime systemTime(const gnss::KeplerEphemeris& r, const GpsTime& t) {
  return r.sat.system == gnss::System::Beidou ? t - kBdtBehindGpst : t;
}

std::string clockLine(const gnss::KeplerEphemeris& r) {
  const CalendarTime c = systemTime(r, r.toc).calendar();
  char buf[40];
  std::snprintf(buf, sizeof buf, "%s %04d %02d %02d %02d %02d %02d", r.sat.str().c_str(), c.year,
                c.month, c.day, c.hour, c.minute, static_cast<int>(c.second + 0.5));
  return buf + formatNavNumber(r.af0) + formatNavNumber(r.af1) + formatNavNumber(r.af2) + "\n";
}

std::string recordText(const gnss::KeplerEphemeris& r) {
  const GpsTime toe = systemTime(r, r.toe);
  std::string text = clockLine(r);
  text += orbitLine({double(r.iode), r.crs, r.delta_n, r.m0});
  text += orbitLine({r.cuc, r.e, r.cus, r.sqrt_a});
  text += orbitLine({toe.tow(), r.cic, r.omega0, r.cis});
  text += orbitLine({r.i0, r.crc, r.omega, r.omega_dot});
  if (r.sat.system == gnss::System::Galileo) {
    text += orbitLine({r.idot, double(r.data_sources), double(r.week), 0.0});
    text += orbitLine({r.accuracy, double(r.health), r.tgd[0], r.tgd[1]});
    text += orbitLine({r.transmission_tow});
  } else if (r.sat.system == gnss::System::Beidou) {
    // BDT week, SatH1, TGD1 (B1I), TGD2, AODC; the transmission time in BDT seconds.
    text += orbitLine({r.idot, 0.0, double(toe.week() - kBdtWeekZeroInGpsWeeks), 0.0});
    text += orbitLine({r.accuracy, double(r.health), r.tgd[0], r.tgd[1]});
    text += orbitLine({r.transmission_tow - kBdtBehindGpst, double(r.iodc)});
  } else {
    text += orbitLine({r.idot, 1.0, double(r.week), 0.0});  // C/A on L2, L2P flag 0
    text += orbitLine({r.accuracy, double(r.health), r.tgd[0], double(r.iodc)});
    text += orbitLine({r.transmission_tow, 4.0});  // fit interval 4 h
  }
  return text;
}

std::string headerText(const gnss::NavigationData& nav, const std::string& program,
                       const GpsTime& date) {
  using rinex_text::headerLine;
  std::string text =
      headerLine("     3.04           N: GNSS NAV DATA    M: MIXED", "RINEX VERSION / TYPE");
  text += rinex_text::programLine(program, date);
  if (nav.klobuchar) {
    const auto k = asWritten(*nav.klobuchar);
    std::string a = "GPSA ", b = "GPSB ";
    for (int i = 0; i < 4; ++i) a += ionoNumber(k.alpha[i]), b += ionoNumber(k.beta[i]);
    text += headerLine(a, "IONOSPHERIC CORR") + headerLine(b, "IONOSPHERIC CORR");
  }
  char leap[8];
  std::snprintf(leap, sizeof leap, "%6d", nav.leap_seconds);
  text += headerLine(leap, "LEAP SECONDS");
  return text + headerLine("", "END OF HEADER");
}

}  // namespace

std::string formatNavNumber(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%19.12E", value);
  return buf;
}

gnss::KeplerEphemeris asWritten(const gnss::KeplerEphemeris& r) {
  const auto w = [](double v) { return parsed(formatNavNumber(v)); };
  gnss::KeplerEphemeris o = r;
  for (double* f : {&o.af0,       &o.af1,
                    &o.af2,       &o.crs,
                    &o.delta_n,   &o.m0,
                    &o.cuc,       &o.e,
                    &o.cus,       &o.sqrt_a,
                    &o.cic,       &o.omega0,
                    &o.cis,       &o.i0,
                    &o.crc,       &o.omega,
                    &o.omega_dot, &o.idot,
                    &o.accuracy,  &o.tgd[0],
                    &o.tgd[1],    &o.transmission_tow}) {
    *f = w(*f);
  }
  return o;
}

gnss::KlobucharParameters asWritten(const gnss::KlobucharParameters& k) {
  gnss::KlobucharParameters o;
  for (int i = 0; i < 4; ++i) {
    o.alpha[i] = parsed(ionoNumber(k.alpha[i]));
    o.beta[i] = parsed(ionoNumber(k.beta[i]));
  }
  return o;
}

void writeRinexNav(const std::string& path, const gnss::NavigationData& nav,
                   const std::string& program, const GpsTime& date) {
  std::vector<gnss::KeplerEphemeris> records;
  std::copy_if(nav.kepler.begin(), nav.kepler.end(), std::back_inserter(records),
               [](const gnss::KeplerEphemeris& r) {
                 return r.sat.system == gnss::System::Gps ||
                        r.sat.system == gnss::System::Galileo ||
                        r.sat.system == gnss::System::Beidou;
               });
  std::stable_sort(records.begin(), records.end(), [](const auto& a, const auto& b) {
    return a.sat != b.sat ? a.sat < b.sat : a.toe < b.toe;
  });
  std::string text = headerText(nav, program, date);
  for (const auto& r : records) text += recordText(asWritten(r));
  writeTextFile(path, text, "RINEX navigation file");
}

}  // namespace ommgps::io
