// The navigation reader against the real files of ../shared/data. Truth: record counts per
// system from the rnxcheck figures in each folder's VERIFY_rnxcheck.txt (also a grep count
// of record start lines), decoded fields against the raw text quoted in each test, and the
// GPST conversions worked out by hand (calendar -> week and seconds of week).

#include <gtest/gtest.h>

#include <map>

#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "rinex_test_files.hpp"

namespace ommgps::gnss {
namespace {

using test::gpst;
using test::rinexTestFile;
using test::sharedFile;

std::map<char, int> keplerCounts(const NavigationData& nav) {
  std::map<char, int> n;
  for (const KeplerEphemeris& k : nav.kepler) ++n[static_cast<char>(k.sat.system)];
  return n;
}

const KeplerEphemeris& firstOf(const NavigationData& nav, System sys) {
  for (const KeplerEphemeris& k : nav.kepler)
    if (k.sat.system == sys) return k;
  throw std::runtime_error("no record of that system");
}

// brdc1180.21n, first record:
//  " 6 21  4 28 17 59 44.0 0.109337270260D-04 0.329691829393D-11 0.000000000000D+00"
//  "    0.310000000000D+02-0.968750000000D+02 0.369765402213D-08 0.256518534901D+00"
//  "   -0.510737299919D-05 0.225707876962D-02 0.122226774692D-04 0.515375527000D+04"
//  "    0.323984000000D+06 0.167638063431D-07-0.294507412083D+01-0.298023223877D-07"
//  "    0.983895632254D+00 0.158375000000D+03-0.983603167134D+00-0.758853037846D-08"
//  "   -0.732173355102D-10 0.100000000000D+01 0.215500000000D+04 0.000000000000D+00"
//  "    0.200000000000D+01 0.000000000000D+00 0.419095158577D-08 0.310000000000D+02"
//  "    0.322932000000D+06 0.400000000000D+01"
TEST(RinexNavigationReader, Rinex2GpsRecordFieldByField) {
  OMMGPS_REQUIRE_SHARED("static/slac-2021-118/brdc1180.21n");
  DefectTally defects;
  const NavigationData nav =
      readRinexNavigation(sharedFile("static/slac-2021-118/brdc1180.21n"), &defects);
  EXPECT_EQ(nav.kepler.size(), 105u);
  EXPECT_TRUE(nav.glonass.empty());
  EXPECT_TRUE(defects.empty()) << defects.summary();
  EXPECT_EQ(nav.leap_seconds, 18);
  ASSERT_TRUE(nav.klobuchar.has_value());
  EXPECT_DOUBLE_EQ(nav.klobuchar->alpha[0], 0.9313e-08);
  EXPECT_DOUBLE_EQ(nav.klobuchar->alpha[3], -0.1192e-06);
  EXPECT_DOUBLE_EQ(nav.klobuchar->beta[1], 0.4915e+05);
  EXPECT_DOUBLE_EQ(nav.klobuchar->beta[2], -0.1311e+06);
  EXPECT_FALSE(nav.beidou_klobuchar.has_value());

  const KeplerEphemeris& e = nav.kepler.front();
  EXPECT_EQ(e.sat.str(), "G06");
  EXPECT_EQ(e.toc, gpst(2021, 4, 28, 17, 59, 44.0));
  EXPECT_DOUBLE_EQ(e.af0, 0.109337270260e-04);
  EXPECT_DOUBLE_EQ(e.af1, 0.329691829393e-11);
  EXPECT_EQ(e.iode, 31);
  EXPECT_DOUBLE_EQ(e.crs, -96.875);
  EXPECT_DOUBLE_EQ(e.delta_n, 0.369765402213e-08);
  EXPECT_DOUBLE_EQ(e.cuc, -0.510737299919e-05);
  EXPECT_DOUBLE_EQ(e.e, 0.225707876962e-02);
  EXPECT_DOUBLE_EQ(e.sqrt_a, 5153.75527);
  EXPECT_DOUBLE_EQ(e.omega0, -0.294507412083e+01);
  EXPECT_DOUBLE_EQ(e.i0, 0.983895632254);
  EXPECT_DOUBLE_EQ(e.crc, 158.375);
  EXPECT_DOUBLE_EQ(e.omega_dot, -0.758853037846e-08);
  EXPECT_DOUBLE_EQ(e.idot, -0.732173355102e-10);
  EXPECT_DOUBLE_EQ(e.accuracy, 2.0);
  EXPECT_EQ(e.health, 0);
  EXPECT_DOUBLE_EQ(e.tgd[0], 0.419095158577e-08);
  EXPECT_EQ(e.iodc, 31);
  EXPECT_DOUBLE_EQ(e.transmission_tow, 322932.0);
  EXPECT_DOUBLE_EQ(e.fit_interval_h, 4.0);
  // 2021-04-28 is the Wednesday of GPS week 2155: 3 d + 17:59:44 = 323984 s, the toe field.
  EXPECT_EQ(e.week, 2155);
  EXPECT_EQ(e.toe, GpsTime::fromWeekTow(2155, 323984.0));
}

TEST(RinexNavigationReader, Rinex2GpsCountsOfOtherFiles) {
  OMMGPS_REQUIRE_SHARED("static/geonet-0759-3040-2005/07590920.05n");
  const NavigationData a =
      readRinexNavigation(sharedFile("static/geonet-0759-3040-2005/07590920.05n"));
  const NavigationData b =
      readRinexNavigation(sharedFile("static/geonet-0759-3040-2005/30400920.05n"));
  EXPECT_EQ(a.kepler.size(), 162u);
  EXPECT_EQ(b.kepler.size(), 164u);
  EXPECT_EQ(a.leap_seconds, 13);
  // "    1.1180D-08  1.4900D-08 -5.9600D-08 -5.9600D-08          ION ALPHA"
  EXPECT_DOUBLE_EQ(a.klobuchar->alpha[0], 1.1180e-08);
  EXPECT_DOUBLE_EQ(a.klobuchar->beta[2], -1.9660e+05);
  // " 1 05  4  2  2  0  0.0 3.966595977540D-04 ...": 2005-03-27 starts GPS week 1316
  // (9212 days after 1980-01-06): full weeks, past the 1999 rollover; the file spans
  // 04-01 23:59:44 to 04-03 00:00, weeks 1316 and 1317.
  EXPECT_EQ(a.kepler.front().toc, gpst(2005, 4, 2, 2, 0, 0.0));
  EXPECT_DOUBLE_EQ(a.kepler.front().af0, 3.966595977540e-04);
  EXPECT_EQ(a.kepler.front().week, 1316);
  for (const KeplerEphemeris& k : a.kepler) EXPECT_TRUE(k.week == 1316 || k.week == 1317);

  OMMGPS_REQUIRE_SHARED("smartloc-berlin-potsdamer-platz/brdc1580.16n");
  const NavigationData c =
      readRinexNavigation(sharedFile("smartloc-berlin-potsdamer-platz/brdc1580.16n"));
  EXPECT_EQ(c.kepler.size(), 418u);
  EXPECT_EQ(c.leap_seconds, 17);
}

// brdc1580.16g, first record:
//  " 1 16  6  6  0 15  0.0-0.142809003591D-03 0.000000000000D+00 0.300000000000D+02"
//  "   -0.655342626953D+04-0.518354415894D+00-0.931322574616D-09 0.000000000000D+00"
//  "    0.226091289062D+05 0.124916648865D+01-0.279396772385D-08 0.100000000000D+01"
//  "    0.985101660156D+04-0.321309471130D+01 0.000000000000D+00 0.000000000000D+00"
TEST(RinexNavigationReader, Rinex2GlonassInUtcToGpst) {
  OMMGPS_REQUIRE_SHARED("smartloc-berlin-potsdamer-platz/brdc1580.16g");
  DefectTally defects;
  const NavigationData nav =
      readRinexNavigation(sharedFile("smartloc-berlin-potsdamer-platz/brdc1580.16g"), &defects);
  EXPECT_EQ(nav.glonass.size(), 1169u);
  EXPECT_TRUE(nav.kepler.empty());
  EXPECT_TRUE(defects.empty()) << defects.summary();
  const GlonassEphemeris& g = nav.glonass.front();
  EXPECT_EQ(g.sat.str(), "R01");
  EXPECT_EQ(g.toe, gpst(2016, 6, 6, 0, 15, 17.0));        // UTC + 17 s in 2016
  EXPECT_EQ(g.frame_time, gpst(2016, 6, 6, 0, 0, 47.0));  // tk = 30 s of the UTC day
  EXPECT_DOUBLE_EQ(g.tau_n, -0.142809003591e-03);
  EXPECT_DOUBLE_EQ(g.gamma_n, 0.0);
  EXPECT_DOUBLE_EQ(g.pos[0], -6553426.26953);
  EXPECT_DOUBLE_EQ(g.vel[0], -518.354415894);
  EXPECT_DOUBLE_EQ(g.acc[0], -0.931322574616e-06);
  EXPECT_DOUBLE_EQ(g.pos[1], 22609128.9062);
  EXPECT_DOUBLE_EQ(g.pos[2], 9851016.60156);
  EXPECT_EQ(g.health, 0);
  EXPECT_EQ(g.frequency_number, 1);
  EXPECT_EQ(nav.glonass[1].frequency_number, -4);  // R02: "...-0.400000000000D+01"
}

TEST(RinexNavigationReader, Rinex305MixedEsbc) {
  OMMGPS_REQUIRE_SHARED("static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx");
  DefectTally defects;
  const NavigationData nav = readRinexNavigation(
      sharedFile("static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx"), &defects);
  const std::map<char, int> n = keplerCounts(nav);
  EXPECT_EQ(n.at('G'), 257);
  EXPECT_EQ(n.at('E'), 1602);
  EXPECT_EQ(n.at('C'), 357);
  EXPECT_EQ(n.at('J'), 15);
  EXPECT_EQ(nav.glonass.size(), 510u);
  EXPECT_EQ(defects.count(rinex_defect::kUnsupportedNavigationSystem), 2130);  // SBAS
  EXPECT_EQ(defects.entries().at(rinex_defect::kUnsupportedNavigationSystem).first_line, 20606);
  EXPECT_EQ(defects.total(), 2130);
  EXPECT_EQ(nav.leap_seconds, 18);
  // "GPSA   4.6566e-09  1.4901e-08 -5.9605e-08 -1.1921E-07       IONOSPHERIC CORR"
  EXPECT_DOUBLE_EQ(nav.klobuchar->alpha[0], 4.6566e-09);
  EXPECT_DOUBLE_EQ(nav.klobuchar->alpha[3], -1.1921e-07);
  EXPECT_DOUBLE_EQ(nav.klobuchar->beta[0], 8.1920e+04);
  EXPECT_FALSE(nav.beidou_klobuchar.has_value());

  // "C05 2020 06 24 22 00 00-5.154609680176e-04-6.708145150469e-11 0.000000000000e+00"
  // toe "3.384000000000e+05" s of BDT week 755 (field "7.550000000000e+02"); TGD1 1e-10,
  // TGD2 -9.3e-09, AODC 0. BDT + 14 s = GPST, BDT week + 1356 = GPS week 2111.
  const KeplerEphemeris& c = firstOf(nav, System::Beidou);
  EXPECT_EQ(c.sat.str(), "C05");
  EXPECT_EQ(c.toc, gpst(2020, 6, 24, 22, 0, 14.0));
  EXPECT_DOUBLE_EQ(c.af0, -5.154609680176e-04);
  EXPECT_EQ(c.toe, GpsTime::fromWeekTow(755 + 1356, 338400.0 + 14.0));
  EXPECT_EQ(c.week, 2111);
  EXPECT_EQ(c.iode, 1);
  EXPECT_DOUBLE_EQ(c.tgd[0], 1.0e-10);
  EXPECT_DOUBLE_EQ(c.tgd[1], -9.3e-09);
  EXPECT_DOUBLE_EQ(c.transmission_tow, 338427.6);

  // "E01 2020 06 24 23 30 00-8.846927667037e-04 ..." IODnav 61, toe 343800 of GAL week
  // 2111 (= GPS week), data sources 258, SISA 3.12, BGD E5a/E1 -1.862645149231e-09.
  const KeplerEphemeris& e = firstOf(nav, System::Galileo);
  EXPECT_EQ(e.toc, gpst(2020, 6, 24, 23, 30, 0.0));
  EXPECT_EQ(e.toe, GpsTime::fromWeekTow(2111, 343800.0));
  EXPECT_EQ(e.iode, 61);
  EXPECT_EQ(e.data_sources, 258);
  EXPECT_DOUBLE_EQ(e.accuracy, 3.12);
  EXPECT_DOUBLE_EQ(e.tgd[0], -1.862645149231e-09);

  // "R01 2020 06 24 23 15 00 6.355904042721e-05 0.000000000000e+00 3.420000000000e+05":
  // tk = 342000 s of the UTC week = Wednesday 23:00:00 UTC.
  const GlonassEphemeris& r = nav.glonass.front();
  EXPECT_EQ(r.toe, gpst(2020, 6, 24, 23, 15, 18.0));
  EXPECT_EQ(r.frame_time, gpst(2020, 6, 24, 23, 0, 18.0));
  EXPECT_DOUBLE_EQ(r.pos[0], 1.090894238281e+07);
}

TEST(RinexNavigationReader, MergesSeveralFiles) {
  OMMGPS_REQUIRE_SHARED("static/esbc-2020-177/MOJN00DNK_R_20201770000_01D_MN.rnx");
  OMMGPS_REQUIRE_SHARED("smartloc-berlin-potsdamer-platz/BRDC00WRD_U_20161580000_01D_MN.rnx");
  RinexNavigationReader reader;
  reader.read(sharedFile("smartloc-berlin-potsdamer-platz/BRDC00WRD_U_20161580000_01D_MN.rnx"));
  std::map<char, int> n = keplerCounts(reader.data());
  EXPECT_EQ(n.at('G'), 295);  // RINEX 3.03: no iono, no leap seconds in its header
  EXPECT_EQ(n.at('E'), 126);
  EXPECT_EQ(n.at('C'), 32);
  EXPECT_EQ(reader.data().glonass.size(), 588u);
  EXPECT_FALSE(reader.data().klobuchar.has_value());
  EXPECT_EQ(reader.data().leap_seconds, 0);
  reader.read(sharedFile("static/esbc-2020-177/MOJN00DNK_R_20201770000_01D_MN.rnx"));
  n = keplerCounts(reader.data());
  EXPECT_EQ(n.at('G'), 295 + 240);
  EXPECT_EQ(n.at('E'), 126 + 1662);
  EXPECT_EQ(n.at('C'), 32 + 344);
  EXPECT_EQ(n.at('J'), 20);
  EXPECT_EQ(reader.data().glonass.size(), 588u + 464u);
  EXPECT_TRUE(reader.data().klobuchar.has_value());
  EXPECT_EQ(reader.data().leap_seconds, 18);
  EXPECT_EQ(reader.defects().count(rinex_defect::kUnsupportedNavigationSystem), 2168);
}

// A RINEX 3 record written with 'D' exponents, negative fields run together:
//  "G01 2020 06 25 04 00 00 1.604342833161D-05 7.048583938740D-12 0.000000000000D+00"
//  "     5.800000000000D+01-3.968750000000D+01 4.304822170265D-09 6.342094507864D-01"
TEST(RinexNavigationReader, Rinex3DExponentsAndRunTogetherFields) {
  const NavigationData nav = readRinexNavigation(rinexTestFile("nav_d_exponents_r304.rnx"));
  ASSERT_EQ(nav.kepler.size(), 1u);
  const KeplerEphemeris& g = nav.kepler.front();
  EXPECT_EQ(g.toc, gpst(2020, 6, 25, 4, 0, 0.0));
  EXPECT_DOUBLE_EQ(g.af0, 1.604342833161e-05);
  EXPECT_EQ(g.iode, 58);
  EXPECT_DOUBLE_EQ(g.crs, -39.6875);
  EXPECT_DOUBLE_EQ(g.m0, 6.342094507864e-01);
  EXPECT_EQ(g.toe, GpsTime::fromWeekTow(2111, 360000.0));
  ASSERT_TRUE(nav.klobuchar.has_value());
  EXPECT_DOUBLE_EQ(nav.klobuchar->alpha[1], 1.4901e-08);  // "GPSA   4.6566D-09  1.4901D-08"
  EXPECT_DOUBLE_EQ(nav.klobuchar->beta[3], -5.2429e+05);
  // "BDSA   1.1176D-08 ..." and "BDSB   1.4131D+05 -5.2429D+05 ..."
  ASSERT_TRUE(nav.beidou_klobuchar.has_value());
  EXPECT_DOUBLE_EQ(nav.beidou_klobuchar->alpha[0], 1.1176e-08);
  EXPECT_DOUBLE_EQ(nav.beidou_klobuchar->alpha[2], -4.1723e-07);
  EXPECT_DOUBLE_EQ(nav.beidou_klobuchar->beta[1], -5.2429e+05);
}

}  // namespace
}  // namespace ommgps::gnss
