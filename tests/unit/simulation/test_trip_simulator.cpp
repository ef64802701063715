// A whole simulated trip: the files it writes, read back by the project's own readers, and
// the same seed giving the same bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/gnss/spp_solver.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"
#include "ommgps/io/csv_table.hpp"
#include "ommgps/io/odometer_csv_reader.hpp"
#include "ommgps/io/route_source.hpp"
#include "ommgps/io/trip_csv_columns.hpp"
#include "ommgps/io/truth_csv_reader.hpp"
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
}

// Mean horizontal error of plain (unaided, unvalidated) SPP over the trip, from the files.
double meanSppError(const std::filesystem::path& dir) {
  io::CsvTable truth((dir / TripFiles::kTruth).string());
  size_t col[3];
  for (int i = 0; i < 3; ++i) col[i] = truth.require(io::trip_csv::kAntennaEcef[i], "antenna ECEF");
  const gnss::NavigationStore nav(
      gnss::readRinexNavigation((dir / TripFiles::kNavigation).string()));
  gnss::RinexObservationReader obs((dir / TripFiles::kObservations).string());
  gnss::SppOptions plain;
  plain.validate = false;
  const gnss::SppSolver solver(plain);
  gnss::ObservationEpoch e;
  double sum = 0.0;
  int solved = 0;
  while (obs.next(e) && truth.next()) {
    const Vec3 antenna{truth.number(col[0]), truth.number(col[1]), truth.number(col[2])};
    const auto fix = solver.solve(e, nav);
    if (!fix.ok()) continue;
    const Geodetic g = ecefToGeodetic(antenna);
    const Vec3 enu = enuRotation(g.lat, g.lon) * (fix.position - antenna);
    sum += std::hypot(enu.x(), enu.y());
    ++solved;
  }
  return solved ? sum / solved : NAN;
}

TEST(TripSimulator, PresetsSpanOpenSkyToThePapersLondonCanyon) {
  const auto open = test::scratchDir("sim-trip-open"), canyon = test::scratchDir("sim-trip-canyon");
  const TripSummary o =
      simulateTrip(presetParameters("open-sky"), shortRoute(), std::nullopt, open);
  const TripSummary c =
      simulateTrip(presetParameters("london-canyon"), shortRoute(), std::nullopt, canyon);
  EXPECT_EQ(o.share_epochs_4_above_15, 1.0);
  EXPECT_EQ(o.share_nlos_above_15, 0.0);
  EXPECT_LT(meanSppError(open), 3.0);  // clean: metres
  // Paper conditions: frequent epochs below four satellites, tens of metres of plain SPP.
  EXPECT_LT(c.share_epochs_4_above_15, 0.97);
  EXPECT_GT(c.share_nlos_above_15, 0.1);
  const double canyon_error = meanSppError(canyon);
  EXPECT_GT(canyon_error, 10.0);
  EXPECT_LT(canyon_error, 150.0);
}

}  // namespace
}  // namespace ommgps::sim
