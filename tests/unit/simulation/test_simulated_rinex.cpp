// The simulated constellation and pseudoranges against independent readers and solvers:
// our RINEX readers, the gnss module's transmission-time code, RTKLIB's rnx2rtkp.
#include <gtest/gtest.h>

#include <algorithm>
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

gnss::NavigationData simulatedNav(bool galileo, bool beidou, double duration_s = 3600.0) {
  ConstellationOptions o;
  o.galileo = galileo ? 1.0 : 0.0;
  o.beidou = beidou ? 1.0 : 0.0;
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
  const auto nav = simulatedNav(true, true);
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
    EXPECT_EQ(match->toc, original.toc);  // BeiDou: written in BDT, read back to GPST
    EXPECT_EQ(match->week, original.week);
    EXPECT_EQ(match->tgd[0], expected.tgd[0]);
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

TEST(SimulatedRinex, ConstellationLooksLikeGpsGalileoAndBeidou) {
  const auto nav = simulatedNav(true, true, 86400.0);
  const gnss::NavigationStore store(nav);
  std::vector<gnss::SatId> gps, gal, bds;
  for (int prn = 1; prn <= 31; ++prn) gps.push_back({gnss::System::Gps, prn});
  for (int prn = 1; prn <= 24; ++prn) gal.push_back({gnss::System::Galileo, prn});
  for (const auto& r : nav.kepler) {
    if (r.sat.system == gnss::System::Beidou &&
        std::find(bds.begin(), bds.end(), r.sat) == bds.end())
      bds.push_back(r.sat);
  }
  ASSERT_EQ(bds.size(), 24u);
  EXPECT_EQ(bds.front().prn, 19);  // BeiDou-3 MEO numbering: C19-C30, C32-C37, C41-C46
  EXPECT_EQ(bds.back().prn, 46);
  double gps_sum = 0.0;
  for (int h = 0; h < 24; ++h) {
    const GpsTime t = kStart + 3600.0 * h;
    const int n_gps = visibleAbove(store, gps, t, 15.0), n_gal = visibleAbove(store, gal, t, 15.0);
    EXPECT_GE(n_gps, 5) << t.iso();
    EXPECT_LE(n_gps, 13) << t.iso();
    EXPECT_GE(n_gal, 3) << t.iso();
    EXPECT_GE(visibleAbove(store, bds, t, 15.0), 3) << t.iso();
    gps_sum += n_gps;
  }
  EXPECT_GT(gps_sum / 24.0, 6.5);  // 31 satellites: 7-10 above 15 deg at mid-latitudes
  EXPECT_LT(gps_sum / 24.0, 11.0);
  for (const auto& r : nav.kepler) {
    const double a = r.sqrt_a * r.sqrt_a;
    const double design = r.sat.system == gnss::System::Gps       ? 26559.7e3
                          : r.sat.system == gnss::System::Galileo ? 29599.8e3
                                                                  : 27906.1e3;
    EXPECT_NEAR(a, design, 3e3);
  }
  // BeiDou reference times fall on whole BDT hours, 14 s past the GPST hour.
  for (const auto& r : nav.kepler) {
    if (r.sat.system == gnss::System::Beidou) {
      EXPECT_EQ(std::fmod(r.toe.tow(), 3600.0), 14.0);
    }
  }
}

TEST(SimulatedRinex, PseudorangesAgreeWithTheNavigationFileAsRead) {
  const auto nav = simulatedNav(true, true);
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

StaticTrip staticOpenSky(const std::string& name, int epochs, bool multi_gnss = false) {
  StaticTrip trip;
  const auto dir = test::scratchDir(name);
  const auto nav = simulatedNav(multi_gnss, multi_gnss);
  trip.nav = (dir / "nav.rnx").string();
  io::writeRinexNav(trip.nav, nav, "test", kStart);
  gnss::NavigationData rounded = nav;
  for (auto& r : rounded.kepler) r = io::asWritten(r);
  const gnss::NavigationStore store(rounded);
  std::vector<gnss::SatId> sats;
  for (const auto& r : nav.kepler) {
    if (std::find(sats.begin(), sats.end(), r.sat) == sats.end()) sats.push_back(r.sat);
  }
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
        receiver.observe(kStart + double(k), {2e-4, 0.0}, antenna, UrbanCanyon(), atmosphere)
            .epoch);
    atmosphere.advance(1.0);
  }
  io::RinexObsHeader header;
  header.approx_position = trip.truth;
  for (const auto system : {gnss::System::Gps, gnss::System::Galileo, gnss::System::Beidou}) {
    header.obs_types[system] = observationCodes(system);
  }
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
            (std::vector<std::string>{"C1C", "L1C", "D1C", "S1C"}));
  gnss::ObservationEpoch e;
  size_t k = 0;
  for (; reader.next(e); ++k) {
    ASSERT_LT(k, trip.epochs.size());
    const auto& w = trip.epochs[k];
    EXPECT_EQ(e.time, w.time);
    ASSERT_EQ(e.sats.size(), w.sats.size());
    for (size_t i = 0; i < e.sats.size(); ++i) {
      EXPECT_EQ(e.sats[i].sat, w.sats[i].sat);
      ASSERT_EQ(e.sats[i].signals.size(), w.sats[i].signals.size());
      for (size_t j = 0; j < w.sats[i].signals.size(); ++j) {
        EXPECT_STREQ(e.sats[i].signals[j].code, w.sats[i].signals[j].code);
        EXPECT_NEAR(e.sats[i].signals[j].value, w.sats[i].signals[j].value, 5e-4);
        EXPECT_EQ(e.sats[i].signals[j].lli, w.sats[i].signals[j].lli);
      }
    }
  }
  EXPECT_EQ(k, trip.epochs.size());
}

// rnx2rtkp single point on the trip's files, options explicit; the mean horizontal error
// against the truth over its solutions, and their count. navsys (1 GPS, 8 Galileo, 32 BeiDou)
// is what selects the systems: RTKLIB 2.4.3's -sys only adds to it, so "-sys G" is not GPS
// only; it is passed for the G+E+C run, as the command to reproduce it says.
std::pair<double, int> rnx2rtkpError(const StaticTrip& trip, int navsys) {
  const auto dir = std::filesystem::path(trip.obs).parent_path();
  const auto conf = dir / ("spp-" + std::to_string(navsys) + ".conf");
  const auto out = dir / ("spp-" + std::to_string(navsys) + ".pos");
  std::ofstream(conf) << "pos1-posmode=single\npos1-elmask=15\npos1-ionoopt=brdc\n"
                         "pos1-tropopt=saas\npos1-navsys="
                      << navsys << "\nout-solformat=xyz\n";
  const std::string sys = navsys == 1 + 8 + 32 ? " -sys G,E,C" : "";
  const std::string command = "rnx2rtkp -k " + conf.string() + " -p 0 -f 1 -m 15" + sys + " -o " +
                              out.string() + " " + trip.obs + " " + trip.nav + " > " +
                              (dir / "rnx2rtkp.log").string() + " 2>&1";
  if (std::system(command.c_str()) != 0) return {NAN, 0};
  std::ifstream pos(out);
  std::string line;
  double sum = 0.0;
  int rows = 0;
  while (std::getline(pos, line)) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream in(line);
    std::string date, time;
    Vec3 x;
    in >> date >> time >> x.x() >> x.y() >> x.z();
    sum += horizontalError(x, trip.truth);
    ++rows;
  }
  return {rows ? sum / rows : NAN, rows};
}

double oursError(const StaticTrip& trip, std::vector<gnss::System> systems, int& solved) {
  const gnss::NavigationStore nav(gnss::readRinexNavigation(trip.nav));
  gnss::SppOptions options;
  options.systems = std::move(systems);
  const gnss::SppSolver solver(options);
  double sum = 0.0;
  solved = 0;
  gnss::RinexObservationReader reader(trip.obs);
  gnss::ObservationEpoch e;
  while (reader.next(e)) {
    const auto fix = solver.solve(e, nav);
    if (!fix.ok()) continue;
    sum += horizontalError(fix.position, trip.truth);
    ++solved;
  }
  return sum / solved;
}

TEST(SimulatedRinex, OpenSkyTripSolvesToTheTruth) {
  const StaticTrip trip = staticOpenSky("sim-spp", 300, true);
  using gnss::System;
  // Each system alone, then all three: our SPP and rnx2rtkp (navsys bits 1 G, 8 E, 32 C).
  const std::vector<std::pair<std::vector<System>, int>> runs{
      {{System::Gps}, 1},
      {{System::Galileo}, 8},
      {{System::Beidou}, 32},
      {{System::Gps, System::Galileo, System::Beidou}, 1 + 8 + 32}};
  std::vector<double> ours;
  for (const auto& [systems, navsys] : runs) {
    int solved = 0;
    ours.push_back(oursError(trip, systems, solved));
    ASSERT_GT(solved, 290) << navsys;
    // Open sky: 0.5 m code noise at 45 dB-Hz, 0.5 m multipath at the horizon, the ionosphere
    // 1.3 +- 0.2 times the broadcast one plus a 0.8 m residual: metre-level horizontally.
    // A BeiDou record misread by its 14 s of BDT would be kilometres off.
    EXPECT_LT(ours.back(), 2.5) << navsys;
  }
  EXPECT_LT(ours[3], 1.0);
  EXPECT_LT(ours[3], ours[0]);  // 20 satellites instead of 8

  if (std::system("command -v rnx2rtkp > /dev/null 2>&1") != 0) GTEST_SKIP() << "no rnx2rtkp";
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto [rtklib, rows] = rnx2rtkpError(trip, runs[i].second);
    ASSERT_GT(rows, 290) << "rnx2rtkp navsys=" << runs[i].second << " solved too few epochs";
    std::printf("open sky, navsys %2d: mean horizontal error ours %.3f m, rnx2rtkp %.3f m\n",
                runs[i].second, ours[i], rtklib);
    // The same files, the same broadcast models: the two solvers agree on what the simulated
    // errors give, to centimetres (measured, ours / rnx2rtkp: G 0.847 / 0.850 m, E 0.853 /
    // 0.851 m, C 0.860 / 0.861 m, G+E+C 0.502 / 0.501 m).
    EXPECT_NEAR(rtklib, ours[i], 0.05) << runs[i].second;
  }
}

}  // namespace
}  // namespace ommgps::sim
