// The solver on a real static station (GEONET 0759, 2005, GPS L1, 30 s) read by OMMGPS's
// RINEX readers: against the station coordinates, and epoch by epoch against rnx2rtkp
// (RTKLIB 2.4.3 b34, Debian) run on the same files with the same models.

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

std::map<std::string, Vec3> solveFile(const SppOptions& options, Vec3* reference) {
  const NavigationStore nav(readRinexNavigation((test::sharedData() / kNav).string()));
  RinexObservationReader reader((test::sharedData() / kObs).string());
  *reference = *reader.header().approx_position;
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
  if (std::system("command -v rnx2rtkp > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "rnx2rtkp (Debian rtklib) not installed";
  }
  const auto dir = test::scratchDir("spp-rnx2rtkp");
  std::ofstream(dir / "spp.conf") << "pos1-posmode=single\npos1-frequency=l1\npos1-elmask=15\n"
                                     "pos1-ionoopt=brdc\npos1-tropopt=saas\npos1-navsys=1\n"
                                     "out-solformat=xyz\nout-timesys=gpst\nout-timeform=hms\n";
  const std::string cmd = "rnx2rtkp -k " + (dir / "spp.conf").string() + " -o " +
                          (dir / "spp.pos").string() + " " + (test::sharedData() / kObs).string() +
                          " " + (test::sharedData() / kNav).string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  SppOptions o;
  o.validate = true;
  Vec3 ref;
  const auto ours = solveFile(o, &ref);
  std::ifstream pos(dir / "spp.pos");
  std::vector<double> diff;
  for (std::string line; std::getline(pos, line);) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream in(line);
    std::string date, time;
    Vec3 x;
    in >> date >> time >> x.x() >> x.y() >> x.z();
    std::replace(date.begin(), date.end(), '/', '-');
    const auto it = ours.find(date + "T" + time.substr(0, 8));  // rnx2rtkp: clock-corrected tag
    if (it != ours.end()) diff.push_back((it->second - x).norm());
  }
  std::sort(diff.begin(), diff.end());
  ASSERT_GE(diff.size(), 110u);
  // Same models; the weights differ slightly (RTKLIB b^2/sin el, OMMGPS (b/sin el)^2).
  EXPECT_LT(diff[diff.size() / 2], 0.02);
  EXPECT_LT(diff.back(), 0.05);
}

}  // namespace
}  // namespace ommgps::gnss
