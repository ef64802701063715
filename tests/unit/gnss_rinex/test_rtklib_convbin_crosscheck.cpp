// A peer's reading of the same files: RTKLIB's convbin (Debian rtklib) reads each RINEX 2
// file of ../shared/data and writes it as RINEX 3.04 with its own RINEX 2 -> 3 code mapping.
// Every observation RTKLIB writes must be in this reader's RINEX 2 reading, under the same
// RINEX 3 code, with the same value, epoch by epoch, and the totals must be equal. LLI/SSI are not
// compared: convbin re-derives them (it flags the first epoch of each arc, and writes no SSI). One
// known difference: for a GPS satellite without P2 in an epoch, convbin labels that epoch's
// L2/S2/D2 as L2X/S2X/D2X (following the C2 = L2C code); this reader keeps one mapping per file
// (L2W, rinex_observation_codes.hpp). Those are compared as L2W.

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "rinex_test_files.hpp"

namespace ommgps::gnss {
namespace {

using test::sharedFile;
using test::signal;

bool convbinInstalled() {
  return std::system("command -v convbin > /dev/null 2>&1") == 0;
}

// Our code for an RTKLIB code: GPS band-2 non-code X tracking is our W (see above).
std::string ourCode(const SatObservation& sat, const Signal& peer) {
  std::string code(peer.code, 3);
  if (sat.sat.system == System::Gps && code[0] != 'C' && code[1] == '2' && code[2] == 'X')
    code[2] = 'W';
  return code;
}

// Counts the RTKLIB observations matched and ours; fails the test on any mismatch.
void compareWithConvbin(const std::string& relative, long& matched, long& ours_total) {
  const std::string rinex2 = sharedFile(relative);
  const std::string stem = std::filesystem::path(relative).stem().string();
  const std::string rinex3 = (test::scratchDir("convbin-" + stem) / "converted.obs").string();
  const std::string command =
      "convbin -r rinex -v 3.04 -od -os -o '" + rinex3 + "' '" + rinex2 + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  RinexObservationReader ours(rinex2), peer(rinex3);
  EXPECT_FALSE(peer.header().approx_position.has_value());  // convbin writes 0, 0, 0
  ObservationEpoch a, b;
  matched = ours_total = 0;
  while (peer.next(b)) {
    ASSERT_TRUE(ours.next(a));
    ASSERT_EQ(a.time, b.time);
    for (const SatObservation& s : a.sats) ours_total += static_cast<long>(s.signals.size());
    for (const SatObservation& ps : b.sats) {
      const SatObservation* os = nullptr;
      for (const SatObservation& s : a.sats)
        if (s.sat == ps.sat) os = &s;
      ASSERT_NE(os, nullptr) << ps.sat.str() << " at " << b.time.iso();
      for (const Signal& p : ps.signals) {
        if (p.value == 0.0) continue;  // convbin writes 0.000 for some absent values
        const Signal* o = signal(*os, ourCode(ps, p).c_str());
        ASSERT_NE(o, nullptr) << ps.sat.str() << " " << p.code << " at " << b.time.iso();
        EXPECT_EQ(o->value, p.value) << ps.sat.str() << " " << p.code << " at " << b.time.iso();
        ++matched;
      }
    }
  }
  EXPECT_FALSE(ours.next(a));
}

class ConvbinCrossCheck : public ::testing::TestWithParam<const char*> {};

TEST_P(ConvbinCrossCheck, EveryObservationRtklibReadsIsReadAlike) {
  const char* relative = GetParam();
  OMMGPS_REQUIRE_SHARED(relative);
  if (!convbinInstalled()) GTEST_SKIP() << "RTKLIB convbin is not installed (Debian rtklib)";
  long matched = 0, ours = 0;
  compareWithConvbin(relative, matched, ours);
  EXPECT_EQ(matched, ours);
  EXPECT_GT(matched, 0);
  std::cout << relative << ": " << matched << " RTKLIB observations matched\n";
}

INSTANTIATE_TEST_SUITE_P(
    SharedRinex2, ConvbinCrossCheck,
    ::testing::Values("static/geonet-0759-3040-2005/07590920.05o",
                      "static/slac-2021-118/slac1180.21o",
                      "smartloc-berlin-potsdamer-platz/Berlin_Potsdamer_Platz.obs"));

}  // namespace
}  // namespace ommgps::gnss
