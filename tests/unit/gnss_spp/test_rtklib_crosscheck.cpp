// Every broadcast record of the real navigation files in ../shared/data gives the same
// satellite position (1 cm) and clock (0.1 ns) as RTKLIB 2.4.3 b34 (Debian librtklib), at
// several times inside the record's validity. RTKLIB's reader loads the records; they are
// converted field by field to OMMGPS's types. Skips where the library or data is absent.

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "ommgps/gnss/ephemeris_glonass.hpp"
#include "ommgps/gnss/ephemeris_kepler.hpp"
#include "rtklib_abi.hpp"
#include "test_support.hpp"

namespace ommgps::gnss {
namespace {

namespace rtk = ommgps::test::rtklib;

constexpr double kPositionTolerance = 0.01;  // m
constexpr double kClockTolerance = 0.1e-9;   // s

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

void checkKepler(const rtk::Library& lib, const rtk::eph_t& r, SatId sat, Tally& tally) {
  // The layout check: a wrong struct size shows as absurd orbits on later records.
  ASSERT_GT(r.A, 2.4e7) << sat.str();
  ASSERT_LT(r.A, 4.3e7) << sat.str();
  ASSERT_LT(r.e, 0.2) << sat.str();  // Galileo E14/E18 fly at e = 0.16
  const KeplerEphemeris e = fromRtk(r, sat);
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

void checkGlonass(const rtk::Library& lib, const rtk::geph_t& r, SatId sat, Tally& tally) {
  const double radius = std::sqrt(r.pos[0] * r.pos[0] + r.pos[1] * r.pos[1] + r.pos[2] * r.pos[2]);
  ASSERT_NEAR(radius, 2.55e7, 0.1e7) << sat.str();
  const GlonassEphemeris g = fromRtk(r, sat);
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
      int prn = 0;
      const auto sys = systemOf(lib.satsys(nav.head().eph[i].sat, &prn));
      if (sys) checkKepler(lib, nav.head().eph[i], SatId{*sys, prn}, tally);
    }
    for (int i = 0; i < nav.head().ng; ++i) {
      int prn = 0;
      lib.satsys(nav.head().geph[i].sat, &prn);
      checkGlonass(lib, nav.head().geph[i], SatId{System::Glonass, prn}, tally);
    }
    std::cout << path.filename().string() << ": " << tally.records << " records, "
              << tally.evaluations << " evaluations, worst position " << tally.worst_position
              << " m, worst clock " << tally.worst_clock * 1e9 << " ns\n";
    EXPECT_GT(tally.records, 0) << path;
    ++files;
  }
  if (files == 0) GTEST_SKIP() << "no navigation file of ../shared/data present";
}

}  // namespace
}  // namespace ommgps::gnss
