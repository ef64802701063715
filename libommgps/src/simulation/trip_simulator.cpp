#include "ommgps/simulation/trip_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/frames.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/io/atomic_output.hpp"
#include "ommgps/io/beacon_csv_writer.hpp"
#include "ommgps/io/dtm_geotiff_writer.hpp"
#include "ommgps/io/odometer_csv_writer.hpp"
#include "ommgps/io/rinex_nav_writer.hpp"
#include "ommgps/io/rinex_obs_writer.hpp"
#include "ommgps/io/truth_csv_writer.hpp"
#include "ommgps/io/vector_writer.hpp"
#include "ommgps/simulation/published_route.hpp"

namespace ommgps::sim {
namespace {

constexpr const char* kProgram = "ommgps simulate";

io::HeightGrid heightGrid(const TripGeometry& g, const io::RouteLine& route,
                          const std::optional<std::string>& dtm, Rng rng) {
  Vec2 lo = route.vertices.front(), hi = lo;
  for (const Vec2& v : route.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  lo -= Vec2::Constant(g.dtm_margin_m), hi += Vec2::Constant(g.dtm_margin_m);
  io::HeightGrid grid;
  grid.cell_m = g.dtm_cell_m;
  grid.columns = static_cast<int>(std::ceil((hi.x() - lo.x()) / g.dtm_cell_m)) + 1;
  grid.rows = static_cast<int>(std::ceil((hi.y() - lo.y()) / g.dtm_cell_m)) + 1;
  grid.first_node = {lo.x(), hi.y()};
  grid.crs_wkt = route.crs;
  std::optional<geo::Terrain> source;
  if (dtm) source.emplace(*dtm, route.crs);
  const double p1 = rng.uniform(0.0, 2.0 * kPi), p2 = rng.uniform(0.0, 2.0 * kPi);
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.columns; ++c) {
      const Vec2 node{lo.x() + c * g.dtm_cell_m, hi.y() - r * g.dtm_cell_m};
      double h = g.synthetic_base_m + g.synthetic_relief_m * std::sin(node.x() / 650.0 + p1) *
                                          std::cos(node.y() / 830.0 + p2);
      if (source) h = source->height(node).value_or(std::nan(""));
      grid.heights.push_back(static_cast<float>(h));
    }
  }
  return grid;
}

void writeRoute(const std::filesystem::path& path, const io::RouteLine& route) {
  io::VectorWriter writer(path.string(), route.crs);
  const int layer = writer.addLayer(
      "route", io::GeometryType::kLineString,
      {{"name", io::FieldType::kString}, {io::kRouteAccuracyField, io::FieldType::kReal}});
  std::vector<Vec3> points;
  for (const Vec2& v : route.vertices) points.emplace_back(v.x(), v.y(), 0.0);
  writer.addLine(layer, points,
                 {std::string("simulated bus route"),
                  route.accuracy_m ? io::FieldValue(*route.accuracy_m) : io::FieldValue()});
  writer.commit();
}

// Chainages of the vertices where the line turns by more than angle_deg.
std::vector<double> turnChainages(const geo::Route& route, double angle_deg, bool three_d) {
  std::vector<double> out;
  const auto& v = route.vertices();
  for (size_t k = 1; k + 1 < v.size(); ++k) {
    const Vec2 in = v[k] - v[k - 1], next = v[k + 1] - v[k];
    if (in.norm() < 1e-6 || next.norm() < 1e-6) continue;
    const double turn = wrapAngle(std::atan2(next.x(), next.y()) - std::atan2(in.x(), in.y()));
    if (std::fabs(turn) > angle_deg * kDegToRad) {
      out.push_back(three_d ? route.chainage3d(k) : route.chainage2d(k));
    }
  }
  return out;
}

// Everything that is fixed once the route, the DTM and the seed are known.
struct World {
  geo::Terrain terrain;
  geo::Route bus_line;  // the offset line the antenna follows, with DTM heights
  geo::Route centre;    // the centre-line the buildings stand along
  geo::Frames frames;
  std::vector<Halt> halts;
  Trajectory trajectory;
  UrbanCanyon canyon;
};

World buildWorld(const ScenarioParameters& p, const io::RouteLine& route,
                 const std::filesystem::path& dtm_path, Rng& rng) {
  geo::Terrain terrain(dtm_path.string());
  geo::Route bus_line =
      geo::Route::withTerrain(geo::offsetLeft(route.vertices, p.geometry.route_offset_m), terrain);
  geo::Route centre(route.vertices);
  Rng halt_rng = rng.fork("halts"), motion_rng = rng.fork("motion"),
      canyon_rng = rng.fork("canyon");
  auto halts = planHalts(p.vehicle, bus_line.length3d(),
                         turnChainages(bus_line, p.vehicle.turn_angle_deg, true), halt_rng);
  Trajectory trajectory = simulateMotion(p.vehicle, halts, motion_rng);
  const std::vector<double> turns = turnChainages(centre, p.vehicle.turn_angle_deg, false);
  std::vector<double> junctions;
  for (const Halt& h : halts) {
    if (h.kind == HaltKind::TrafficLight || h.kind == HaltKind::Turn) {
      junctions.push_back(centre.snap(bus_line.atChainage3d(h.chainage_m).point).at.s2);
    }
  }
  UrbanCanyon canyon =
      UrbanCanyon::generate(p.canyon, centre.length2d(), turns, junctions, canyon_rng);
  return {std::move(terrain), std::move(bus_line),   std::move(centre), geo::Frames(route.crs),
          std::move(halts),   std::move(trajectory), std::move(canyon)};
}

gnss::NavigationData navigationData(const ScenarioParameters& p, double duration_s, Rng rng) {
  gnss::NavigationData nav;
  nav.kepler = generateEphemerides(p.constellation, p.start, duration_s, rng);
  nav.klobuchar = broadcastKlobuchar();
  nav.leap_seconds = leapSecondsAtUtc(p.start.wholeSeconds() - 18);
  return nav;
}

// The navigation data exactly as a reader of the written file gets it.
gnss::NavigationStore storeAsWritten(const gnss::NavigationData& nav) {
  gnss::NavigationData written = nav;
  for (auto& r : written.kepler) r = io::asWritten(r);
  written.klobuchar = io::asWritten(*nav.klobuchar);
  return gnss::NavigationStore(written);
}

std::vector<gnss::SatId> satellitesOf(const gnss::NavigationData& nav) {
  std::vector<gnss::SatId> sats;
  for (const auto& r : nav.kepler) {
    if (std::find(sats.begin(), sats.end(), r.sat) == sats.end()) sats.push_back(r.sat);
  }
  return sats;
}

struct EpochOutputs {
  std::vector<gnss::ObservationEpoch> observations;
  std::vector<io::TruthRow> truth;
  int epochs_4_above_15 = 0, tracked_above_15 = 0, nlos_above_15 = 0;
  int los_above_15 = 0, los_along_street_above_15 = 0;
  std::map<gnss::System, int> tracked_above_15_by_system;
};

void countSky(const ReceivedEpoch& received, double street_azimuth, EpochOutputs& out) {
  int tracked = 0;
  for (const auto& look : received.looks) {
    if (!look.tracked || look.azel.elevation < 15.0 * kDegToRad) continue;
    ++tracked;
    ++out.tracked_above_15_by_system[look.sat.system];
    if (look.path == PathKind::Reflected) ++out.nlos_above_15;
    if (look.path != PathKind::LineOfSight) continue;
    ++out.los_above_15;
    const double off_axis = std::fabs(std::sin(look.azel.azimuth - street_azimuth));
    if (off_axis < std::sin(30.0 * kDegToRad)) ++out.los_along_street_above_15;
  }
  out.tracked_above_15 += tracked;
  if (tracked >= 4) ++out.epochs_4_above_15;
}

// The antenna at a time of the trip (s since the start), placed at GPST time, not at the
// receiver's time tag: < 1 cm apart at bus speeds.
struct AntennaAt {
  Vec2 en;
  double ground_m;
  Vec3 ecef;
};
AntennaAt antennaAt(const ScenarioParameters& p, const World& w, double time_s) {
  const Vec2 en = w.bus_line.atChainage3d(w.trajectory.at(time_s).chainage_m).point;
  const double ground = w.terrain.height(en).value_or(p.geometry.synthetic_base_m);
  const double h = w.frames.ellipsoidalHeight(en, ground + p.geometry.antenna_height_m);
  return {en, ground, w.frames.toEcef(en, h)};
}

EpochOutputs runEpochs(const ScenarioParameters& p, const World& w,
                       const gnss::NavigationStore& nav, std::vector<gnss::SatId> sats,
                       const std::vector<OdometerSample>& odometer, Rng& rng) {
  const int epochs = static_cast<int>(odometer.size());
  Rng clock_rng = rng.fork("clock");
  const auto clock = simulateReceiverClock(p.clock, epochs, clock_rng);
  TrueAtmosphere atmosphere(p.atmosphere, broadcastKlobuchar(), rng.fork("atmosphere"));
  PseudorangeModel receiver(p.receiver, nav, std::move(sats), rng.fork("receiver"));
  EpochOutputs out;
  double centre_s = 0.0;
  for (int k = 0; k < epochs; ++k) {
    const MotionSample m = w.trajectory.at(k);
    const AntennaAt at = antennaAt(p, w, k);
    const geo::Snap street = w.centre.snap(at.en, {centre_s - 50.0, centre_s + 200.0}, centre_s);
    centre_s = street.at.s2;
    AntennaState antenna;
    antenna.orthometric_height_m = at.ground_m + p.geometry.antenna_height_m;
    antenna.ecef = at.ecef;
    constexpr double h = 0.05;  // s, half the central difference of the velocity
    antenna.velocity = (antennaAt(p, w, k + h).ecef - antennaAt(p, w, k - h).ecef) / (2.0 * h);
    antenna.geodetic = ecefToGeodetic(antenna.ecef);
    antenna.street = {street.at.s2, street.cross_track, p.geometry.antenna_height_m,
                      street.bearing};
    const GpsTime t = p.start + static_cast<double>(k);
    const ReceivedEpoch received = receiver.observe(t, clock[k], antenna, w.canyon, atmosphere);
    atmosphere.advance(1.0);
    countSky(received, street.bearing, out);
    out.observations.push_back(received.epoch);
    out.truth.push_back({t,
                         {at.en.x(), at.en.y(), at.ground_m},
                         m.chainage_m,
                         m.speed_mps,
                         odometer[k].true_scale,
                         antenna.ecef});
  }
  return out;
}

void writeCsvFiles(const ScenarioParameters& p, const World& w,
                   const std::vector<OdometerSample>& odometer,
                   const std::vector<BeaconPass>& beacons, const EpochOutputs& epochs,
                   const std::filesystem::path& out) {
  std::vector<io::OdometerCountRow> odo_rows;
  for (const auto& s : odometer) {
    if (s.logged) odo_rows.push_back({p.start + s.time_s, s.count});
  }
  io::writeOdometerCsv((out / TripFiles::kOdometer).string(), odo_rows);
  std::vector<io::BeaconRow> beacon_rows;
  for (const auto& b : beacons) {
    char id[16];
    std::snprintf(id, sizeof id, "B%02d", b.id);
    beacon_rows.push_back(
        {id, p.start + b.detected_s, w.bus_line.atChainage3d(b.chainage_m).point});
  }
  io::writeBeaconCsv((out / TripFiles::kBeacons).string(), beacon_rows);
  io::writeTruthCsv((out / TripFiles::kTruth).string(), epochs.truth);
}

TripSummary summarise(const ScenarioParameters& p, const World& w,
                      const std::vector<OdometerSample>& odometer, const EpochOutputs& e) {
  TripSummary s;
  s.epochs = static_cast<int>(odometer.size());
  s.route_length_m = w.bus_line.length3d();
  s.duration_s = w.trajectory.duration();
  for (const Halt& h : w.halts) {
    s.bus_stops += h.kind == HaltKind::BusStop;
    s.red_lights += h.kind == HaltKind::TrafficLight;
  }
  s.share_epochs_4_above_15 = static_cast<double>(e.epochs_4_above_15) / s.epochs;
  s.mean_tracked_above_15 = static_cast<double>(e.tracked_above_15) / s.epochs;
  for (const gnss::System system : simulatedSystems(p)) {
    const auto n = e.tracked_above_15_by_system.find(system);
    s.mean_tracked_above_15_by_system[system] =
        n == e.tracked_above_15_by_system.end() ? 0.0 : double(n->second) / s.epochs;
  }
  s.share_nlos_above_15 = e.tracked_above_15 ? double(e.nlos_above_15) / e.tracked_above_15 : 0.0;
  s.share_los_along_street_above_15 =
      e.los_above_15 ? double(e.los_along_street_above_15) / e.los_above_15 : 0.0;
  const auto [lo, hi] =
      std::minmax_element(odometer.begin(), odometer.end(),
                          [](const auto& a, const auto& b) { return a.true_scale < b.true_scale; });
  s.odometer_scale_min = lo->true_scale;
  s.odometer_scale_max = hi->true_scale;
  return s;
}

nlohmann::ordered_json bySystem(const TripSummary& s) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [system, mean] : s.mean_tracked_above_15_by_system) {
    j[std::string(1, static_cast<char>(system))] = mean;
  }
  return j;
}

void writeScenarioJson(ScenarioParameters p, const TripSummary& s, const std::string& dtm_source,
                       const std::filesystem::path& path) {
  nlohmann::ordered_json j;
  j["program"] = kProgram;
  j["preset"] = p.preset;
  j["seed"] = p.seed;
  j["systems"] = systemsText(p);
  j["start_gpst"] = p.start.iso();
  j["dtm_source"] = dtm_source;
  j["odometer_pulses_per_metre"] = p.odometer.pulses_per_metre;
  j["antenna_height_m"] = p.geometry.antenna_height_m;
  for (const auto& entry : parameterTable(p)) j["parameters"][entry.name] = *entry.value;
  j["summary"] = {{"epochs", s.epochs},
                  {"route_length_m", s.route_length_m},
                  {"duration_s", s.duration_s},
                  {"bus_stops", s.bus_stops},
                  {"red_lights", s.red_lights},
                  {"share_epochs_4_sats_above_15deg", s.share_epochs_4_above_15},
                  {"mean_tracked_above_15deg", s.mean_tracked_above_15},
                  {"mean_tracked_above_15deg_by_system", bySystem(s)},
                  {"share_nlos_above_15deg", s.share_nlos_above_15},
                  {"share_los_along_street_above_15deg", s.share_los_along_street_above_15},
                  {"odometer_scale_min", s.odometer_scale_min},
                  {"odometer_scale_max", s.odometer_scale_max}};
  io::AtomicOutput output(path);
  std::ofstream out(output.tempPath(), std::ios::binary);
  out << j.dump(2) << "\n";
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
  out.close();
  output.commit();
}

}  // namespace

TripSummary simulateTrip(const ScenarioParameters& p, const io::RouteLine& route,
                         const std::optional<std::string>& dtm, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  // GeoPackages carry a last-change stamp: pin it so that the same seed gives the same bytes.
  ::setenv("OGR_CURRENT_DATE", (p.start.iso(3) + "Z").c_str(), 1);
  Rng rng(p.seed);
  writeRoute(out / TripFiles::kRoute, publishedRoute(route, p.geometry, rng.fork("published")));
  io::writeDtmGeoTiff((out / TripFiles::kDtm).string(),
                      heightGrid(p.geometry, route, dtm, rng.fork("dtm")));
  World world = buildWorld(p, route, out / TripFiles::kDtm, rng);
  Rng odo_rng = rng.fork("odometer"), beacon_rng = rng.fork("beacons");
  const auto odometer = simulateOdometer(p.odometer, world.trajectory, odo_rng);
  const auto beacons =
      placeBeacons(p.beacons, world.bus_line.length3d(), world.trajectory, beacon_rng);
  const auto nav = navigationData(p, world.trajectory.duration(), rng.fork("constellation"));
  const auto store = storeAsWritten(nav);
  const EpochOutputs epochs = runEpochs(p, world, store, satellitesOf(nav), odometer, rng);

  io::writeRinexNav((out / TripFiles::kNavigation).string(), nav, kProgram, p.start);
  io::RinexObsHeader header;
  header.program = kProgram;
  header.marker = "OMMGPS-SIM";
  header.approx_position = world.frames.toEcef(route.vertices.front(), 0.0);
  header.leap_seconds = nav.leap_seconds;
  for (const gnss::System system : simulatedSystems(p)) {
    header.obs_types[system] = observationCodes(system);
  }
  io::writeRinexObs((out / TripFiles::kObservations).string(), header, epochs.observations);
  writeCsvFiles(p, world, odometer, beacons, epochs, out);
  const TripSummary summary = summarise(p, world, odometer, epochs);
  writeScenarioJson(p, summary, dtm ? *dtm : "synthetic", out / TripFiles::kScenario);
  return summary;
}

}  // namespace ommgps::sim
