// RINEX 2 -> 3 code mapping and the SPP pseudorange choice. Truth: the RINEX 2.11 and
// 3.05 definitions (tables in rinex_observation_codes.hpp), and satellites built by hand.

#include <gtest/gtest.h>

#include <cstring>

#include "ommgps/gnss/rinex_observation_codes.hpp"
#include "ommgps/gnss/signal_selection.hpp"

namespace ommgps::gnss {
namespace {

TEST(RinexObservationCodes, Rinex2NamesMapPerSystem) {
  EXPECT_EQ(rinex3CodeFromRinex2("C1", System::Gps), "C1C");
  EXPECT_EQ(rinex3CodeFromRinex2("P1", System::Gps), "C1W");
  EXPECT_EQ(rinex3CodeFromRinex2("P2", System::Gps), "C2W");
  EXPECT_EQ(rinex3CodeFromRinex2("C2", System::Gps), "C2X");  // 2.11: L2C
  EXPECT_EQ(rinex3CodeFromRinex2("L2", System::Gps), "L2W");
  EXPECT_EQ(rinex3CodeFromRinex2("S1", System::Gps), "S1C");
  EXPECT_EQ(rinex3CodeFromRinex2("L5", System::Gps), "L5X");
  EXPECT_EQ(rinex3CodeFromRinex2("C1", System::Glonass), "C1C");
  EXPECT_EQ(rinex3CodeFromRinex2("P1", System::Glonass), "C1P");
  EXPECT_EQ(rinex3CodeFromRinex2("C2", System::Glonass), "C2C");
  EXPECT_EQ(rinex3CodeFromRinex2("L2", System::Glonass), "L2P");
  EXPECT_EQ(rinex3CodeFromRinex2("C1", System::Galileo), "C1X");
  EXPECT_EQ(rinex3CodeFromRinex2("C7", System::Galileo), "C7X");
  EXPECT_EQ(rinex3CodeFromRinex2("C8", System::Galileo), "C8X");
  EXPECT_EQ(rinex3CodeFromRinex2("C2", System::Beidou), "C2I");
  EXPECT_EQ(rinex3CodeFromRinex2("L7", System::Beidou), "L7I");
  EXPECT_EQ(rinex3CodeFromRinex2("C1", System::Sbas), "C1C");
  EXPECT_EQ(rinex3CodeFromRinex2("C2", System::Qzss), "C2X");
  // Names that mean nothing for the system, or nothing at all.
  EXPECT_EQ(rinex3CodeFromRinex2("P1", System::Galileo), "");
  EXPECT_EQ(rinex3CodeFromRinex2("C5", System::Glonass), "");
  EXPECT_EQ(rinex3CodeFromRinex2("C1", System::Beidou), "");
  EXPECT_EQ(rinex3CodeFromRinex2("L9", System::Gps), "");
  EXPECT_FALSE(isKnownRinex2Name("L9"));
  EXPECT_FALSE(isKnownRinex2Name("P5"));
  EXPECT_TRUE(isKnownRinex2Name("D7"));
}

TEST(RinexObservationCodes, Rinex3CodeShapeAndSystemLetters) {
  EXPECT_TRUE(isRinex3Code("C1C"));
  EXPECT_TRUE(isRinex3Code("L2W"));
  EXPECT_FALSE(isRinex3Code("Q2I"));
  EXPECT_FALSE(isRinex3Code("C0C"));
  EXPECT_FALSE(isRinex3Code("C1"));
  EXPECT_FALSE(isRinex3Code("C1c"));
  System sys;
  ASSERT_TRUE(systemFromLetter(' ', sys));
  EXPECT_EQ(sys, System::Gps);
  ASSERT_TRUE(systemFromLetter('C', sys));
  EXPECT_EQ(sys, System::Beidou);
  EXPECT_FALSE(systemFromLetter('X', sys));
}

SatObservation sat(System sys, std::initializer_list<Signal> signals) {
  SatObservation s;
  s.sat = {sys, 5};
  s.signals = signals;
  return s;
}

Signal sig(const char* code, double value, int lli = 0, int ssi = 0) {
  Signal s;
  std::memcpy(s.code, code, 3);
  s.value = value;
  s.lli = lli;
  s.ssi = ssi;
  return s;
}

TEST(SignalSelection, GpsPrefersCaCodeThenP1) {
  const auto both =
      selectPseudorange(sat(System::Gps, {sig("C1W", 2.0e7 + 1.0), sig("C1C", 2.0e7, 0, 7),
                                          sig("S1C", 45.5), sig("L1C", 1.0e8, 1)}));
  ASSERT_TRUE(both.has_value());
  EXPECT_EQ(both->code, "C1C");
  EXPECT_DOUBLE_EQ(both->pseudorange_m, 2.0e7);
  EXPECT_EQ(both->ssi, 7);
  EXPECT_EQ(both->lli, 1);  // from the L1C phase
  ASSERT_TRUE(both->snr_dbhz.has_value());
  EXPECT_DOUBLE_EQ(*both->snr_dbhz, 45.5);

  // Zero C1C counts as missing; P1 then feeds, with band-1 strength S1C.
  const auto p1 =
      selectPseudorange(sat(System::Gps, {sig("C1C", 0.0), sig("C1W", 2.1e7), sig("S1C", 40.0)}));
  ASSERT_TRUE(p1.has_value());
  EXPECT_EQ(p1->code, "C1W");
  EXPECT_DOUBLE_EQ(*p1->snr_dbhz, 40.0);
  EXPECT_FALSE(selectPseudorange(sat(System::Gps, {sig("C2W", 2.1e7), sig("C5Q", 2.1e7)})));
}

// precision_first: GPS P(Y) (C1W) and GLONASS P (C1P), whose codes the broadcast clocks
// refer to, before C/A; C/A where a receiver tracks no P, and no other system changes.
TEST(SignalSelection, PrecisionFirstTakesTheCodeOfTheBroadcastClock) {
  const SatObservation gps = sat(System::Gps, {sig("C1C", 2.0e7), sig("C1W", 2.0e7 + 1.0)});
  EXPECT_EQ(selectPseudorange(gps, true)->code, "C1W");
  EXPECT_DOUBLE_EQ(selectPseudorange(gps, true)->pseudorange_m, 2.0e7 + 1.0);
  EXPECT_EQ(selectPseudorange(gps, false)->code, "C1C");
  EXPECT_EQ(selectPseudorange(sat(System::Gps, {sig("C1C", 2.0e7)}), true)->code, "C1C");
  const SatObservation glo = sat(System::Glonass, {sig("C1C", 2.2e7), sig("C1P", 2.2e7 + 2.0)});
  EXPECT_EQ(selectPseudorange(glo, true)->code, "C1P");
  EXPECT_EQ(selectPseudorange(glo, false)->code, "C1C");
  for (System s : {System::Galileo, System::Beidou, System::Qzss, System::Sbas, System::Navic})
    EXPECT_EQ(pseudorangePriority(s, true), pseudorangePriority(s, false));
}

TEST(SignalSelection, OtherSystemsFollowTheirLists) {
  const auto bds = selectPseudorange(sat(System::Beidou, {sig("C7I", 3.9e7), sig("C2I", 4.0e7)}));
  EXPECT_EQ(bds->code, "C2I");
  const auto gal = selectPseudorange(sat(System::Galileo, {sig("C5Q", 2.5e7), sig("C1X", 2.6e7)}));
  EXPECT_EQ(gal->code, "C1X");
  EXPECT_FALSE(gal->snr_dbhz.has_value());
  const auto glo = selectPseudorange(sat(System::Glonass, {sig("C1P", 2.2e7), sig("C2C", 2.2e7)}));
  EXPECT_EQ(glo->code, "C1P");
  EXPECT_EQ(pseudorangePriority(System::Qzss).front(), "C1C");
  EXPECT_EQ(pseudorangePriority(System::Beidou).front(), "C2I");
}

}  // namespace
}  // namespace ommgps::gnss
