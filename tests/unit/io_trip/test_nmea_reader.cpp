#include <gtest/gtest.h>

#include <fstream>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/io/nmea_reader.hpp"
#include "test_support.hpp"

using namespace ommgps;

namespace {
std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = test::scratchDir("nmea_" + name) / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// NMEA checksum, computed here independently of the reader.
std::string sentence(const std::string& body) {
  unsigned char sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  char buf[8];
  std::snprintf(buf, sizeof buf, "*%02X", sum);
  return "$" + body + buf + "\r\n";
}

double deg(double rad) {
  return rad * kRadToDeg;
}
}  // namespace

TEST(Nmea, RtklibLogOfTheSmartLocRun) {
  OMMGPS_REQUIRE_SHARED("nmea-samples/rtklib_spp_smartloc_potsdamer.nmea");
  io::NmeaReader r(
      (test::sharedData() / "nmea-samples/rtklib_spp_smartloc_potsdamer.nmea").string());
  gnss::PositionFix f, first, last;
  int n = 0;
  while (r.next(f)) {
    if (n++ == 0) first = f;
    last = f;
  }
  // 192 GGA sentences with a fix (grep -c GGA), each paired with an RMC of the same time.
  EXPECT_EQ(n, 192);
  EXPECT_TRUE(r.defects().empty()) << r.defects().summary();
  // $GNGGA,111053.60,5230.3072499,N,01322.3752386,E,1,11,1.0,101.150,M,40.055,M
  EXPECT_NEAR(deg(first.lat), 52.0 + 30.3072499 / 60.0, 1e-12);
  EXPECT_NEAR(deg(first.lon), 13.0 + 22.3752386 / 60.0, 1e-12);
  ASSERT_TRUE(first.height);
  EXPECT_NEAR(*first.height, 101.150 + 40.055, 1e-9);
  EXPECT_EQ(first.nsat, 11);
  EXPECT_DOUBLE_EQ(first.hdop, 1.0);
  // 2016-06-06 11:10:53.6 UTC is 17 leap seconds behind GPST.
  EXPECT_NEAR(first.time - GpsTime::fromCalendar({2016, 6, 6, 11, 11, 10.6}), 0.0, 1e-9);
  EXPECT_NEAR(last.time - GpsTime::fromCalendar({2016, 6, 6, 11, 15, 14.7}), 0.0, 1e-9);
}

TEST(Nmea, SkipsAndCountsBadSentences) {
  std::string text = sentence("GPRMC,235959.00,A,5130.0000,N,00007.5000,W,0.0,,311224,,,A") +
                     sentence("GPGGA,235959.00,5130.0000,N,00007.5000,W,1,08,0.9,20.0,M,45.5,M,,");
  text += "\x01\x02\xff$GPGGA,garbage\r\n";  // junk before a sentence with no checksum
  text +=
      "$GPGGA,12\x01\xff"
      "34*00\r\n";  // binary inside a sentence
  text += "$GPGGA,000000.00,5130.0001,N,00007.5000,W,1,08,0.9,20.0,M,45.5,M,,*00\r\n";  // checksum
  text += sentence("GPGGA,000000.00,5130.0002,N,00007.5000,W,0,00,,,M,,M,,");           // no fix
  text +=
      sentence("GPGGA,000001.00,5130.0003,S,00007.5000,E,1,05,1.5,21.0,M,,M,,");  // past midnight
  io::NmeaReader r(writeFile("bad.nmea", text));
  gnss::PositionFix f;
  ASSERT_TRUE(r.next(f));
  EXPECT_EQ(f.nsat, 8);
  EXPECT_NEAR(*f.height, 65.5, 1e-9);
  EXPECT_NEAR(deg(f.lon), -(7.5 / 60.0), 1e-12);
  ASSERT_TRUE(r.next(f));
  EXPECT_NEAR(deg(f.lat), -(30.0003 / 60.0 + 51.0), 1e-12);
  EXPECT_FALSE(f.height);  // no geoid separation given: no ellipsoidal height
  // 2025-01-01T00:00:01 UTC, the day after the RMC date.
  EXPECT_NEAR(f.time - GpsTime::fromUtc({2025, 1, 1, 0, 0, 1.0}), 0.0, 1e-9);
  EXPECT_FALSE(r.next(f));
  EXPECT_EQ(r.defects().count("binary or corrupt sentence"), 1);
  EXPECT_EQ(r.defects().count("sentence without checksum"), 1);
  EXPECT_EQ(r.defects().count("checksum mismatch"), 1);
  EXPECT_EQ(r.defects().count("GGA without a fix"), 1);
}

TEST(Nmea, GgaOnlyLogNeedsADateAndRmcOnlyLogGivesFixes) {
  const std::string gga = sentence("GNGGA,120000.00,5130.0,N,00007.0,W,1,04,2.0,10.0,M,46.0,M,,");
  io::NmeaReader undated(writeFile("gga.nmea", gga));
  gnss::PositionFix f;
  EXPECT_FALSE(undated.next(f));
  EXPECT_EQ(undated.defects().count("GGA before any RMC date"), 1);
  io::NmeaReader dated(writeFile("gga2.nmea", gga), CalendarTime{2024, 3, 12});
  ASSERT_TRUE(dated.next(f));
  EXPECT_NEAR(f.time - GpsTime::fromUtc({2024, 3, 12, 12, 0, 0.0}), 0.0, 1e-9);

  io::NmeaReader rmc(
      writeFile("rmc.nmea", sentence("GPRMC,120000.00,A,5130.0,N,00007.0,W,0.0,,120324,,,A") +
                                sentence("GPRMC,120001.00,A,5130.1,N,00007.0,W,0.0,,120324,,,A") +
                                sentence("GPRMC,120002.00,V,,,,,,,120324,,,N")));
  int n = 0;
  while (rmc.next(f)) ++n;
  EXPECT_EQ(n, 2);
  EXPECT_NEAR(deg(f.lat), 51.0 + 30.1 / 60.0, 1e-12);
  EXPECT_EQ(rmc.defects().count("RMC without a fix"), 1);
}
