// Ephemeris selection rules (ALGORITHMS.md 7.2): health, age, closest toe, later on a tie,
// IODE/IODC consistency, Galileo I/NAV before F/NAV and the health of the signal used.

#include <gtest/gtest.h>

#include <utility>

#include "ommgps/gnss/ephemeris_kepler.hpp"
#include "ommgps/gnss/navigation_store.hpp"

namespace ommgps::gnss {
namespace {

const GpsTime kT0 = GpsTime::fromWeekTow(2100, 7200.0);

KeplerEphemeris record(System sys, double toe_offset, int iode = 1) {
  KeplerEphemeris e;
  e.sat = {sys, 5};
  e.toe = e.toc = kT0 + toe_offset;
  e.iode = iode;
  e.iodc = iode;
  return e;
}

TEST(NavigationStore, ClosestHealthyRecordWithinTheAgeLimit) {
  NavigationData d;
  d.kepler = {record(System::Gps, 0.0, 1), record(System::Gps, 7200.0, 2),
              record(System::Gps, 3600.0, 3)};
  d.kepler[2].health = 1;  // the closest to 4000 s, but unhealthy
  const NavigationStore nav(d);
  EXPECT_EQ(nav.kepler({System::Gps, 5}, kT0 + 4000.0)->iode, 2);
  EXPECT_EQ(nav.kepler({System::Gps, 5}, kT0 + 100.0)->iode, 1);
  EXPECT_EQ(nav.kepler({System::Gps, 5}, kT0 + 3600.0)->iode, 2);  // tie 3600/3600: later
  EXPECT_EQ(nav.kepler({System::Gps, 5}, kT0 - 7201.0), nullptr);  // older than 2 h
  EXPECT_EQ(nav.kepler({System::Gps, 6}, kT0), nullptr);
  EphemerisSelection any_health;
  any_health.require_healthy = false;
  EXPECT_EQ(NavigationStore(d, any_health).kepler({System::Gps, 5}, kT0 + 3600.0)->iode, 3);
}

// Of two uploads with the same toe the later is taken, on either side of the epoch, and an
// unhealthy record is passed over whether it lies before or after it.
TEST(NavigationStore, LaterUploadOfATieAndUnhealthyOnEitherSide) {
  NavigationData d;
  d.kepler = {record(System::Gps, 0.0, 1),    record(System::Gps, 0.0, 2),
              record(System::Gps, 1800.0, 3), record(System::Gps, 3600.0, 4),
              record(System::Gps, 3600.0, 5), record(System::Gps, 5400.0, 6)};
  d.kepler[2].health = d.kepler[5].health = 1;
  const NavigationStore nav(d);
  const SatId g05{System::Gps, 5};
  EXPECT_EQ(nav.kepler(g05, kT0 + 1000.0)->iode, 2);  // 1800 unhealthy: 0 (1000 s) over 3600
  EXPECT_EQ(nav.kepler(g05, kT0 + 2000.0)->iode, 5);  // 3600 (1600 s) over 0 (2000 s)
  EXPECT_EQ(nav.kepler(g05, kT0 + 1800.0)->iode, 5);  // 0 and 3600 tie: the later
  EXPECT_EQ(nav.kepler(g05, kT0 + 5000.0)->iode, 5);  // 5400 unhealthy
  EXPECT_EQ(nav.kepler(g05, kT0 - 100.0)->iode, 2);
  EXPECT_EQ(nav.kepler(g05, kT0 + 9000.0)->iode, 5);   // 5400 s old, within GPS's 2 h
  EXPECT_EQ(nav.kepler(g05, kT0 + 12601.0), nullptr);  // 7201 s after the last healthy
}

TEST(NavigationStore, InconsistentIssueOfDataIsDropped) {
  NavigationData d;
  d.kepler = {record(System::Gps, 0.0, 9)};
  d.kepler[0].iodc = 0x100 + 8;  // low 8 bits 8 != IODE 9: caught mid-upload
  EXPECT_EQ(NavigationStore(d).keplerCount(), 0u);
  d.kepler[0].iodc = 0x300 + 9;
  EXPECT_EQ(NavigationStore(d).keplerCount(), 1u);
}

TEST(NavigationStore, GalileoPrefersInavAndHasItsOwnAge) {
  NavigationData d;
  d.kepler = {record(System::Galileo, 0.0, 1), record(System::Galileo, 600.0, 2)};
  d.kepler[0].data_sources = 0x201;  // I/NAV
  d.kepler[1].data_sources = 0x102;  // F/NAV, closer
  const NavigationStore nav(d);
  EXPECT_EQ(nav.kepler({System::Galileo, 5}, kT0 + 600.0)->iode, 1);
  EXPECT_EQ(nav.kepler({System::Galileo, 5}, kT0 + 14000.0)->iode, 1);  // 4 h validity
  EphemerisSelection fnav_ok;
  fnav_ok.galileo_prefer_inav = false;
  EXPECT_EQ(NavigationStore(d, fnav_ok).kepler({System::Galileo, 5}, kT0 + 600.0)->iode, 2);
}

// Galileo SV health as RINEX 3.05 writes the OS SIS ICD's signal health (HS) and data
// validity (DVS) status: bit 0 E1-B DVS, bits 1-2 E1-B HS, bit 3 E5a DVS, bits 4-5 E5a
// HS, bit 6 E5b DVS, bits 7-8 E5b HS. An E1 user of an I/NAV record needs E1-B's flags
// clear; an F/NAV record speaks only for E5a.
TEST(NavigationStore, GalileoHealthIsThatOfTheSignalOfTheRecord) {
  NavigationData d;
  d.kepler = {record(System::Galileo, 0.0, 1), record(System::Galileo, 0.0, 2)};
  d.kepler[0].data_sources = 0x205;  // I/NAV E1-B and E5b
  d.kepler[1].data_sources = 0x102;  // F/NAV
  d.kepler[0].health = 0x180;        // E5b HS 3 (in test): E1-B is fine
  d.kepler[1].health = 0x010;        // E5a HS 1 (out of service)
  const NavigationStore nav(d);
  EXPECT_EQ(nav.kepler({System::Galileo, 5}, kT0)->iode, 1);
  EXPECT_TRUE(nav.unhealthy(System::Galileo).empty());
  // ESBC 2020-177's E14, the eccentric-orbit satellite under test: 390 = 0x186 in its
  // I/NAV records (E1-B and E5b HS 3) and 48 = 0x030 in its F/NAV ones (E5a HS 3).
  d.kepler[0].health = 390;
  d.kepler[1].health = 48;
  std::swap(d.kepler[0], d.kepler[1]);  // the F/NAV record first: the I/NAV one is reported
  const NavigationStore e14(d);
  EXPECT_EQ(e14.kepler({System::Galileo, 5}, kT0), nullptr);
  EXPECT_EQ(signalHealthText(d.kepler[1]), "E1-B signal in test (HS 3)");
  EXPECT_EQ(signalHealthText(d.kepler[0]), "E5a signal in test (HS 3)");
  ASSERT_EQ(e14.unhealthy(System::Galileo).size(), 1u);
  EXPECT_EQ(e14.unhealthy(System::Galileo)[0], "E05 (E1-B signal in test (HS 3))");
  d.kepler[1].health = 0x001;  // E1-B data validity status: working without guarantee
  EXPECT_EQ(signalHealthText(d.kepler[1]), "E1-B data not valid (DVS)");
  d.kepler[1].health = 0x003;
  EXPECT_EQ(signalHealthText(d.kepler[1]),
            "E1-B signal out of service (HS 1), data not valid (DVS)");
  // GPS: the whole 6-bit word counts (IS-GPS-200 20.3.3.3.1.4).
  KeplerEphemeris g = record(System::Gps, 0.0);
  g.health = 0x20;
  EXPECT_EQ(signalHealth(g), 0x20);
  EXPECT_EQ(signalHealthText(g), "SV health 32");
}

TEST(NavigationStore, GlonassHalfHourAndMergedFiles) {
  NavigationData a, b;
  GlonassEphemeris g;
  g.sat = {System::Glonass, 3};
  g.toe = kT0;
  g.frequency_number = -4;
  a.glonass = {g};
  g.toe = kT0 + 1800.0;
  b.glonass = {g};
  b.klobuchar = KlobucharParameters{};
  NavigationStore nav(a);
  nav.add(b);
  EXPECT_EQ(nav.glonassCount(), 2u);
  EXPECT_TRUE(nav.klobuchar().has_value());
  EXPECT_EQ(nav.glonass({System::Glonass, 3}, kT0 + 1000.0)->toe, kT0 + 1800.0);
  EXPECT_EQ(nav.glonass({System::Glonass, 3}, kT0 - 1801.0), nullptr);
  EXPECT_EQ(nav.glonassFrequencyNumber(3), -4);
}

}  // namespace
}  // namespace ommgps::gnss
