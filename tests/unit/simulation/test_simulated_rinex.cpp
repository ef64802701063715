// The simulated constellation and pseudoranges against independent readers and solvers:
// our RINEX readers, the gnss module's transmission-time code, RTKLIB's rnx2rtkp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/gnss/satellite_position.hpp"
#include "ommgps/gnss/spp_solver.hpp"
#include "ommgps/io/rinex_nav_writer.hpp"
#include "ommgps/io/rinex_obs_writer.hpp"
#include "ommgps/simulation/constellation.hpp"
#include "ommgps/simulation/pseudorange_model.hpp"
#include "ommgps/simulation/scenario.hpp"
#include "test_support.hpp"

namespace ommgps::sim {
namespace {

const Geodetic kLondon{51.5145 * kDegToRad, -0.1440 * kDegToRad, 75.0};
const GpsTime kStart = GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0});

gnss::NavigationData simulatedNav(bool galileo, double duration_s = 3600.0) {
  ConstellationOptions o;
  o.galileo = galileo ? 1.0 : 0.0;
  Rng rng(21);
  gnss::NavigationData nav;
  nav.kepler = generateEphemerides(o, kStart, duration_s, rng);
  nav.klobuchar = broadcastKlobuchar();
  nav.leap_seconds = 18;
  return nav;
}

std::string writtenNav(const gnss::NavigationData& nav, const std::string& name) {
  const auto path = (test::scratchDir(name) / "nav.rnx").string();
  io::writeRinexNav(path, nav, "test", kStart);
  return path;
}

TEST(SimulatedRinex, NavigationFileReadsBackAsWritten) {
  const auto nav = simulatedNav(true);
  const auto read = gnss::readRinexNavigation(writtenNav(nav, "sim-nav"));
  ASSERT_EQ(read.kepler.size(), nav.kepler.size());
  ASSERT_TRUE(read.klobuchar);
  EXPECT_EQ(read.klobuchar->alpha, io::asWritten(*nav.klobuchar).alpha);
  for (const auto& original : nav.kepler) {
    const auto expected = io::asWritten(original);
    const auto match = std::find_if(read.kepler.begin(), read.kepler.end(), [&](const auto& r) {
      return r.sat == original.sat && r.toe == original.toe;
    });
    ASSERT_NE(match, read.kepler.end()) << original.sat.str() << " " << original.toe.iso();
    EXPECT_EQ(match->m0, expected.m0);
    EXPECT_EQ(match->sqrt_a, expected.sqrt_a);
    EXPECT_EQ(match->omega0, expected.omega0);
    EXPECT_EQ(match->af0, expected.af0);
    EXPECT_EQ(match->iode, original.iode);
    EXPECT_EQ(match->toc, original.toc);
    EXPECT_EQ(match->health, 0);
    EXPECT_NE(match->m0, original.m0);  // rounding really happened, so the test has teeth
  }
}

int visibleAbove(const gnss::NavigationStore& store, const std::vector<gnss::SatId>& sats,
                 const GpsTime& t, double mask_deg) {
  const Vec3 rx = geodeticToEcef(kLondon);
  int n = 0;
  for (const auto& sat : sats) {
    const auto* eph = store.kepler(sat, t);
    if (!eph) continue;
    const auto tx = transmission(*eph, t, rx);
    if (tx && azimuthElevation(kLondon, tx->satellite - rx).elevation > mask_deg * kDegToRad) ++n;
  }
  return n;
}

TEST(SimulatedRinex, ConstellationLooksLikeGpsAndGalileo) {
  const auto nav = simulatedNav(true, 86400.0);
  const gnss::NavigationStore store(nav);
  std::vector<gnss::SatId> gps, gal;
  for (int prn = 1; prn <= 31; ++prn) gps.push_back({gnss::System::Gps, prn});
  for (int prn = 1; prn <= 24; ++prn) gal.push_back({gnss::System::Galileo, prn});
  double gps_sum = 0.0;
  for (int h = 0; h < 24; ++h) {
    const GpsTime t = kStart + 3600.0 * h;
    const int n_gps = visibleAbove(store, gps, t, 15.0), n_gal = visibleAbove(store, gal, t, 15.0);
    EXPECT_GE(n_gps, 5) << t.iso();
    EXPECT_LE(n_gps, 13) << t.iso();
    EXPECT_GE(n_gal, 3) << t.iso();
    gps_sum += n_gps;
  }
  EXPECT_GT(gps_sum / 24.0, 6.5);  // 31 satellites: 7-10 above 15 deg at mid-latitudes
  EXPECT_LT(gps_sum / 24.0, 11.0);
  for (const auto& r : nav.kepler) {
    const double a = r.sqrt_a * r.sqrt_a;
    EXPECT_NEAR(a, r.sat.system == gnss::System::Gps ? 26559.7e3 : 29599.8e3, 3e3);
  }
}

TEST(SimulatedRinex, PseudorangesAgreeWithTheNavigationFileAsRead) {
  const auto nav = simulatedNav(true);
  const gnss::NavigationStore as_read(gnss::readRinexNavigation(writtenNav(nav, "sim-nav2")));
  gnss::NavigationData rounded = nav;
  for (auto& r : rounded.kepler) r = io::asWritten(r);
  const gnss::NavigationStore simulated(rounded);
  const Vec3 rx = geodeticToEcef(kLondon);
  const double bias = 3.1e-4;
  int checked = 0;
  for (double dt = 0.0; dt < 3600.0; dt += 599.5) {
    const GpsTime tag = kStart + dt, t_rx = tag - bias;
    for (const auto& r : nav.kepler) {
      if (r.toe != nav.kepler.front().toe && dt == 0.0) continue;
      const auto* eph = simulated.kepler(r.sat, t_rx);
      ASSERT_NE(eph, nullptr);
      const auto tx = transmission(*eph, t_rx, rx);
      ASSERT_TRUE(tx);
      const double p = tx->range_m + kSpeedOfLight * (bias - tx->clock_s);
      // The solver's own path: transmission time from the time tag and the pseudorange.
      const auto sat = gnss::satelliteAtTransmission(as_read, r.sat, tag, p);
      ASSERT_TRUE(sat) << r.sat.str();
      const double model =
          gnss::sagnacRange(sat->position, rx) + kSpeedOfLight * (bias - sat->clock_s);
      EXPECT_NEAR(model, p, 2e-3) << r.sat.str() << " at " << tag.iso();
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

// A static open-sky receiver: the simulated files, written, then solved.
struct StaticTrip {
  std::string obs, nav;
  Vec3 truth;
  std::vector<gnss::ObservationEpoch> epochs;
};

StaticTrip staticOpenSky(const std::string& name, int epochs) {
  StaticTrip trip;
  const auto dir = test::scratchDir(name);
  const auto nav = simulatedNav(false);
  trip.nav = (dir / "nav.rnx").string();
  io::writeRinexNav(trip.nav, nav, "test", kStart);
  gnss::NavigationData rounded = nav;
  for (auto& r : rounded.kepler) r = io::asWritten(r);
  const gnss::NavigationStore store(rounded);
  std::vector<gnss::SatId> sats;
  for (int prn = 1; prn <= 31; ++prn) sats.push_back({gnss::System::Gps, prn});
  const ScenarioParameters p = presetParameters("open-sky");
  PseudorangeModel receiver(p.receiver, store, sats, Rng(5));
  TrueAtmosphere atmosphere(p.atmosphere, broadcastKlobuchar(), Rng(6));
  AntennaState antenna;
  antenna.geodetic = kLondon;
  antenna.ecef = trip.truth = geodeticToEcef(kLondon);
  antenna.orthometric_height_m = kLondon.h - 46.0;
  antenna.street.height_m = 4.0;
  for (int k = 0; k < epochs; ++k) {
    trip.epochs.push_back(
        receiver.observe(kStart + double(k), 2e-4, antenna, UrbanCanyon(), atmosphere).epoch);
    atmosphere.advance(1.0);
  }
  io::RinexObsHeader header;
  header.approx_position = trip.truth;
  header.obs_types[gnss::System::Gps] = {"C1C", "S1C"};
  trip.obs = (dir / "obs.rnx").string();
  io::writeRinexObs(trip.obs, header, trip.epochs);
  return trip;
}

double horizontalError(const Vec3& ecef, const Vec3& truth) {
  const Vec3 enu = enuRotation(kLondon.lat, kLondon.lon) * (ecef - truth);
  return std::hypot(enu.x(), enu.y());
}

TEST(SimulatedRinex, ObservationFileReadsBack) {
  const StaticTrip trip = staticOpenSky("sim-obs", 20);
  gnss::RinexObservationReader reader(trip.obs);
  EXPECT_EQ(reader.header().obs_types.at(gnss::System::Gps),
            (std::vector<std::string>{"C1C", "S1C"}));
  gnss::ObservationEpoch e;
  size_t k = 0;
  for (; reader.next(e); ++k) {
    ASSERT_LT(k, trip.epochs.size());
    const auto& w = trip.epochs[k];
    EXPECT_EQ(e.time, w.time);
    ASSERT_EQ(e.sats.size(), w.sats.size());
    for (size_t i = 0; i < e.sats.size(); ++i) {
      EXPECT_EQ(e.sats[i].sat, w.sats[i].sat);
      ASSERT_EQ(e.sats[i].signals.size(), 2u);
      EXPECT_NEAR(e.sats[i].signals[0].value, w.sats[i].signals[0].value, 5e-4);
      EXPECT_NEAR(e.sats[i].signals[1].value, w.sats[i].signals[1].value, 5e-4);
    }
  }
  EXPECT_EQ(k, trip.epochs.size());
}

TEST(SimulatedRinex, OpenSkyTripSolvesToTheTruth) {
  const StaticTrip trip = staticOpenSky("sim-spp", 300);
  const gnss::NavigationStore nav(gnss::readRinexNavigation(trip.nav));
  const gnss::SppSolver solver;
  double ours = 0.0;
  int solved = 0;
  for (const auto& e : trip.epochs) {
    const auto fix = solver.solve(e, nav);
    if (!fix.ok()) continue;
    ours += horizontalError(fix.position, trip.truth);
    ++solved;
  }
  ASSERT_GT(solved, 290);
  EXPECT_LT(ours / solved, 5.0);

  if (std::system("command -v rnx2rtkp > /dev/null 2>&1") != 0) GTEST_SKIP() << "no rnx2rtkp";
  const auto dir = std::filesystem::path(trip.obs).parent_path();
  std::ofstream(dir / "spp.conf") << "pos1-posmode=single\npos1-elmask=15\npos1-ionoopt=brdc\n"
                                     "pos1-tropopt=saas\npos1-navsys=1\nout-solformat=xyz\n";
  const std::string command = "rnx2rtkp -k " + (dir / "spp.conf").string() + " -o " +
                              (dir / "spp.pos").string() + " " + trip.obs + " " + trip.nav + " > " +
                              (dir / "rnx2rtkp.log").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream pos(dir / "spp.pos");
  std::string line;
  double rtklib = 0.0;
  int rows = 0;
  while (std::getline(pos, line)) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream in(line);
    std::string date, time;
    Vec3 x;
    in >> date >> time >> x.x() >> x.y() >> x.z();
    rtklib += horizontalError(x, trip.truth);
    ++rows;
  }
  ASSERT_GT(rows, 290) << "rnx2rtkp solved too few epochs";
  EXPECT_LT(rtklib / rows, 5.0);
}

}  // namespace
}  // namespace ommgps::sim
