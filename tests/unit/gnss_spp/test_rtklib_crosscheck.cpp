// Every broadcast record of the real navigation files in ../shared/data gives the same
// satellite position (1 cm) and clock (0.1 ns) as RTKLIB 2.4.3 b34 (Debian librtklib), at
// several times inside the record's validity. RTKLIB's reader loads the records; they are
// converted field by field to OMMGPS's types. Skips where the library or data is absent.

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "ommgps/gnss/ephemeris_glonass.hpp"
#include "ommgps/gnss/ephemeris_kepler.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "rtklib_abi.hpp"
#include "test_support.hpp"

namespace ommgps::gnss {
namespace {

namespace rtk = ommgps::test::rtklib;

constexpr double kPositionTolerance = 0.01;  // m
constexpr double kClockTolerance = 0.1e-9;   // s

constexpr int kRtklibQzssPrnOffset = 192;  // RTKLIB numbers QZSS J01 as PRN 193

std::optional<System> systemOf(int rtk_sys) {
  switch (rtk_sys) {
    case 0x01:
      return System::Gps;
    case 0x04:
      return System::Glonass;
    case 0x08:
      return System::Galileo;
    case 0x10:
      return System::Qzss;
    case 0x20:
      return System::Beidou;
    default:
      return std::nullopt;  // SBAS and NavIC are not computed by OMMGPS
  }
}

std::pair<std::optional<System>, int> satOf(const rtk::Library& lib, int sat) {
  int prn = 0;
  const auto sys = systemOf(lib.satsys(sat, &prn));
  return {sys, sys == System::Qzss ? prn - kRtklibQzssPrnOffset : prn};
}

KeplerEphemeris fromRtk(const rtk::eph_t& r, SatId sat) {
  KeplerEphemeris e;
  e.sat = sat;
  e.toe = rtk::fromRtk(r.toe);
  e.toc = rtk::fromRtk(r.toc);
  e.af0 = r.f0, e.af1 = r.f1, e.af2 = r.f2;
  e.iode = r.iode, e.iodc = r.iodc;
  e.crs = r.crs, e.delta_n = r.deln, e.m0 = r.M0, e.cuc = r.cuc, e.e = r.e, e.cus = r.cus;
  e.sqrt_a = std::sqrt(r.A), e.cic = r.cic, e.omega0 = r.OMG0, e.cis = r.cis, e.i0 = r.i0;
  e.crc = r.crc, e.omega = r.omg, e.omega_dot = r.OMGd, e.idot = r.idot;
  e.health = r.svh, e.tgd[0] = r.tgd[0], e.tgd[1] = r.tgd[1], e.data_sources = r.code;
  return e;
}

GlonassEphemeris fromRtk(const rtk::geph_t& r, SatId sat) {
  GlonassEphemeris g;
  g.sat = sat;
  g.toe = rtk::fromRtk(r.toe);
  g.tau_n = -r.taun;  // RTKLIB keeps TauN, RINEX (and OMMGPS) the clock bias -TauN
  g.gamma_n = r.gamn;
  for (int i = 0; i < 3; ++i) g.pos[i] = r.pos[i], g.vel[i] = r.vel[i], g.acc[i] = r.acc[i];
  g.frequency_number = r.frq;
  return g;
}

int rtklibSystem(System s) {
  switch (s) {
    case System::Glonass:
      return 0x04;
    case System::Galileo:
      return 0x08;
    case System::Qzss:
      return 0x10;
    case System::Beidou:
      return 0x20;
    default:
      return 0x01;
  }
}

int rtklibSat(const rtk::Library& lib, const SatId& s) {
  return lib.satno(rtklibSystem(s.system),
                   s.prn + (s.system == System::Qzss ? kRtklibQzssPrnOffset : 0));
}

// OMMGPS's record in RTKLIB's form, for the records RTKLIB's reader merged away. RTKLIB keeps
// toes in the system's own week: BeiDou BDT = GPST - 14 s.
rtk::eph_t toRtk(const rtk::Library& lib, const KeplerEphemeris& e) {
  rtk::eph_t r{};
  r.sat = rtklibSat(lib, e.sat);
  r.iode = e.iode, r.iodc = e.iodc, r.svh = e.health, r.code = e.data_sources;
  r.toe = rtk::toRtk(e.toe), r.toc = rtk::toRtk(e.toc);
  r.A = e.sqrt_a * e.sqrt_a, r.e = e.e, r.i0 = e.i0, r.OMG0 = e.omega0, r.omg = e.omega;
  r.M0 = e.m0, r.deln = e.delta_n, r.OMGd = e.omega_dot, r.idot = e.idot;
  r.crc = e.crc, r.crs = e.crs, r.cuc = e.cuc, r.cus = e.cus, r.cic = e.cic, r.cis = e.cis;
  r.toes = (e.sat.system == System::Beidou ? e.toe - 14.0 : e.toe).tow();
  r.f0 = e.af0, r.f1 = e.af1, r.f2 = e.af2;
  return r;
}

rtk::geph_t toRtk(const rtk::Library& lib, const GlonassEphemeris& g) {
  rtk::geph_t r{};
  r.sat = rtklibSat(lib, g.sat);
  r.frq = g.frequency_number, r.svh = g.health;
  r.toe = rtk::toRtk(g.toe);
  for (int i = 0; i < 3; ++i) r.pos[i] = g.pos[i], r.vel[i] = g.vel[i], r.acc[i] = g.acc[i];
  r.taun = -g.tau_n, r.gamn = g.gamma_n;
  return r;
}

std::vector<std::filesystem::path> navigationFiles() {
  const auto root = test::sharedData();
  return {root / "static/geonet-0759-3040-2005/07590920.05n",
          root / "static/geonet-0759-3040-2005/30400920.05n",
          root / "static/slac-2021-118/brdc1180.21n",
          root / "static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx",
          root / "static/esbc-2020-177/MOJN00DNK_R_20201770000_01D_MN.rnx",
          root / "smartloc-berlin-potsdamer-platz/brdc1580.16n",
          root / "smartloc-berlin-potsdamer-platz/brdc1580.16g",
          root / "smartloc-berlin-potsdamer-platz/BRDC00WRD_U_20161580000_01D_MN.rnx"};
}

struct Tally {
  int records = 0, evaluations = 0;
  double worst_position = 0.0, worst_clock = 0.0;
};

void compare(const Vec3& ours, double our_clock, const double* rs, double dts,
             const std::string& what, Tally& tally) {
  const double dp = (ours - Vec3(rs[0], rs[1], rs[2])).norm(), dc = std::fabs(our_clock - dts);
  tally.worst_position = std::max(tally.worst_position, dp);
  tally.worst_clock = std::max(tally.worst_clock, dc);
  ++tally.evaluations;
  EXPECT_LT(dp, kPositionTolerance) << what;
  EXPECT_LT(dc, kClockTolerance) << what;
}

// OMMGPS's record e against RTKLIB's computation from its record r of the same data set.
void checkKepler(const rtk::Library& lib, const KeplerEphemeris& e, const rtk::eph_t& r,
                 Tally& tally) {
  const SatId sat = e.sat;
  // The layout check: a wrong struct size shows as absurd orbits on later records.
  ASSERT_GT(r.A, 2.4e7) << sat.str();
  ASSERT_LT(r.A, 4.3e7) << sat.str();
  ASSERT_LT(r.e, 0.2) << sat.str();  // Galileo E14/E18 fly at e = 0.16
  const double half = sat.system == System::Beidou || sat.system == System::Galileo ? 3600 : 1800;
  for (double dt : {-half, -half / 3, 0.0, half / 2, half}) {
    const GpsTime t = e.toe + dt;
    double rs[6] = {}, dts[2] = {}, var = 0;
    lib.eph2pos(rtk::toRtk(t), &r, rs, dts, &var);
    const auto ours = keplerState(e, t);
    ASSERT_TRUE(ours.has_value()) << sat.str();
    compare(ours->position, ours->clock_s, rs, dts[0],
            sat.str() + " toe" + e.toe.iso() + " +" + std::to_string(dt), tally);
  }
  ++tally.records;
}

void checkGlonass(const rtk::Library& lib, const GlonassEphemeris& g, const rtk::geph_t& r,
                  Tally& tally) {
  const SatId sat = g.sat;
  const double radius = std::sqrt(r.pos[0] * r.pos[0] + r.pos[1] * r.pos[1] + r.pos[2] * r.pos[2]);
  ASSERT_NEAR(radius, 2.55e7, 0.1e7) << sat.str();
  for (double dt : {-900.0, -301.5, 0.0, 450.0, 900.0}) {
    const GpsTime t = g.toe + dt;
    double rs[6] = {}, dts[2] = {}, var = 0;
    lib.geph2pos(rtk::toRtk(t), &r, rs, dts, &var);
    const EphemerisState ours = glonassState(g, t);
    compare(ours.position, ours.clock_s, rs, dts[0],
            sat.str() + " tb " + g.toe.iso() + " +" + std::to_string(dt), tally);
  }
  ++tally.records;
}

TEST(RtklibCrossCheck, EveryNavigationRecordMatchesRtklibPositionAndClock) {
  const rtk::Library lib;
  if (!lib.ok())
    GTEST_SKIP() << "librtklib-dev (/usr/lib/libRTKLib.so) unusable (" << lib.why()
                 << "): cross-check skipped";
  int files = 0;
  for (const auto& path : navigationFiles()) {
    if (!std::filesystem::exists(path)) {
      std::cout << "[ skipped  ] absent: " << path << "\n";
      continue;
    }
    const rtk::Navigation nav(lib, path.string());
    ASSERT_TRUE(nav.ok()) << path;
    Tally tally;
    for (int i = 0; i < nav.head().n; ++i) {
      const rtk::eph_t& r = nav.head().eph[i];
      const auto [sys, prn] = satOf(lib, r.sat);
      if (sys) checkKepler(lib, fromRtk(r, SatId{*sys, prn}), r, tally);
    }
    for (int i = 0; i < nav.head().ng; ++i) {
      int prn = 0;
      lib.satsys(nav.head().geph[i].sat, &prn);
      const rtk::geph_t& r = nav.head().geph[i];
      checkGlonass(lib, fromRtk(r, SatId{System::Glonass, prn}), r, tally);
    }
    std::cout << path.filename().string() << ": " << tally.records << " records, "
              << tally.evaluations << " evaluations, worst position " << tally.worst_position
              << " m, worst clock " << tally.worst_clock * 1e9 << " ns\n";
    EXPECT_GT(tally.records, 0) << path;
    ++files;
  }
  if (files == 0) GTEST_SKIP() << "no navigation file of ../shared/data present";
}

// The same with OMMGPS's own navigation reader: each of its records is paired with RTKLIB's
// record of the same satellite, toe, toc and issue of data (and Galileo data source), so the
// reader's conversions (BDT, GLONASS UTC(SU), units) are checked too.
TEST(RtklibCrossCheck, OurReaderRecordsMatchRtklibPositionAndClock) {
  const rtk::Library lib;
  if (!lib.ok()) GTEST_SKIP() << "librtklib unusable (" << lib.why() << "): cross-check skipped";
  int files = 0;
  for (const auto& path : navigationFiles()) {
    if (!std::filesystem::exists(path)) continue;
    const rtk::Navigation nav(lib, path.string());
    ASSERT_TRUE(nav.ok()) << path;
    const NavigationData ours = readRinexNavigation(path.string());
    Tally tally;
    int unmatched = 0;
    for (const auto& e : ours.kepler) {
      const rtk::eph_t* match = nullptr;
      for (int i = 0; i < nav.head().n && !match; ++i) {
        const rtk::eph_t& r = nav.head().eph[i];
        const auto [sys, prn] = satOf(lib, r.sat);
        if (sys == e.sat.system && prn == e.sat.prn && r.iode == e.iode &&
            std::fabs(rtk::fromRtk(r.toe) - e.toe) < 1e-3 &&
            std::fabs(rtk::fromRtk(r.toc) - e.toc) < 1e-3 &&
            (e.sat.system != System::Galileo || r.code == e.data_sources)) {
          match = &r;
        }
      }
      checkKepler(lib, e, match ? *match : toRtk(lib, e), tally);
      unmatched += match == nullptr;
    }
    for (const auto& g : ours.glonass) {
      const rtk::geph_t* match = nullptr;
      for (int i = 0; i < nav.head().ng && !match; ++i) {
        const rtk::geph_t& r = nav.head().geph[i];
        int prn = 0;
        lib.satsys(r.sat, &prn);
        if (prn == g.sat.prn && std::fabs(rtk::fromRtk(r.toe) - g.toe) < 1e-3) match = &r;
      }
      checkGlonass(lib, g, match ? *match : toRtk(lib, g), tally);
      unmatched += match == nullptr;
    }
    std::cout << path.filename().string() << " (OMMGPS reader): " << tally.records << " records, "
              << unmatched << " without an RTKLIB twin, worst position " << tally.worst_position
              << " m, worst clock " << tally.worst_clock * 1e9 << " ns\n";
    // RTKLIB's reader drops repeated data sets (same toe and IODE, another toc) and GLONASS
    // frames off the 15 min tb grid; those are computed by RTKLIB from OMMGPS's reading.
    EXPECT_LE(unmatched, tally.records / 100) << path;
    EXPECT_GT(tally.records, 0) << path;
    ++files;
  }
  if (files == 0) GTEST_SKIP() << "no navigation file of ../shared/data present";
}

}  // namespace
}  // namespace ommgps::gnss
