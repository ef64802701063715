// The streaming observation reader against the real files of ../shared/data. Truth: epoch
// and satellite counts from an awk count of the raw text made when the tests were written
// (they equal the rnxcheck figures in each folder's VERIFY_rnxcheck.txt), header values and
// observations copied from the raw lines named in each test, hand-made files whose times
// follow from the leap-second table and the BDT offset.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>

#include "ommgps/gnss/rinex_observation_codes.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/gnss/signal_selection.hpp"
#include "rinex_test_files.hpp"

namespace ommgps::gnss {
namespace {

using test::gpst;
using test::rinexTestFile;
using test::sharedFile;
using test::signal;

struct FileCounts {
  long epochs = 0;
  long sat_records = 0;
  std::map<char, long> per_system;
  GpsTime first, last;
};

FileCounts countAll(RinexObservationReader& reader) {
  FileCounts c;
  ObservationEpoch epoch;
  while (reader.next(epoch)) {
    if (c.epochs == 0) c.first = epoch.time;
    c.last = epoch.time;
    ++c.epochs;
    c.sat_records += static_cast<long>(epoch.sats.size());
    for (const SatObservation& s : epoch.sats) ++c.per_system[static_cast<char>(s.sat.system)];
  }
  return c;
}

TEST(RinexObservationReader, Geonet210HeaderCountsAndFirstEpoch) {
  OMMGPS_REQUIRE_SHARED("static/geonet-0759-3040-2005/07590920.05o");
  RinexObservationReader reader(sharedFile("static/geonet-0759-3040-2005/07590920.05o"));
  const RinexObservationHeader& h = reader.header();
  EXPECT_DOUBLE_EQ(h.version, 2.10);
  EXPECT_EQ(h.marker_name, "0759");
  EXPECT_EQ(h.receiver_type, "TRIMBLE 5700");
  ASSERT_TRUE(h.approx_position.has_value());
  EXPECT_DOUBLE_EQ((*h.approx_position)[0], -3976219.5082);
  EXPECT_DOUBLE_EQ((*h.approx_position)[2], 3652512.9849);
  EXPECT_DOUBLE_EQ(h.interval, 30.0);
  EXPECT_EQ(h.time_system, "GPS");
  EXPECT_EQ(h.rinex2_obs_types, (std::vector<std::string>{"L1", "C1", "L2", "P2"}));
  EXPECT_EQ(h.obs_types.at(System::Gps), (std::vector<std::string>{"L1C", "C1C", "L2W", "C2W"}));

  ObservationEpoch epoch;
  ASSERT_TRUE(reader.next(epoch));
  EXPECT_EQ(epoch.time, gpst(2005, 4, 2, 0, 0, 0.0));
  ASSERT_EQ(epoch.sats.size(), 8u);  // " 05  4  2  0  0  0.0000000  0  8G 3G 7G 8..."
  EXPECT_EQ(epoch.sats[0].sat.str(), "G03");
  EXPECT_EQ(epoch.sats[7].sat.str(), "G28");
  // "  55923622.160    24767686.375    43647388.2424   24767684.8224"
  const SatObservation& g03 = epoch.sats[0];
  EXPECT_DOUBLE_EQ(signal(g03, "L1C")->value, 55923622.160);
  EXPECT_DOUBLE_EQ(signal(g03, "C1C")->value, 24767686.375);
  EXPECT_DOUBLE_EQ(signal(g03, "L2W")->value, 43647388.242);
  EXPECT_EQ(signal(g03, "L2W")->lli, 4);
  EXPECT_EQ(signal(g03, "C2W")->lli, 4);
  EXPECT_EQ(signal(g03, "C1C")->lli, 0);

  const FileCounts rest = countAll(reader);
  EXPECT_EQ(rest.epochs + 1, 120);
  EXPECT_EQ(rest.sat_records + 8, 948);
  EXPECT_EQ(rest.last, gpst(2005, 4, 2, 0, 59, 30.005));
  EXPECT_TRUE(reader.defects().empty()) << reader.defects().summary();
}

TEST(RinexObservationReader, Geonet3040Counts) {
  OMMGPS_REQUIRE_SHARED("static/geonet-0759-3040-2005/30400920.05o");
  RinexObservationReader reader(sharedFile("static/geonet-0759-3040-2005/30400920.05o"));
  const FileCounts c = countAll(reader);
  EXPECT_EQ(c.epochs, 120);
  EXPECT_EQ(c.sat_records, 1039);
  EXPECT_EQ(c.last, gpst(2005, 4, 2, 0, 59, 29.996));
}

TEST(RinexObservationReader, Slac211MixedMapsRinex2NamesPerSystem) {
  OMMGPS_REQUIRE_SHARED("static/slac-2021-118/slac1180.21o");
  RinexObservationReader reader(sharedFile("static/slac-2021-118/slac1180.21o"));
  const RinexObservationHeader& h = reader.header();
  EXPECT_EQ(h.file_system, 'M');
  EXPECT_EQ(h.rinex2_obs_types.size(), 20u);
  EXPECT_EQ(h.antenna_type, "TRM59800.80     NONE");

  ObservationEpoch epoch;
  ASSERT_TRUE(reader.next(epoch));
  ASSERT_EQ(epoch.sats.size(), 25u);  // three lines of satellites, 12 + 12 + 1
  EXPECT_EQ(epoch.sats[24].sat.str(), "E15");
  // G15: " 122610995.213 7  95540973.904 6  23332073.875    23332083.105"
  //      "        42.200          37.800    23332082.176"   (L1 L2 C1 P2 P1 / S1 S2 C2 L5)
  const SatObservation& g15 = epoch.sats[0];
  EXPECT_EQ(g15.sat.str(), "G15");
  EXPECT_DOUBLE_EQ(signal(g15, "L1C")->value, 122610995.213);
  EXPECT_EQ(signal(g15, "L1C")->ssi, 7);
  EXPECT_DOUBLE_EQ(signal(g15, "C2W")->value, 23332083.105);
  EXPECT_DOUBLE_EQ(signal(g15, "S2W")->value, 37.8);
  EXPECT_DOUBLE_EQ(signal(g15, "C2X")->value, 23332082.176);  // RINEX 2.11 C2 is L2C
  EXPECT_EQ(signal(g15, "C1W"), nullptr);                     // P1 blank
  EXPECT_EQ(g15.signals.size(), 7u);                          // L1 L2 C1 P2 S1 S2 C2

  const FileCounts rest = countAll(reader);
  EXPECT_EQ(rest.epochs + 1, 241);
  EXPECT_EQ(rest.last, gpst(2021, 4, 28, 21, 0, 0.0));
}

TEST(RinexObservationReader, Slac211SatellitesPerSystem) {
  OMMGPS_REQUIRE_SHARED("static/slac-2021-118/slac1180.21o");
  RinexObservationReader reader(sharedFile("static/slac-2021-118/slac1180.21o"));
  const FileCounts c = countAll(reader);
  EXPECT_EQ(c.epochs, 241);
  EXPECT_EQ(c.sat_records, 5127);
  EXPECT_EQ(c.per_system.at('G'), 2356);
  EXPECT_EQ(c.per_system.at('R'), 1314);
  EXPECT_EQ(c.per_system.at('E'), 1457);
  EXPECT_EQ(c.first, gpst(2021, 4, 28, 19, 0, 0.0));
}

TEST(RinexObservationReader, SmartLoc211KeepsSignalStrengthAndSbas) {
  OMMGPS_REQUIRE_SHARED("smartloc-berlin-potsdamer-platz/Berlin_Potsdamer_Platz.obs");
  RinexObservationReader reader(
      sharedFile("smartloc-berlin-potsdamer-platz/Berlin_Potsdamer_Platz.obs"));
  EXPECT_FALSE(reader.header().approx_position.has_value());
  ObservationEpoch epoch;
  ASSERT_TRUE(reader.next(epoch));
  EXPECT_EQ(epoch.time, gpst(2016, 6, 6, 11, 10, 41.7));
  ASSERT_EQ(epoch.sats.size(), 19u);
  // G12: "  19834589.652 8 104231461.634 8        49.000 8       221.941 8"  (C1 L1 S1 D1)
  const SatObservation& g12 = epoch.sats[0];
  EXPECT_EQ(g12.sat.str(), "G12");
  EXPECT_DOUBLE_EQ(signal(g12, "C1C")->value, 19834589.652);
  EXPECT_EQ(signal(g12, "C1C")->ssi, 8);
  EXPECT_DOUBLE_EQ(signal(g12, "L1C")->value, 104231461.634);
  EXPECT_DOUBLE_EQ(signal(g12, "S1C")->value, 49.0);
  EXPECT_DOUBLE_EQ(signal(g12, "D1C")->value, 221.941);
  // R20: "  19784632.158 6 105797330.978 6        40.000 6      2212.847 6"
  EXPECT_EQ(epoch.sats[1].sat.str(), "R20");
  EXPECT_DOUBLE_EQ(signal(epoch.sats[1], "C1C")->value, 19784632.158);
  EXPECT_EQ(epoch.sats[18].sat.str(), "S20");

  const FileCounts rest = countAll(reader);
  EXPECT_EQ(rest.epochs + 1, 1375);
  EXPECT_EQ(rest.per_system.at('G') + 10, 11218);  // 10 GPS, 8 GLONASS, 1 SBAS in the first
  EXPECT_EQ(rest.per_system.at('R') + 8, 10019);
  EXPECT_EQ(rest.per_system.at('S') + 1, 33);
  EXPECT_EQ(rest.last, gpst(2016, 6, 6, 11, 15, 25.099));
}

TEST(RinexObservationReader, Esbc305GzipSixSystems) {
  OMMGPS_REQUIRE_SHARED("static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_30S_MO.rnx.gz");
  RinexObservationReader reader(
      sharedFile("static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_30S_MO.rnx.gz"));
  const RinexObservationHeader& h = reader.header();
  EXPECT_DOUBLE_EQ(h.version, 3.05);
  EXPECT_EQ(h.marker_name, "ESBC00DNK");
  EXPECT_DOUBLE_EQ(h.antenna_delta_hen[0], 0.2160);
  EXPECT_DOUBLE_EQ((*h.approx_position)[1], 532589.7313);
  EXPECT_EQ(h.obs_types.at(System::Beidou).front(), "C2I");
  EXPECT_EQ(h.obs_types.at(System::Glonass).size(), 20u);
  EXPECT_EQ(h.obs_types.at(System::Sbas).size(), 8u);
  EXPECT_EQ(h.glonass_frequency.size(), 23u);
  EXPECT_EQ(h.glonass_frequency.at(2), -4);  // "R02 -4"
  EXPECT_EQ(h.glonass_frequency.at(24), 2);
  EXPECT_EQ(h.signal_strength_unit, "DBHZ");
  EXPECT_EQ(*h.first_obs, gpst(2020, 6, 25, 0, 0, 0.0));

  ObservationEpoch epoch;
  ASSERT_TRUE(reader.next(epoch));
  ASSERT_EQ(epoch.sats.size(), 43u);
  // "C05  40715949.461 5                  40715946.882 6        -2.196 5 ..."
  const SatObservation& c05 = epoch.sats[0];
  EXPECT_EQ(c05.sat.str(), "C05");
  EXPECT_DOUBLE_EQ(signal(c05, "C2I")->value, 40715949.461);
  EXPECT_EQ(signal(c05, "C2I")->ssi, 5);
  EXPECT_EQ(signal(c05, "C6I"), nullptr);
  EXPECT_DOUBLE_EQ(signal(c05, "D2I")->value, -2.196);
  EXPECT_DOUBLE_EQ(signal(c05, "L2I")->value, 212018673.071);
  EXPECT_EQ(signal(c05, "L2I")->lli, 0);
  EXPECT_EQ(signal(c05, "L2I")->ssi, 5);
  EXPECT_DOUBLE_EQ(signal(c05, "S2I")->value, 34.5);

  const FileCounts rest = countAll(reader);
  EXPECT_EQ(rest.epochs + 1, 2880);
  EXPECT_EQ(rest.sat_records + 43, 130799);
  EXPECT_EQ(rest.last, gpst(2020, 6, 25, 23, 59, 30.0));
  EXPECT_TRUE(reader.defects().empty()) << reader.defects().summary();
}

TEST(RinexObservationReader, GlonassOnlyFileInUtcIsShiftedByLeapSeconds) {
  RinexObservationReader reader(rinexTestFile("glonass_utc_r211.obs"));
  EXPECT_EQ(reader.header().time_system, "GLO");
  EXPECT_EQ(reader.header().obs_types.count(System::Gps), 0u);
  ObservationEpoch epoch;
  ASSERT_TRUE(reader.next(epoch));
  // 2016-06-06 11:10:00 UTC(SU) is 17 s later in GPST (leap second table, 2015-07-01).
  EXPECT_EQ(epoch.time, gpst(2016, 6, 6, 11, 10, 17.0));
  EXPECT_EQ(*reader.header().first_obs, gpst(2016, 6, 6, 11, 10, 17.0));
  ASSERT_EQ(epoch.sats.size(), 2u);
  const Signal* l1 = signal(epoch.sats[0], "L1C");
  EXPECT_DOUBLE_EQ(l1->value, 110000000.5);
  EXPECT_EQ(l1->lli, 1);
  EXPECT_EQ(l1->ssi, 7);
  EXPECT_EQ(epoch.sats[1].signals.size(), 2u);  // C1 and S1; L1 blank
  ASSERT_TRUE(reader.next(epoch));
  EXPECT_EQ(epoch.time, gpst(2016, 6, 6, 11, 10, 18.0));
  EXPECT_FALSE(reader.next(epoch));
}

TEST(RinexObservationReader, BeidouTimeIsGpsTimeLess14Seconds) {
  RinexObservationReader reader(rinexTestFile("beidou_bdt_r305.obs"));
  EXPECT_EQ(reader.header().time_system, "BDT");
  ObservationEpoch epoch;
  ASSERT_TRUE(reader.next(epoch));
  EXPECT_EQ(epoch.time, gpst(2020, 6, 25, 0, 0, 14.0));
  // C05 twice: the first kept; G01 has no obs types in this header; Q2I is no RINEX code.
  ASSERT_EQ(epoch.sats.size(), 1u);
  EXPECT_DOUBLE_EQ(signal(epoch.sats[0], "C2I")->value, 38000000.25);
  EXPECT_DOUBLE_EQ(signal(epoch.sats[0], "S2I")->value, 41.5);
  EXPECT_EQ(epoch.sats[0].signals.size(), 2u);
  ASSERT_TRUE(reader.next(epoch));
  ASSERT_TRUE(reader.next(epoch));  // an epoch earlier than the one before: kept, counted
  EXPECT_EQ(epoch.time, gpst(2020, 6, 25, 0, 0, 14.0));
  EXPECT_FALSE(reader.next(epoch));

  const DefectTally& d = reader.defects();
  EXPECT_EQ(d.count(rinex_defect::kUnknownObservationCode), 1);
  EXPECT_EQ(d.entries().at(rinex_defect::kUnknownObservationCode).first_line, 3);
  EXPECT_EQ(d.count(rinex_defect::kSystemWithoutObsTypes), 1);
  EXPECT_EQ(d.entries().at(rinex_defect::kSystemWithoutObsTypes).first_line, 8);
  EXPECT_EQ(d.count(rinex_defect::kDuplicateSatellite), 1);
  EXPECT_EQ(d.entries().at(rinex_defect::kDuplicateSatellite).first_line, 9);
  EXPECT_EQ(d.count(rinex_defect::kEpochOutOfOrder), 1);
  EXPECT_EQ(d.entries().at(rinex_defect::kEpochOutOfOrder).first_line, 12);  // its epoch line
  EXPECT_EQ(d.total(), 4);
}

// RINEX 3.02, Table 8 (BDS codes): B1 is band 1, C1I/L1I/D1I/S1I; RINEX 3.03, Table 10 and
// its release notes: B1 back to band 2 as in 3.01, C2I/L2I/D2I/S2I. The two files hold the
// same epoch under the two names and must read alike; in 3.04 band 1 is B1C and stays so.
TEST(RinexObservationReader, Rinex302BeidouBand1IsB1I) {
  std::vector<SatObservation> sats;
  for (const char* name : {"beidou_b1_r302.obs", "beidou_b1_r303.obs"}) {
    RinexObservationReader reader(rinexTestFile(name));
    EXPECT_EQ(reader.header().obs_types.at(System::Beidou),
              (std::vector<std::string>{"C2I", "L2I", "D2I", "S2I"}))
        << name;
    ObservationEpoch epoch;
    ASSERT_TRUE(reader.next(epoch)) << name;
    ASSERT_EQ(epoch.sats.size(), 1u) << name;
    sats.push_back(epoch.sats[0]);
    EXPECT_EQ(reader.defects().total(), 0) << name;
  }
  for (const SatObservation& sat : sats) {
    EXPECT_DOUBLE_EQ(signal(sat, "C2I")->value, 21512345.678);
    EXPECT_DOUBLE_EQ(signal(sat, "L2I")->value, 112345678.123);
    EXPECT_DOUBLE_EQ(signal(sat, "D2I")->value, -1234.567);
    EXPECT_DOUBLE_EQ(signal(sat, "S2I")->value, 44.0);
    ASSERT_TRUE(selectPseudorange(sat));
    EXPECT_EQ(selectPseudorange(sat)->code, "C2I");
  }
  RinexObservationReader b1c(rinexTestFile("beidou_b1c_r304.obs"));
  EXPECT_EQ(b1c.header().obs_types.at(System::Beidou),
            (std::vector<std::string>{"C1X", "L1X", "D1X", "S1X"}));
  EXPECT_EQ(currentRinex3Code("C1I", System::Beidou, 3.02), "C2I");
  EXPECT_EQ(currentRinex3Code("C1I", System::Beidou, 3.03), "C1I");
  EXPECT_EQ(currentRinex3Code("C1C", System::Gps, 3.02), "C1C");
  EXPECT_EQ(currentRinex3Code("C1P", System::Beidou, 3.02), "C1P");
}

TEST(RinexObservationReader, EventFlagsUpdateHeaderAndAreNotEpochs) {
  RinexObservationReader reader(rinexTestFile("events_r211.obs"));
  ObservationEpoch epoch;
  ASSERT_TRUE(reader.next(epoch));
  EXPECT_EQ(epoch.flag, 0);
  EXPECT_DOUBLE_EQ((*reader.header().approx_position)[0], 3582105.2910);
  ASSERT_TRUE(reader.next(epoch));  // the flag-4 record is skipped, its header applied
  EXPECT_EQ(epoch.flag, 1);
  EXPECT_EQ(epoch.time, gpst(2016, 6, 6, 11, 10, 1.0));
  EXPECT_EQ(epoch.sats.size(), 2u);
  EXPECT_DOUBLE_EQ((*reader.header().approx_position)[0], 1.0);
  EXPECT_DOUBLE_EQ((*reader.header().approx_position)[2], 3.0);
  ASSERT_TRUE(reader.next(epoch));  // flag 5 (no time, no records) skipped; flag 6 kept
  EXPECT_EQ(epoch.flag, 6);
  EXPECT_EQ(epoch.sats[0].signals[0].lli, 1);
  ASSERT_TRUE(reader.next(epoch));
  EXPECT_EQ(epoch.time, gpst(2016, 6, 6, 11, 10, 3.0));
  EXPECT_FALSE(reader.next(epoch));
  EXPECT_EQ(reader.eventRecords(), 2);
  EXPECT_EQ(reader.epochsRead(), 4);
  EXPECT_TRUE(reader.defects().empty()) << reader.defects().summary();
}

TEST(RinexObservationReader, Rinex3EventsChangeTypesAndSite) {
  RinexObservationReader reader(rinexTestFile("events_r305.obs"));
  ObservationEpoch epoch;
  ASSERT_TRUE(reader.next(epoch));
  EXPECT_EQ(signal(epoch.sats[0], "L1C")->ssi, 8);
  ASSERT_TRUE(reader.next(epoch));  // after flag 4: G has one type, S1C
  EXPECT_EQ(reader.header().obs_types.at(System::Gps), std::vector<std::string>{"S1C"});
  ASSERT_EQ(epoch.sats[0].signals.size(), 1u);
  EXPECT_DOUBLE_EQ(signal(epoch.sats[0], "S1C")->value, 45.25);
  ASSERT_TRUE(reader.next(epoch));  // flag 3 with a blank date: a new site
  EXPECT_EQ(reader.header().marker_name, "NEWSITE");
  EXPECT_EQ(epoch.time, gpst(2020, 6, 25, 0, 0, 2.0));
  EXPECT_FALSE(reader.next(epoch));
  EXPECT_EQ(reader.eventRecords(), 2);
  EXPECT_TRUE(reader.defects().empty()) << reader.defects().summary();
}

}  // namespace
}  // namespace ommgps::gnss

namespace ommgps::gnss {
namespace {

// The hand-made BeiDou file's header and then `epochs` one-satellite epochs a second apart:
// every epoch is the same number of bytes, so after epoch k the reader has consumed the
// header plus k such records (and buffered some more).
std::string longFile(const std::string& folder, int epochs, std::size_t& header_bytes,
                     std::size_t& record_bytes) {
  std::ifstream in(rinexTestFile("beidou_bdt_r305.obs"));
  std::string text, line;
  while (std::getline(in, line)) {
    text += line + "\n";
    if (line.find("END OF HEADER") != std::string::npos) break;
  }
  header_bytes = text.size();
  for (int k = 0; k < epochs; ++k) {
    char record[96];
    std::snprintf(record, sizeof record, "> 2020 06 25 %02d %02d %02d.0000000  0  1\n%s\n",
                  k / 3600, k / 60 % 60, k % 60, "C06  37000000.500 6");
    record_bytes = std::strlen(record);
    text += record;
  }
  const auto path = test::scratchDir(folder) / "long.obs";
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST(RinexObservationReader, FractionReadFollowsTheBytesOfAPlainFile) {
  std::size_t header = 0, record = 0;
  const int epochs = 30000;
  const std::string plain = longFile("rinex-fraction", epochs, header, record);
  const double size = double(header + epochs * record);
  constexpr double kReadAhead = 2 << 17;  // zlib reads a plain file up to twice its buffer ahead
  RinexObservationReader reader(plain);
  ObservationEpoch e;
  double last = 0.0;
  for (long k = 1; reader.next(e); ++k) {
    const double consumed = (header + k * record) / size;
    EXPECT_GE(reader.fractionRead(), consumed) << k;
    EXPECT_LE(reader.fractionRead(), consumed + kReadAhead / size) << k;
    EXPECT_GE(reader.fractionRead(), last);
    last = reader.fractionRead();
  }
  EXPECT_EQ(last, 1.0);
}

TEST(RinexObservationReader, FractionReadOfAGzipDayIsHalfWayAtNoon) {
  OMMGPS_REQUIRE_SHARED("static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_30S_MO.rnx.gz");
  RinexObservationReader reader(
      sharedFile("static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_30S_MO.rnx.gz"));
  ObservationEpoch e;
  double last = 0.0;
  while (reader.next(e)) {
    EXPECT_GE(reader.fractionRead(), last);
    last = reader.fractionRead();
    if (reader.epochsRead() == 1440) {  // 12:00 of 2880 epochs 30 s apart
      EXPECT_NEAR(last, 0.5, 0.05);
    }
  }
  EXPECT_EQ(reader.epochsRead(), 2880);
  EXPECT_EQ(last, 1.0);
}

}  // namespace ommgps::gnss
