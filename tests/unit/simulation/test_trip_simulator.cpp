// A whole simulated trip: the files it writes, read back by the project's own readers, and
// the same seed giving the same bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/gnss/satellite_position.hpp"
#include "ommgps/gnss/spp_solver.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"
#include "ommgps/io/csv_table.hpp"
#include "ommgps/io/odometer_csv_reader.hpp"
#include "ommgps/io/route_source.hpp"
#include "ommgps/io/trip_csv_columns.hpp"
#include "ommgps/io/truth_csv_reader.hpp"
#include "ommgps/simulation/pseudorange_model.hpp"
#include "ommgps/simulation/trip_simulator.hpp"
#include "test_support.hpp"

namespace ommgps::sim {
namespace {

io::RouteLine shortRoute() {
  io::RouteLine route;
  route.vertices = {
      {528000.0, 181250.0}, {528500.0, 181200.0}, {528540.0, 181600.0}, {529000.0, 181650.0}};
  route.crs = geo::describeCrs("EPSG:27700").wkt;
  return route;
}

std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(TripSimulator, SameSeedSameBytes) {
  auto p = presetParameters("london-canyon");
  p.seed = 3;
  const auto a = test::scratchDir("sim-trip-a"), b = test::scratchDir("sim-trip-b");
  simulateTrip(p, shortRoute(), std::nullopt, a);
  simulateTrip(p, shortRoute(), std::nullopt, b);
  for (const auto* name :
       {TripFiles::kRoute, TripFiles::kDtm, TripFiles::kObservations, TripFiles::kNavigation,
        TripFiles::kOdometer, TripFiles::kBeacons, TripFiles::kTruth, TripFiles::kScenario}) {
    const std::string first = bytes(a / name);
    EXPECT_FALSE(first.empty()) << name;
    EXPECT_TRUE(first == bytes(b / name)) << name << " differs between two runs of seed 3";
  }
  p.seed = 4;
  simulateTrip(p, shortRoute(), std::nullopt, b);
  EXPECT_FALSE(bytes(a / TripFiles::kObservations) == bytes(b / TripFiles::kObservations));
}

// GPS C1C of every epoch and satellite, as read back from a trip's observation file.
std::map<std::pair<std::string, int>, double> gpsCodes(const std::filesystem::path& dir,
                                                       std::set<gnss::System>& systems) {
  gnss::RinexObservationReader obs((dir / TripFiles::kObservations).string());
  gnss::ObservationEpoch e;
  std::map<std::pair<std::string, int>, double> codes;
  while (obs.next(e)) {
    for (const auto& s : e.sats) {
      systems.insert(s.sat.system);
      if (s.sat.system != gnss::System::Gps) continue;
      for (const auto& sig : s.signals) {
        if (std::string(sig.code) == "C1C") codes[{e.time.iso(3), s.sat.prn}] = sig.value;
      }
    }
  }
  return codes;
}

TEST(TripSimulator, AddingSystemsLeavesTheGpsCodeOfASeedAsItWas) {
  auto p = presetParameters("open-sky");
  p.seed = 6;
  const auto all = test::scratchDir("sim-trip-gec"), gps = test::scratchDir("sim-trip-g");
  simulateTrip(p, shortRoute(), std::nullopt, all);
  setSystems(p, "G");
  EXPECT_EQ(systemsText(p), "G");
  simulateTrip(p, shortRoute(), std::nullopt, gps);
  std::set<gnss::System> in_all, in_gps;
  const auto a = gpsCodes(all, in_all), g = gpsCodes(gps, in_gps);
  EXPECT_EQ(in_all, (std::set<gnss::System>{gnss::System::Gps, gnss::System::Galileo,
                                            gnss::System::Beidou}));
  EXPECT_EQ(in_gps, std::set<gnss::System>{gnss::System::Gps});
  ASSERT_GT(g.size(), 1000u);
  EXPECT_TRUE(a == g) << "GPS C1C changed when Galileo and BeiDou were added";
}

TEST(TripSimulator, SystemsListIsCheckedAndNamed) {
  auto p = presetParameters("london-canyon");
  EXPECT_EQ(systemsText(p), "G,E,C");  // the default of every preset
  setSystems(p, "C,G");
  EXPECT_EQ(systemsText(p), "G,C");
  for (const char* bad : {"", "E,C", "G,G", "G,R", "G,,E", "G,E,"}) {
    EXPECT_THROW(setSystems(p, bad), InputError) << bad;
  }
}

TEST(TripSimulator, FilesReadBackThroughTheProjectReaders) {
  const auto dir = test::scratchDir("sim-trip-read");
  const auto p = presetParameters("suburban");
  const TripSummary s = simulateTrip(p, shortRoute(), std::nullopt, dir);
  ASSERT_GT(s.epochs, 100);

  io::TruthCsvReader truth((dir / TripFiles::kTruth).string());
  const geo::Terrain dtm((dir / TripFiles::kDtm).string());
  const geo::Route centre(shortRoute().vertices);
  io::TruthSample t;
  int rows = 0, straight = 0;
  while (truth.next(t)) {
    ++rows;
    ASSERT_TRUE(t.z);
    EXPECT_NEAR(*dtm.height(t.position), *t.z, 1e-3);
    const geo::Snap snap = centre.snap(t.position);
    if (snap.at.u > 0.05 && snap.at.u < 0.95) {  // away from corners: on the 5 m left offset
      EXPECT_NEAR(snap.cross_track, p.geometry.route_offset_m, 1e-3);
      ++straight;
    }
  }
  EXPECT_EQ(rows, s.epochs);
  EXPECT_GT(straight, rows / 2);

  io::OdometerCsvReader odometer((dir / TripFiles::kOdometer).string());
  EXPECT_EQ(odometer.unit(), io::OdometerCsvReader::Unit::Pulses);
  io::OdometerReading reading;
  double last = -1.0;
  int readings = 0;
  while (odometer.next(reading)) last = reading.value, ++readings;
  EXPECT_EQ(readings, s.epochs);  // no missing samples by default
  EXPECT_NEAR(last / p.odometer.pulses_per_metre, s.route_length_m, 0.05 * s.route_length_m);

  const auto beacons = io::readBeaconCsv((dir / TripFiles::kBeacons).string());
  EXPECT_EQ(beacons.size(), 13u);

  gnss::RinexObservationReader obs((dir / TripFiles::kObservations).string());
  gnss::ObservationEpoch e;
  int epochs = 0;
  while (obs.next(e)) ++epochs;
  EXPECT_EQ(epochs, s.epochs);

  const auto route = io::readRouteLine((dir / TripFiles::kRoute).string(), {});
  ASSERT_EQ(route.vertices.size(), shortRoute().vertices.size());
  EXPECT_NEAR((route.vertices.back() - shortRoute().vertices.back()).norm(), 0.0, 1e-6);
  EXPECT_EQ(route.accuracy_m, 0.0);  // the file states its line is exact: it is the path's
}

// A written trip read back epoch by epoch: the observations beside the true antenna.
struct WrittenTrip {
  explicit WrittenTrip(const std::filesystem::path& dir)
      : truth((dir / TripFiles::kTruth).string()),
        nav(gnss::readRinexNavigation((dir / TripFiles::kNavigation).string())),
        obs((dir / TripFiles::kObservations).string()) {
    for (int i = 0; i < 3; ++i) {
      col[i] = truth.require(io::trip_csv::kAntennaEcef[i], "antenna ECEF");
    }
  }
  // The next epoch and its true antenna (ECEF, m); false at the end.
  bool next(gnss::ObservationEpoch& e, Vec3& antenna) {
    if (!obs.next(e) || !truth.next()) return false;
    antenna = {truth.number(col[0]), truth.number(col[1]), truth.number(col[2])};
    return true;
  }

  io::CsvTable truth;
  const gnss::NavigationStore nav;
  gnss::RinexObservationReader obs;
  size_t col[3] = {0, 0, 0};
};

// Mean horizontal error of plain (unaided, unvalidated) SPP over the trip, from the files.
double meanSppError(const std::filesystem::path& dir) {
  WrittenTrip trip(dir);
  gnss::SppOptions plain;
  plain.validate = false;
  const gnss::SppSolver solver(plain);
  gnss::ObservationEpoch e;
  Vec3 antenna;
  double sum = 0.0;
  int solved = 0;
  while (trip.next(e, antenna)) {
    const auto fix = solver.solve(e, trip.nav);
    if (!fix.ok()) continue;
    const Geodetic g = ecefToGeodetic(antenna);
    const Vec3 enu = enuRotation(g.lat, g.lon) * (fix.position - antenna);
    sum += std::hypot(enu.x(), enu.y());
    ++solved;
  }
  return solved ? sum / solved : NAN;
}

// The written canyon trip against its truth file: from one epoch to the next, the phase of
// every satellite without LLI changes as its range does (the receiver clock removed by
// differencing against another satellite of the system), so no arc hides a slip.
TEST(TripSimulator, CanyonTripPhaseWithoutLossOfLockFollowsTheTruthRange) {
  const auto dir = test::scratchDir("sim-trip-tdcp");
  auto p = presetParameters("london-canyon");
  p.seed = 5;
  // The true ionosphere's residual is a first-order Gauss-Markov process: 3.8 cm steps a
  // second (0.8 m, 900 s), which the phase sees with each satellite's obliquity and which
  // this file-level check cannot remove (test_carrier_and_doppler removes it with the truth).
  p.atmosphere.iono_residual_sd_m = 0.0;
  simulateTrip(p, shortRoute(), std::nullopt, dir);
  WrittenTrip trip(dir);
  // Per satellite: the phase in metres minus the range and satellite clock, and its noise
  // variance from the C/N0 written beside it (2 mm at 45 dB-Hz, as the receiver model has it).
  struct Phase {
    double m, var;
  };
  std::map<gnss::SatId, Phase> last;
  gnss::ObservationEpoch e;
  Vec3 antenna;
  int differences = 0, slips = 0;
  double worst_m = 0.0, sum_sq = 0.0;
  int beyond = 0;
  while (trip.next(e, antenna)) {
    std::map<gnss::SatId, Phase> now;
    std::map<gnss::System, std::vector<Phase>> steps;  // epoch-to-epoch change, its variance
    for (const auto& s : e.sats) {
      const auto codes = observationCodes(s.sat.system);
      const gnss::Signal *code = nullptr, *phase = nullptr, *cn0 = nullptr;
      for (const auto& sig : s.signals) {
        if (codes[0] == sig.code) code = &sig;
        if (codes[1] == sig.code) phase = &sig;
        if (codes[3] == sig.code) cn0 = &sig;
      }
      if (!code || !phase) continue;
      const auto sat = gnss::satelliteAtTransmission(trip.nav, s.sat, e.time, code->value);
      ASSERT_TRUE(sat);
      const double lambda = kSpeedOfLight / carrierHz(s.sat.system);
      const double sigma =
          p.receiver.phase_sigma_45dbhz_m * std::pow(10.0, (45.0 - cn0->value) / 20.0);
      const Phase here{lambda * phase->value - gnss::sagnacRange(sat->position, antenna) +
                           kSpeedOfLight * sat->clock_s,
                       sigma * sigma};
      now[s.sat] = here;
      const auto before = last.find(s.sat);
      if (phase->lli & 1) {
        ++slips;
      } else {
        ASSERT_NE(before, last.end()) << s.sat.str() << " at " << e.time.iso() << ": no LLI";
        steps[s.sat.system].push_back({here.m - before->second.m, here.var + before->second.var});
      }
    }
    for (const auto& [system, d] : steps) {
      for (size_t i = 1; i < d.size(); ++i) {
        const double z = (d[i].m - d[0].m) / std::sqrt(d[i].var + d[0].var);
        worst_m = std::max(worst_m, std::fabs(d[i].m - d[0].m));
        beyond += std::fabs(z) > 5.5;
        sum_sq += z * z;
        ++differences;
      }
    }
    last = std::move(now);
  }
  EXPECT_GT(differences, 2000);
  EXPECT_GT(slips, 50);  // the canyon breaks arcs: blocked, reflected, reacquired
  // Normalised by the phase noise of its four phases, each double difference is a unit
  // normal (the differences sharing a reference are correlated, the spread is still 1).
  EXPECT_NEAR(std::sqrt(sum_sq / differences), 1.0, 0.15);
  // Beyond the noise, rarely: the true ionosphere is a scaled Klobuchar, whose ICD cosine is
  // cut at |x| = 1.57 with a step of 2 % of its amplitude where a pierce point crosses the
  // terminator (seed 5, just after 09:00 local: 5.2 and 5.5 cm in 2761 differences).
  EXPECT_LE(beyond, differences / 500);
  // No slip hides without LLI: one cycle would stand at 19 cm (B1I 19.2 cm).
  EXPECT_LT(worst_m, 0.10);
}

TEST(TripSimulator, PresetsSpanOpenSkyToThePapersLondonCanyon) {
  const auto open = test::scratchDir("sim-trip-open"), canyon = test::scratchDir("sim-trip-canyon");
  const TripSummary o =
      simulateTrip(presetParameters("open-sky"), shortRoute(), std::nullopt, open);
  // The paper's receiver was GPS only.
  auto gps_canyon = presetParameters("london-canyon");
  setSystems(gps_canyon, "G");
  const TripSummary c = simulateTrip(gps_canyon, shortRoute(), std::nullopt, canyon);
  EXPECT_EQ(o.share_epochs_4_above_15, 1.0);
  EXPECT_EQ(o.share_nlos_above_15, 0.0);
  EXPECT_LT(meanSppError(open), 3.0);  // clean: metres
  // Paper conditions: frequent epochs below four satellites, tens of metres of plain SPP.
  EXPECT_LT(c.share_epochs_4_above_15, 0.97);
  // The walls keep the sky open along the street: a third of an open sky's satellites are
  // within 30 deg of its axis, well over half of the canyon's line-of-sight ones.
  EXPECT_NEAR(o.share_los_along_street_above_15, 1.0 / 3.0, 0.12);
  EXPECT_GT(c.share_los_along_street_above_15, 0.5);
  EXPECT_GT(c.share_nlos_above_15, 0.1);
  const double canyon_error = meanSppError(canyon);
  EXPECT_GT(canyon_error, 10.0);
  EXPECT_LT(canyon_error, 150.0);
}

}  // namespace
}  // namespace ommgps::sim
