#include <gtest/gtest.h>

#include "ommgps/core/gps_time.hpp"

using ommgps::CalendarTime;
using ommgps::GpsTime;

TEST(GpsTime, WeekRolloverDateIsWeek2048) {
  // The second GPS week-number rollover: 2019-04-07 00:00:00 GPST began week 2048.
  const GpsTime t = GpsTime::fromCalendar({2019, 4, 7, 0, 0, 0.0});
  EXPECT_EQ(t.week(), 2048);
  EXPECT_DOUBLE_EQ(t.tow(), 0.0);
  EXPECT_EQ(GpsTime::fromWeekTow(2048, 0.0), t);
}

TEST(GpsTime, CalendarRoundTripKeepsFraction) {
  const CalendarTime c{2016, 6, 6, 12, 34, 56.789};
  const CalendarTime back = GpsTime::fromCalendar(c).calendar();
  EXPECT_EQ(back.year, 2016);
  EXPECT_EQ(back.month, 6);
  EXPECT_EQ(back.day, 6);
  EXPECT_EQ(back.hour, 12);
  EXPECT_EQ(back.minute, 34);
  EXPECT_NEAR(back.second, 56.789, 1e-9);
}

TEST(GpsTime, UtcAppliesLeapSeconds) {
  // IERS: GPST - UTC = 18 s from 2017-01-01, 17 s before it, 13 s in 2005.
  EXPECT_DOUBLE_EQ(
      GpsTime::fromUtc({2017, 1, 1, 0, 0, 0.0}) - GpsTime::fromCalendar({2017, 1, 1, 0, 0, 0.0}),
      18.0);
  EXPECT_DOUBLE_EQ(GpsTime::fromUtc({2016, 12, 31, 23, 59, 59.0}) -
                       GpsTime::fromCalendar({2016, 12, 31, 23, 59, 59.0}),
                   17.0);
  EXPECT_DOUBLE_EQ(
      GpsTime::fromUtc({2005, 6, 1, 0, 0, 0.0}) - GpsTime::fromCalendar({2005, 6, 1, 0, 0, 0.0}),
      13.0);
  const CalendarTime u = GpsTime::fromCalendar({2020, 6, 25, 0, 0, 18.0}).utcCalendar();
  EXPECT_EQ(u.hour, 0);
  EXPECT_NEAR(u.second, 0.0, 1e-9);
}

// POSIX seconds, by hand: 1771257515 is 20500 days and 57515 s after 1970-01-01, i.e.
// 2026-02-16T15:58:35Z (a WMATA GTFS-realtime timestamp); 1483228799.5 is the last half
// second before the 2017 leap second, 17 s behind GPS time; 1483228800 is 18 s behind.
TEST(GpsTime, PosixSecondsAreUtcWithTheLeapSeconds) {
  EXPECT_EQ(GpsTime::fromPosix(1771257515.0).iso(),
            GpsTime::fromUtc({2026, 2, 16, 15, 58, 35.0}).iso());
  EXPECT_DOUBLE_EQ(
      GpsTime::fromPosix(1771257515.25) - GpsTime::fromUtc({2026, 2, 16, 15, 58, 35.0}), 0.25);
  EXPECT_DOUBLE_EQ(
      GpsTime::fromPosix(1483228799.5) - GpsTime::fromCalendar({2016, 12, 31, 23, 59, 59.5}), 17.0);
  EXPECT_DOUBLE_EQ(
      GpsTime::fromPosix(1483228800.0) - GpsTime::fromCalendar({2017, 1, 1, 0, 0, 0.0}), 18.0);
  EXPECT_DOUBLE_EQ(GpsTime::fromPosix(GpsTime::kEpochPosix) - GpsTime(), 0.0);
}

TEST(GpsTime, ParsesIsoWithAndWithoutZone) {
  const auto gps = GpsTime::parseIso("2016-06-06T10:00:00.5");
  ASSERT_TRUE(gps);
  EXPECT_EQ(*gps, GpsTime::fromCalendar({2016, 6, 6, 10, 0, 0.5}));
  const auto utc = GpsTime::parseIso("2016-06-06T10:00:00Z");
  ASSERT_TRUE(utc);
  EXPECT_DOUBLE_EQ(*utc - GpsTime::fromCalendar({2016, 6, 6, 10, 0, 0.0}), 17.0);
  const auto offset = GpsTime::parseIso("2016-06-06 12:00:00+02:00");
  ASSERT_TRUE(offset);
  EXPECT_EQ(*offset, *utc);
  EXPECT_FALSE(GpsTime::parseIso("2016-13-06T10:00:00"));
  EXPECT_FALSE(GpsTime::parseIso("2016-06-06T10:00"));
  EXPECT_FALSE(GpsTime::parseIso("2016-06-06T10:00:00Q"));
  EXPECT_FALSE(GpsTime::parseIso("2016-06-06T10:00:00."));
}

TEST(GpsTime, IsoFormatRoundsOnce) {
  EXPECT_EQ(GpsTime::fromCalendar({2016, 6, 6, 10, 0, 59.9996}).iso(3), "2016-06-06T10:01:00.000");
  EXPECT_EQ(GpsTime::fromCalendar({2016, 6, 6, 10, 0, 1.25}).iso(2), "2016-06-06T10:00:01.25");
  EXPECT_EQ(GpsTime::fromCalendar({2016, 6, 6, 10, 0, 1.25}).iso(0), "2016-06-06T10:00:01");
}

TEST(GpsTime, IsoFormatPadsAsPrintfDoes) {
  // Fields zero-padded to their width (the sign counts), longer years in full.
  EXPECT_EQ(GpsTime::fromCalendar({987, 1, 2, 3, 4, 5.0625}).iso(4), "0987-01-02T03:04:05.0625");
  EXPECT_EQ(GpsTime::fromCalendar({12345, 12, 31, 23, 59, 9.0}).iso(1), "12345-12-31T23:59:09.0");
  EXPECT_EQ(GpsTime::fromCalendar({-44, 3, 15, 0, 0, 0.0}).iso(0), "-044-03-15T00:00:00");
  EXPECT_EQ(GpsTime::fromCalendar({2020, 6, 25, 0, 0, 0.123456789}).iso(9),
            "2020-06-25T00:00:00.123456789");
}

TEST(GpsTime, ArithmeticAcrossWeeks) {
  const GpsTime t = GpsTime::fromWeekTow(1900, 604799.75);
  const GpsTime u = t + 0.5;
  EXPECT_EQ(u.week(), 1901);
  EXPECT_NEAR(u.tow(), 0.25, 1e-12);
  EXPECT_NEAR(u - t, 0.5, 1e-12);
  EXPECT_TRUE(t < u);
}
