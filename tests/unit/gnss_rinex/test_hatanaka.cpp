// Compact RINEX expansion. Truth: (1) the plain RINEX files the real CRX files of
// ../shared/data/hatanaka-pairs expand to (georust/rinex test resources, made by the
// reference RNX2CRX/CRX2RNX tools), compared value for value; (2) a hand-made CRX 1.0 file
// whose values follow from its difference sequences by hand (worked out in the comments).

#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <sstream>

#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "rinex_test_files.hpp"

namespace ommgps::gnss {
namespace {

using test::rinexTestFile;
using test::sharedFile;
using test::signal;

// Every epoch, satellite and signal (code, value, LLI, SSI) of two files must be equal;
// `epochs` counts the epochs compared (gtest's ASSERT needs a void function).
void compareObservations(const std::string& compact_path, const std::string& plain_path,
                         double crx_version, long& epochs) {
  RinexObservationReader compact(compact_path), plain(plain_path);
  EXPECT_EQ(compact.header().compact_version, crx_version);
  EXPECT_EQ(plain.header().compact_version, 0.0);
  EXPECT_EQ(compact.header().obs_types, plain.header().obs_types);
  EXPECT_EQ(compact.header().marker_name, plain.header().marker_name);
  ObservationEpoch a, b;
  long signals = 0;
  epochs = 0;
  while (true) {
    const bool more = compact.next(a);
    EXPECT_EQ(more, plain.next(b)) << "epoch count differs after " << epochs;
    if (!more) break;
    ++epochs;
    ASSERT_EQ(a.time, b.time) << "epoch " << epochs;
    ASSERT_EQ(a.flag, b.flag);
    ASSERT_DOUBLE_EQ(a.receiver_clock_offset, b.receiver_clock_offset);
    ASSERT_EQ(a.sats.size(), b.sats.size()) << "epoch " << epochs;
    for (size_t i = 0; i < a.sats.size(); ++i) {
      const SatObservation &sa = a.sats[i], &sb = b.sats[i];
      ASSERT_EQ(sa.sat, sb.sat);
      ASSERT_EQ(sa.signals.size(), sb.signals.size()) << sa.sat.str() << " epoch " << epochs;
      for (size_t k = 0; k < sa.signals.size(); ++k) {
        const Signal &x = sa.signals[k], &y = sb.signals[k];
        ASSERT_STREQ(x.code, y.code);
        ASSERT_EQ(x.value, y.value) << sa.sat.str() << " " << x.code << " epoch " << epochs;
        ASSERT_EQ(x.lli, y.lli) << sa.sat.str() << " " << x.code << " epoch " << epochs;
        ASSERT_EQ(x.ssi, y.ssi) << sa.sat.str() << " " << x.code << " epoch " << epochs;
        ++signals;
      }
    }
  }
  EXPECT_GT(signals, 0);
  EXPECT_TRUE(compact.defects().empty()) << compact.defects().summary();
}

long expectSameObservations(const std::string& compact_path, const std::string& plain_path,
                            double crx_version) {
  long epochs = 0;
  compareObservations(compact_path, plain_path, crx_version, epochs);
  return epochs;
}

TEST(Hatanaka, Crx10Delft211EqualsPlainFile) {
  OMMGPS_REQUIRE_SHARED("hatanaka-pairs/delf0010.21d");
  const long epochs = expectSameObservations(sharedFile("hatanaka-pairs/delf0010.21d"),
                                             sharedFile("hatanaka-pairs/delf0010.21o"), 1.0);
  EXPECT_EQ(epochs, 105);  // awk count of the plain file's epoch lines
}

TEST(Hatanaka, Crx30Acor304EqualsPlainFile) {
  OMMGPS_REQUIRE_SHARED("hatanaka-pairs/ACOR00ESP_R_20213550000_01D_30S_MO.crx");
  const long epochs = expectSameObservations(
      sharedFile("hatanaka-pairs/ACOR00ESP_R_20213550000_01D_30S_MO.crx"),
      sharedFile("hatanaka-pairs/ACOR00ESP_R_20213550000_01D_30S_MO.rnx"), 3.0);
  EXPECT_EQ(epochs, 25);  // awk count of the plain file's '>' lines
}

TEST(Hatanaka, Crx30Vlns302WithClockEqualsPlainFile) {
  OMMGPS_REQUIRE_SHARED("hatanaka-pairs/VLNS0010.22D");
  EXPECT_EQ(expectSameObservations(sharedFile("hatanaka-pairs/VLNS0010.22D"),
                                   sharedFile("hatanaka-pairs/VLNS0010.22O"), 3.0),
            3);
}

TEST(Hatanaka, GzippedCompactFileIsReadInPlace) {
  OMMGPS_REQUIRE_SHARED("hatanaka-pairs/delf0010.21d");
  const std::string gz = (test::scratchDir("hatanaka-gz") / "delf0010.21d.gz").string();
  std::ifstream in(sharedFile("hatanaka-pairs/delf0010.21d"), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  gzFile out = gzopen(gz.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  const std::string bytes = text.str();
  ASSERT_EQ(gzwrite(out, bytes.data(), static_cast<unsigned>(bytes.size())),
            static_cast<int>(bytes.size()));
  gzclose(out);
  EXPECT_EQ(expectSameObservations(gz, sharedFile("hatanaka-pairs/delf0010.21o"), 1.0), 105);
}

// hand_crx10.21d, types C1 L1, 1 s epochs. Values by hand from its lines:
//  G05 C1 "3&20000000000", 1000, 1000, 0, 0 (order 3): 20000000.000, 20000001.000,
//     20000003.000, 20000006.000, 20000010.000
//  G05 L1 "3&1500", 1000, 1000, (absent), "3&5000": 1.500, 2.500, 4.500, -, 5.000
//  G07 from epoch 3, "3&21000000000", -1000, -1000: 21000000.000, 20999999.000, 20999997.000
//  clock "2&123", 2, 0, 0, 0 (order 2): 123, 125, 127, 129, 131 ns
//  G05 flags "&717", "  &", -, "   &", "   7": SSI 7 throughout on C1; L1 LLI 1 then 0
// hand_crx10_event.21d holds the same values with a flag-4 event (new APPROX POSITION
// XYZ 1, 2, 3) after epoch 2, so that epoch 3 restarts every arc: G05 C1 "3&20000003000",
// 3000, 1000; L1 "3&4500", -, "3&5000"; clock "2&127", 2, 0. Same values by hand.
void expectHandMadeSequences(RinexObservationReader& r) {
  const double c1[] = {20000000.0, 20000001.0, 20000003.0, 20000006.0, 20000010.0};
  const double l1[] = {1.5, 2.5, 4.5, 0.0, 5.0};
  const double c1_g07[] = {0, 0, 21000000.0, 20999999.0, 20999997.0};
  const int l1_lli[] = {1, 0, 0, 0, 0};
  ObservationEpoch e;
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(r.next(e)) << "epoch " << k;
    EXPECT_EQ(e.time, GpsTime::fromCalendar({2016, 6, 6, 11, 10, double(k)}));
    EXPECT_DOUBLE_EQ(e.receiver_clock_offset, (123 + 2 * k) * 1e-9);
    ASSERT_EQ(e.sats.size(), k < 2 ? 1u : 2u);
    const SatObservation& g05 = e.sats[k == 4 ? 1 : 0];
    ASSERT_EQ(g05.sat.str(), "G05");
    EXPECT_DOUBLE_EQ(signal(g05, "C1C")->value, c1[k]) << "epoch " << k;
    EXPECT_EQ(signal(g05, "C1C")->ssi, 7);
    if (k == 3) {
      EXPECT_EQ(signal(g05, "L1C"), nullptr);
    } else {
      EXPECT_DOUBLE_EQ(signal(g05, "L1C")->value, l1[k]) << "epoch " << k;
      EXPECT_EQ(signal(g05, "L1C")->lli, l1_lli[k]) << "epoch " << k;
      EXPECT_EQ(signal(g05, "L1C")->ssi, 7) << "epoch " << k;
    }
    if (k >= 2) {
      const SatObservation& g07 = e.sats[k == 4 ? 0 : 1];
      ASSERT_EQ(g07.sat.str(), "G07");
      EXPECT_DOUBLE_EQ(signal(g07, "C1C")->value, c1_g07[k]) << "epoch " << k;
      EXPECT_EQ(signal(g07, "C1C")->ssi, 7);
    }
  }
  EXPECT_FALSE(r.next(e));
}

TEST(Hatanaka, HandMadeCrx10DecodesDifferenceSequences) {
  RinexObservationReader r(rinexTestFile("hand_crx10.21d"));
  expectHandMadeSequences(r);
  EXPECT_EQ(r.eventRecords(), 0);
}

TEST(Hatanaka, HandMadeCrx10EventRestartsTheArcs) {
  RinexObservationReader r(rinexTestFile("hand_crx10_event.21d"));
  expectHandMadeSequences(r);
  EXPECT_EQ(r.eventRecords(), 1);
  ASSERT_TRUE(r.header().approx_position.has_value());
  EXPECT_DOUBLE_EQ((*r.header().approx_position)[1], 2.0);
}

}  // namespace
}  // namespace ommgps::gnss
