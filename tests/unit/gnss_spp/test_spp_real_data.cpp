// The solver on real static stations read by OMMGPS's RINEX readers: GEONET 0759 (2005,
// GPS L1 C/A, 30 s) against the station coordinates and epoch by epoch against rnx2rtkp
// (RTKLIB 2.4.3 b34, Debian) run on the same files with the same models; ESBC 2020-177
// (24 h, a geodetic receiver with P(Y) tracking) against rnx2rtkp's median GPS position.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/gnss/spp_solver.hpp"
#include "test_support.hpp"

namespace ommgps::gnss {
namespace {

const char* kObs = "static/geonet-0759-3040-2005/07590920.05o";
const char* kNav = "static/geonet-0759-3040-2005/07590920.05n";

double horizontal(const Vec3& x, const Vec3& ref) {
  const Geodetic g = ecefToGeodetic(ref);
  const Vec3 enu = enuRotation(g.lat, g.lon) * (x - ref);
  return std::hypot(enu.x(), enu.y());
}

std::map<std::string, Vec3> solveFile(const SppOptions& options, Vec3* reference,
                                      const char* obs = kObs, const char* nav_file = kNav) {
  const NavigationStore nav(readRinexNavigation((test::sharedData() / nav_file).string()));
  RinexObservationReader reader((test::sharedData() / obs).string());
  if (reference) *reference = *reader.header().approx_position;
  const SppSolver solver(options);
  std::map<std::string, Vec3> out;
  ObservationEpoch epoch;
  SppAiding aid;
  const SppAiding* apriori = nullptr;
  while (reader.next(epoch)) {
    const SppSolution s = solver.solve(epoch, nav, apriori);
    if (!s.ok()) continue;
    out[epoch.time.iso(0)] = s.position;
    aid.apriori_ecef = s.position;
    apriori = &aid;
  }
  return out;
}

// rnx2rtkp's GPS solution of the files, by the whole second of its (clock-corrected) tag.
std::map<std::string, Vec3> rnx2rtkp(const char* obs, const char* nav, const char* name) {
  const auto dir = test::scratchDir(name);
  std::ofstream(dir / "spp.conf") << "pos1-posmode=single\npos1-frequency=l1\npos1-elmask=15\n"
                                     "pos1-ionoopt=brdc\npos1-tropopt=saas\npos1-navsys=1\n"
                                     "out-solformat=xyz\nout-timesys=gpst\nout-timeform=hms\n";
  const std::string cmd = "rnx2rtkp -k " + (dir / "spp.conf").string() + " -o " +
                          (dir / "spp.pos").string() + " " + (test::sharedData() / obs).string() +
                          " " + (test::sharedData() / nav).string() + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream pos(dir / "spp.pos");
  std::map<std::string, Vec3> out;
  for (std::string line; std::getline(pos, line);) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream in(line);
    std::string date, time;
    Vec3 x;
    in >> date >> time >> x.x() >> x.y() >> x.z();
    std::replace(date.begin(), date.end(), '/', '-');
    out[date + "T" + time.substr(0, 8)] = x;
  }
  return out;
}

bool haveRnx2rtkp() {
  return std::system("command -v rnx2rtkp > /dev/null 2>&1") == 0;
}

TEST(SppRealData, StaticStationWithinItsKnownAccuracy) {
  OMMGPS_REQUIRE_SHARED(kObs);
  SppOptions o;
  o.validate = true;
  Vec3 ref;
  const auto fixes = solveFile(o, &ref);
  std::vector<double> err;
  for (const auto& [t, x] : fixes) err.push_back(horizontal(x, ref));
  std::sort(err.begin(), err.end());
  ASSERT_GE(err.size(), 110u);  // 120 epochs; rnx2rtkp's own test rejects 5
  // rnx2rtkp gives a median of 0.380 m and a 95th percentile of 0.717 m on this file.
  EXPECT_LT(err[err.size() / 2], 0.42);
  EXPECT_LT(err[err.size() * 95 / 100], 0.80);
}

TEST(SppRealData, AgreesWithRnx2rtkpEpochByEpoch) {
  OMMGPS_REQUIRE_SHARED(kObs);
  if (!haveRnx2rtkp()) GTEST_SKIP() << "rnx2rtkp (Debian rtklib) not installed";
  const auto theirs = rnx2rtkp(kObs, kNav, "spp-rnx2rtkp");
  SppOptions o;
  o.validate = true;
  const auto ours = solveFile(o, nullptr);
  std::vector<double> diff;
  for (const auto& [t, x] : theirs) {
    const auto it = ours.find(t);
    if (it != ours.end()) diff.push_back((it->second - x).norm());
  }
  std::sort(diff.begin(), diff.end());
  ASSERT_GE(diff.size(), 110u);
  // Same models and weights (a^2 + b^2 / sin el, GLONASS 1.5x, sigma_I of the L1 delay).
  EXPECT_LT(diff[diff.size() / 2], 0.001);
  EXPECT_LT(diff.back(), 0.005);
}

// ESBC 2020-177, GPS, 24 h: with the C/A code, as rnx2rtkp takes it, the two agree (median
// horizontal error against rnx2rtkp's median position 0.728 m both); with the P(Y) code
// (C1W) the broadcast clock and TGD are meant for, ours falls to 0.532 m.
TEST(SppRealData, PrecisionCodeOnAGeodeticReceiver) {
  const char* obs = "static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_30S_MO.rnx.gz";
  const char* nav = "static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx";
  OMMGPS_REQUIRE_SHARED(obs);
  if (!haveRnx2rtkp()) GTEST_SKIP() << "rnx2rtkp (Debian rtklib) not installed";
  const auto theirs = rnx2rtkp(obs, nav, "spp-rnx2rtkp-esbc");
  ASSERT_GE(theirs.size(), 2800u);
  Vec3 ref;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c;
    for (const auto& [t, x] : theirs) c.push_back(x[k]);
    std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
    ref[k] = c[c.size() / 2];
  }
  const auto median = [&](const std::map<std::string, Vec3>& fixes) {
    std::vector<double> e;
    for (const auto& [t, x] : fixes) e.push_back(horizontal(x, ref));
    std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
    return e[e.size() / 2];
  };
  SppOptions o;
  o.precision_code_first = false;
  EXPECT_NEAR(median(solveFile(o, nullptr, obs, nav)), median(theirs), 0.005);
  o.precision_code_first = true;
  const auto p_code = solveFile(o, nullptr, obs, nav);
  EXPECT_GE(p_code.size(), theirs.size());
  EXPECT_LT(median(p_code), 0.8 * median(theirs));  // measured 0.532 / 0.728 = 0.73
}

}  // namespace
}  // namespace ommgps::gnss
