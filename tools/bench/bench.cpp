// ommgps-bench: throughput and peak memory of OMMGPS against rnx2rtkp (issue 7, Performance).
//
// For simulated 1 Hz bus trips of growing length (the first 1, 2, 4, 8 and 24 h of one long
// simulated trip on a back-and-forth route, so that every length shares the route, DTM and
// navigation file) and for the real 24 h ESBC station file, it runs as separate child
// processes: (a) parsing the RINEX observations alone, (b) `ommgps spp`, (c) the whole
// `ommgps match` pipeline writing a GeoPackage and, as rnx2rtkp writes text, CSV tables
// (the station as a parked bus: a route through it and a still odometer), and rnx2rtkp's
// SPP of the same files with the same models, on GPS alone and on every system of the file
// (the tight estimator's systems=auto). Each row gives epochs per second
// (epochs of the file / CPU time of the whole process, start-up included; --clock wall for
// wall time, which on a shared machine also counts waiting for a core) and peak resident
// memory (the child's rusage), and the ratios ours / rnx2rtkp.
//
// Usage: ommgps-bench [--ommgps PATH] [--data DIR] [--work DIR] [--hours 1,2,4,8,24]
//                     [--preset NAME] [--repeat N] [--clock cpu|wall] [--fleet 8x1]
//
// The fleet row (--fleet TRIPSxHOURS, 0 for none) matches that many consecutive windows of
// the long trip with `ommgps batch` in one process, as a batch server would a fleet's day,
// against parse, spp and rnx2rtkp run once per trip (their CPU times summed).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "child_process.hpp"
#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/simulation/trip_simulator.hpp"
#include "rnx2rtkp.hpp"
#include "trip_cut.hpp"

namespace fs = std::filesystem;
using ommgps::GpsTime;
using ommgps::bench::Process;
using ommgps::sim::TripFiles;

namespace {

constexpr double kLegM = 3000.0;        // m, one east-west leg of the bench route
constexpr double kLegSpacingM = 150.0;  // m, between legs: passes never share a street
constexpr double kPlanSpeedMps = 5.0;   // m/s, above any preset's mean speed: enough legs
const char* kParseOnly = "--parse-only";

// (a) of the table, run as a child of this program: read every epoch, print the count.
int parseOnly(const std::string& obs) {
  ommgps::gnss::RinexObservationReader reader(obs);
  ommgps::gnss::ObservationEpoch epoch;
  long epochs = 0;
  while (reader.next(epoch)) ++epochs;
  std::printf("epochs %ld\n", epochs);
  return 0;
}

// A lawnmower route in EPSG:27700: `legs` parallel legs joined at alternate ends.
void writeRoute(const fs::path& path, int legs) {
  std::ofstream out(path);
  out << "{\"type\":\"FeatureCollection\",\"crs\":{\"type\":\"name\",\"properties\":"
         "{\"name\":\"urn:ogc:def:crs:EPSG::27700\"}},\"features\":[{\"type\":\"Feature\","
         "\"properties\":{},\"geometry\":{\"type\":\"LineString\",\"coordinates\":[";
  const double x0 = 527000.0, y0 = 180000.0;
  for (int i = 0; i < legs; ++i) {
    const double y = y0 + i * kLegSpacingM;
    const double a = i % 2 ? x0 + kLegM : x0, b = i % 2 ? x0 : x0 + kLegM;
    out << (i ? "," : "") << "[" << a << "," << y << "],[" << b << "," << y << "]";
  }
  out << "]}}]}\n";
}

struct Settings {
  std::string ommgps;
  fs::path data, work;
  std::vector<double> hours;
  std::string preset;
  int repeat = 1;
  bool wall_clock = false;   // rates from wall time rather than the child's CPU time
  int fleet_trips = 8;       // the fleet row: this many consecutive trips ...
  double fleet_hours = 1.0;  // ... of this length, cut from the long trip
};

// The children of one row, run in rounds: each round runs every child once, so that a slow
// spell of a shared machine (its speed drifts by half within minutes) falls on all of them
// rather than on the repeats of one. Each child keeps its fastest run and its largest peak.
class Rounds {
 public:
  void add(Process& into, std::function<Process()> run) {
    jobs_.push_back({&into, std::move(run)});
  }
  void add(Process& into, std::vector<std::string> argv, fs::path log) {
    add(into, [argv = std::move(argv), log = std::move(log)] {
      return ommgps::bench::runChild(argv, log);
    });
  }
  void run(int repeat) {
    for (int i = 0; i < repeat; ++i) {
      for (auto& [into, job] : jobs_) keepBest(*into, job(), i == 0);
    }
    jobs_.clear();
  }

 private:
  static void keepBest(Process& best, const Process& p, bool first) {
    if (!first && best.exit_code != 0) return;  // a failure stays
    if (first || p.exit_code != 0) {
      best = p;
      return;
    }
    best.seconds = std::min(best.seconds, p.seconds);
    best.cpu_seconds = std::min(best.cpu_seconds, p.cpu_seconds);
    best.peak_mb = std::max(best.peak_mb, p.peak_mb);
  }
  std::vector<std::pair<Process*, std::function<Process()>>> jobs_;
};

// The simulated trip all lengths are cut from, made once per preset and route.
fs::path simulateLongTrip(const Settings& s) {
  const double hours = *std::max_element(s.hours.begin(), s.hours.end());
  const int legs = static_cast<int>(std::ceil(hours * 3600.0 * kPlanSpeedMps / kLegM)) + 1;
  const fs::path dir = s.work / ("sim-" + s.preset + "-" + std::to_string(legs) + "legs");
  if (fs::exists(dir / TripFiles::kTruth)) return dir;
  const fs::path route = s.work / ("route-" + std::to_string(legs) + "legs.geojson");
  writeRoute(route, legs);
  std::printf("simulating a %s trip on %d legs of %.0f m into %s ...\n", s.preset.c_str(), legs,
              kLegM, dir.c_str());
  const Process p = ommgps::bench::runChild({s.ommgps, "simulate", "--route", route.string(),
                                             "--out", dir.string(), "--preset", s.preset},
                                            s.work / "simulate.log");
  if (p.exit_code != 0) {
    throw std::runtime_error("ommgps simulate failed, see " + (s.work / "simulate.log").string());
  }
  std::printf("  done in %.0f s\n", p.seconds);
  return dir;
}

struct Row {
  std::string name;
  long epochs = 0;
  // match: GeoPackage output, match_csv: CSV, both with the default (tight) estimator;
  // paper_csv: CSV with the paper's loop; gps_csv: CSV with tight on GPS alone (systems=G).
  // rtk: rnx2rtkp on GPS alone, as our spp and gps_csv; rtk_all: on every system, as tight's
  // systems=auto.
  Process parse, spp, match, match_csv, paper_csv, gps_csv, rtk, rtk_all;
  bool has_match = false, has_paper = false;
};

double rate(const Settings& s, long epochs, const Process& p) {
  const double t = s.wall_clock ? p.seconds : p.cpu_seconds;
  return p.exit_code == 0 && t > 0 ? epochs / t : NAN;
}

void printHeader() {
  std::printf(
      "%-14s %7s | %9s %6s | %9s %6s | %9s %6s | %9s %6s | %9s %6s | %9s %6s | %9s | %7s %7s %7s "
      "%7s %7s %7s %7s\n",
      "case", "epochs", "parse/s", "MB", "spp/s", "MB", "match/s", "MB", "csv/s", "MB", "paper/s",
      "MB", "rnx2rtkp/s", "MB", "rtk-all/s", "spp/rtk", "mat/rtk", "csv/rtk", "pap/rtk", "csv/all",
      "csvG/rtk", "MB m/r");
}

void printRow(const Settings& s, const Row& r) {
  const double rtk = rate(s, r.epochs, r.rtk), rtk_all = rate(s, r.epochs, r.rtk_all);
  const double match = r.has_match ? rate(s, r.epochs, r.match) : NAN;
  const double csv = r.has_match ? rate(s, r.epochs, r.match_csv) : NAN;
  const double gps_csv = r.has_match ? rate(s, r.epochs, r.gps_csv) : NAN;
  const bool has_paper = r.has_paper;
  const double paper = has_paper ? rate(s, r.epochs, r.paper_csv) : NAN;
  std::printf(
      "%-14s %7ld | %9.0f %6.1f | %9.0f %6.1f | %9.0f %6.1f | %9.0f %6.1f | %9.0f %6.1f | %9.0f "
      "%6.1f | %9.0f | %7.2f %7.2f %7.2f %7.2f %7.2f %7.2f %7.2f\n",
      r.name.c_str(), r.epochs, rate(s, r.epochs, r.parse), r.parse.peak_mb,
      rate(s, r.epochs, r.spp), r.spp.peak_mb, match, r.has_match ? r.match.peak_mb : NAN, csv,
      r.has_match ? r.match_csv.peak_mb : NAN, paper, has_paper ? r.paper_csv.peak_mb : NAN, rtk,
      r.rtk.peak_mb, rtk_all, rate(s, r.epochs, r.spp) / rtk, match / rtk, csv / rtk, paper / rtk,
      csv / rtk_all, gps_csv / rtk, r.has_match ? r.match.peak_mb / r.rtk.peak_mb : NAN);
  for (const auto* p :
       {&r.parse, &r.spp, &r.match, &r.match_csv, &r.paper_csv, &r.gps_csv, &r.rtk, &r.rtk_all}) {
    const bool is_match = p == &r.match || p == &r.match_csv || p == &r.gps_csv;
    const bool skipped = (is_match && !r.has_match) || (p == &r.paper_csv && !r.has_paper);
    if (p->exit_code != 0 && !skipped) {
      std::printf("  ^ a child failed (exit %d): see the logs in the work folder\n", p->exit_code);
    }
  }
}

// (a), (b) and rnx2rtkp on one observation file, GPS only for both SPPs, and rnx2rtkp on
// every system of the file, into r.
void queueSpp(Rounds& rounds, const Settings& s, Row& r, const fs::path& obs, const fs::path& nav) {
  const std::string stem = (s.work / r.name).string();
  rounds.add(r.parse, {"/proc/self/exe", kParseOnly, obs.string()}, stem + ".parse.log");
  rounds.add(r.spp,
             {s.ommgps, "spp", "--obs", obs.string(), "--nav", nav.string(), "--systems", "G",
              "--out", stem + ".spp.csv"},
             stem + ".spp.log");
  rounds.add(r.rtk, [&s, obs, nav, stem, name = r.name] {
    return ommgps::bench::runRnx2rtkpSpp(obs, {nav}, "G", stem + ".pos", s.work, name);
  });
  rounds.add(r.rtk_all, [&s, obs, nav, stem, name = r.name] {
    return ommgps::bench::runRnx2rtkpSpp(obs, {nav}, "GRECJ", stem + ".all.pos", s.work,
                                         name + ".all");
  });
}

// The epochs of a row's file, as its parse child counted them.
long parsedEpochs(const Settings& s, const Row& r) {
  std::ifstream log((s.work / r.name).string() + ".parse.log");
  std::string word;
  long epochs = 0;
  log >> word >> epochs;
  return epochs;
}

GpsTime firstObservation(const fs::path& sim) {
  const std::optional<GpsTime> start =
      ommgps::gnss::RinexObservationReader((sim / TripFiles::kObservations).string())
          .header()
          .first_obs;
  if (!start) throw std::runtime_error("no TIME OF FIRST OBS in the simulated trip");
  return *start;
}

// `ommgps match` or `ommgps batch` with the route, DTM and navigation of the long trip.
std::vector<std::string> sharedMatchOptions(const Settings& s, const fs::path& sim,
                                            const char* command, double pulses_per_metre) {
  return {s.ommgps,
          command,
          "--route",
          (sim / TripFiles::kRoute).string(),
          "--dtm",
          (sim / TripFiles::kDtm).string(),
          "--nav",
          (sim / TripFiles::kNavigation).string(),
          "--pulses-per-metre",
          std::to_string(pulses_per_metre),
          "--quiet"};
}

// `match` (an `ommgps match` command line without --out) writing a GeoPackage, then CSV,
// then CSV with the paper's loop, then CSV on GPS alone.
void queueMatch(Rounds& rounds, const Settings& s, Row& r, const std::vector<std::string>& match,
                const fs::path& trip) {
  r.has_match = r.has_paper = true;
  for (auto [into, out] : {std::pair{&r.match, "match.gpkg"},
                           {&r.match_csv, "match.csv"},
                           {&r.paper_csv, "match-paper.csv"},
                           {&r.gps_csv, "match-gps.csv"}}) {
    std::vector<std::string> argv = match;
    argv.insert(argv.end(), {"--out", (trip / out).string()});
    if (into == &r.paper_csv) argv.insert(argv.end(), {"--param", "estimator=paper"});
    if (into == &r.gps_csv) argv.insert(argv.end(), {"--param", "systems=G"});
    rounds.add(*into, std::move(argv), s.work / (r.name + "." + out + ".log"));
  }
}

Row measureTrip(const Settings& s, const fs::path& sim, double hours, double pulses_per_metre) {
  char name[32];
  std::snprintf(name, sizeof name, "sim-%gh", hours);
  const fs::path trip = s.work / (s.preset + "-" + name);
  const GpsTime start = firstObservation(sim);
  const auto cut = ommgps::bench::cutTrip(sim, trip, start, start + hours * 3600.0);
  const fs::path obs = trip / TripFiles::kObservations;
  Row r;
  r.name = name;
  Rounds rounds;
  queueSpp(rounds, s, r, obs, sim / TripFiles::kNavigation);
  const std::string trip_dir = trip.string() + "/";
  std::vector<std::string> match = sharedMatchOptions(s, sim, "match", pulses_per_metre);
  match.insert(match.end(),
               {"--obs", obs.string(), "--odometer", trip_dir + TripFiles::kOdometer, "--truth",
                trip_dir + TripFiles::kTruth, "--report", trip_dir + "report.json"});
  // A short trip may pass no beacon; match refuses an empty beacon file.
  if (cut.beacons > 0) match.insert(match.end(), {"--beacons", trip_dir + TripFiles::kBeacons});
  queueMatch(rounds, s, r, match, trip);
  rounds.run(s.repeat);
  r.epochs = parsedEpochs(s, r);
  return r;
}

// The WGS84 UTM zone (EPSG code) of a point and its easting and northing there, from PROJ's
// cs2cs as a child: this program stays free of PROJ and GDAL, whose start-up would otherwise
// be counted in its own parse column.
std::pair<int, std::array<double, 2>> utmOf(double lat_deg, double lon_deg, const fs::path& dir) {
  const int epsg = (lat_deg >= 0 ? 32600 : 32700) + static_cast<int>((lon_deg + 180.0) / 6.0) + 1;
  const fs::path in = dir / "latlon.txt", log = dir / "cs2cs.log";
  std::ofstream(in) << std::setprecision(12) << lat_deg << " " << lon_deg << "\n";
  const Process p = ommgps::bench::runChild(
      {"cs2cs", "-f", "%.4f", "EPSG:4326", "EPSG:" + std::to_string(epsg), in.string()}, log);
  std::array<double, 2> en{};
  if (p.exit_code != 0 || !(std::ifstream(log) >> en[0] >> en[1])) {
    throw std::runtime_error("cs2cs (proj-bin) could not project the station; see " + log.string());
  }
  return {epsg, en};
}

// The station as a parked bus, so that the whole match runs on its real day of observations:
// a 2 km east-west route in its UTM zone whose offset line (5 m left, the north side) runs
// through the antenna, an odometer that stays at 0 and the antenna as the truth, every 30 s.
// Criterion 3 passes without CDOP redundancy, which a bus standing still never has.
Row measureStation(const Settings& s, const fs::path& obs, const fs::path& nav) {
  Row r;
  r.name = "esbc-24h-30s";
  Rounds rounds;
  queueSpp(rounds, s, r, obs, nav);
  const auto header = ommgps::gnss::RinexObservationReader(obs.string()).header();
  if (!header.approx_position || !header.first_obs) {
    throw std::runtime_error(obs.string() + ": no APPROX POSITION XYZ or TIME OF FIRST OBS");
  }
  const fs::path trip = s.work / "esbc-parked";
  fs::create_directories(trip);
  const ommgps::Geodetic g = ommgps::ecefToGeodetic(*header.approx_position);
  const auto [utm, en] = utmOf(g.lat * 180.0 / M_PI, g.lon * 180.0 / M_PI, trip);
  std::ofstream(trip / "route.geojson")
      << std::fixed << "{\"type\":\"FeatureCollection\",\"crs\":{\"type\":\"name\","
      << "\"properties\":{\"name\":\"urn:ogc:def:crs:EPSG::" << utm
      << "\"}},\"features\":[{\"type\":\"Feature\",\"properties\":{},\"geometry\":{\"type\":"
      << "\"LineString\",\"coordinates\":[[" << en[0] - 1000.0 << "," << en[1] - 5.0 << "],["
      << en[0] + 1000.0 << "," << en[1] - 5.0 << "]]}}]}\n";
  {
    std::ofstream odometer(trip / "odometer.csv"), truth(trip / "truth.csv");
    odometer << "time,distance_m\n";
    truth << std::fixed << "time,x,y\n";
    for (int k = 0; k <= 2880; ++k) {
      const std::string t = (*header.first_obs + 30.0 * k).iso();
      odometer << t << ",0\n";
      truth << t << "," << en[0] << "," << en[1] << "\n";
    }
  }
  queueMatch(
      rounds, s, r,
      {s.ommgps, "match", "--route", (trip / "route.geojson").string(), "--obs", obs.string(),
       "--nav", nav.string(), "--odometer", (trip / "odometer.csv").string(), "--truth",
       (trip / "truth.csv").string(), "--report", (trip / "report.json").string(), "--quiet",
       // Standing still, every CDOP sample has the same route normal: no redundancy.
       "--param", "cdop_insufficient_policy=pass"},
      trip);
  rounds.run(s.repeat);
  r.epochs = parsedEpochs(s, r);
  return r;
}

// Separate processes, one after the other: their times add up, the largest peak counts.
void addUp(Process& total, const Process& p) {
  total.seconds += p.seconds;
  total.cpu_seconds += p.cpu_seconds;
  total.peak_mb = std::max(total.peak_mb, p.peak_mb);
  if (p.exit_code != 0) total.exit_code = p.exit_code;
}

// A fleet: consecutive windows of the long trip, matched by `ommgps batch` in one process,
// against parse, spp and rnx2rtkp run per trip as before (one process each, times summed).
Row measureFleet(const Settings& s, const fs::path& sim, double pulses_per_metre) {
  char name[32];
  std::snprintf(name, sizeof name, "fleet-%dx%gh", s.fleet_trips, s.fleet_hours);
  Row r;
  r.name = name;
  r.has_match = true;
  r.parse.exit_code = r.spp.exit_code = r.rtk.exit_code = r.rtk_all.exit_code = 0;
  const GpsTime start = firstObservation(sim);
  const fs::path gpkg_list = s.work / (std::string(name) + "-gpkg.csv");
  const fs::path csv_list = s.work / (std::string(name) + "-csv.csv");
  const fs::path gps_list = s.work / (std::string(name) + "-gps.csv");
  std::ofstream gpkg(gpkg_list), csv(csv_list), gps(gps_list);
  for (auto* list : {&gpkg, &csv, &gps}) *list << "id,obs,odometer,truth,beacons,report,out\n";
  Rounds rounds;
  std::vector<Row> trips(static_cast<std::size_t>(s.fleet_trips));  // stays put while queued
  for (int k = 0; k < s.fleet_trips; ++k) {
    const std::string id = std::string(name) + "-" + std::to_string(k + 1);
    const fs::path trip = s.work / (s.preset + "-" + id);
    const GpsTime from = start + k * s.fleet_hours * 3600.0;
    const auto cut = ommgps::bench::cutTrip(sim, trip, from, from + s.fleet_hours * 3600.0);
    Row& one = trips[static_cast<std::size_t>(k)];
    one.name = id;
    queueSpp(rounds, s, one, trip / TripFiles::kObservations, sim / TripFiles::kNavigation);
    const std::string t = trip.string() + "/";
    const std::string row = id + "," + t + TripFiles::kObservations + "," + t +
                            TripFiles::kOdometer + "," + t + TripFiles::kTruth + "," +
                            (cut.beacons > 0 ? t + TripFiles::kBeacons : "") + "," + t +
                            "report.json," + t;
    gpkg << row << "match.gpkg\n";
    csv << row << "match.csv\n";
    gps << row << "match-gps.csv\n";
  }
  for (auto* list : {&gpkg, &csv, &gps}) list->close();
  for (auto [into, list] :
       {std::pair{&r.match, &gpkg_list}, {&r.match_csv, &csv_list}, {&r.gps_csv, &gps_list}}) {
    std::vector<std::string> argv = sharedMatchOptions(s, sim, "batch", pulses_per_metre);
    argv.insert(argv.end(), {"--trips", list->string()});
    if (into == &r.gps_csv) argv.insert(argv.end(), {"--param", "systems=G"});
    rounds.add(*into, std::move(argv), s.work / (list->stem().string() + ".log"));
  }
  rounds.run(s.repeat);
  for (const Row& one : trips) {
    r.epochs += parsedEpochs(s, one);
    addUp(r.parse, one.parse);
    addUp(r.spp, one.spp);
    addUp(r.rtk, one.rtk);
    addUp(r.rtk_all, one.rtk_all);
  }
  return r;
}

const char* kUsage =
    "usage: ommgps-bench [--ommgps PATH] [--data DIR] [--work DIR] [--hours 1,2,4,8,24]\n"
    "                    [--preset NAME] [--repeat N] [--clock cpu|wall] [--fleet 8x1]\n"
    "Throughput and peak memory of ommgps against rnx2rtkp on simulated trips of each\n"
    "length (h) and on the ESBC 24 h station file; --fleet TRIPSxHOURS (0: none) adds one\n"
    "`ommgps batch` of that many trips. Figures are printed, not asserted.\n";

Settings settingsOf(const ommgps::bench::BenchOptions& o) {
  Settings s;
  s.ommgps = o.text("ommgps", OMMGPS_CLI_BINARY);
  s.data = o.text("data", OMMGPS_SHARED_DATA);
  s.work = o.text("work", (fs::temp_directory_path() / "ommgps-bench").string());
  s.hours = o.reals("hours", "1,2,4,8,24");
  s.preset = o.text("preset", "suburban");
  s.repeat = std::max(1, o.integer("repeat", 1));
  const std::string clock = o.text("clock", "cpu");
  if (clock != "cpu" && clock != "wall")
    throw std::invalid_argument("--clock: expected cpu or wall, got '" + clock + "'");
  s.wall_clock = clock == "wall";
  const std::vector<double> fleet = o.reals("fleet", "8x1", 'x');  // trips x hours, 0: none
  if (fleet.size() > 2 || fleet[0] != std::floor(fleet[0]) || fleet[0] < 0)
    throw std::invalid_argument("--fleet: expected TRIPSxHOURS such as 8x1, or 0");
  s.fleet_trips = static_cast<int>(fleet[0]);
  if (fleet.size() == 2) s.fleet_hours = fleet[1];
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && argv[1] == std::string(kParseOnly)) return parseOnly(argv[2]);
  Settings s;
  try {
    const ommgps::bench::BenchOptions options(
        argc, argv, {"ommgps", "data", "work", "hours", "preset", "repeat", "clock", "fleet"});
    if (options.help()) {
      std::printf("%s", kUsage);
      return 0;
    }
    s = settingsOf(options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "ommgps-bench: " << e.what() << " (see --help)\n";
    return 2;
  }
  fs::create_directories(s.work);
  try {
    const fs::path sim = simulateLongTrip(s);
    const double ppm = ommgps::sim::presetParameters(s.preset).odometer.pulses_per_metre;
    printHeader();
    for (double h : s.hours) printRow(s, measureTrip(s, sim, h, ppm));
    const double longest = *std::max_element(s.hours.begin(), s.hours.end());
    if (s.fleet_trips > 0 && s.fleet_trips * s.fleet_hours <= longest) {
      printRow(s, measureFleet(s, sim, ppm));
    } else if (s.fleet_trips > 0) {
      std::printf("fleet: %d x %g h does not fit in the longest trip (%g h); see --fleet\n",
                  s.fleet_trips, s.fleet_hours, longest);
    }
    const fs::path esbc = s.data / "static/esbc-2020-177";
    const fs::path obs = esbc / "ESBC00DNK_R_20201770000_01D_30S_MO.rnx.gz";
    if (fs::exists(obs)) {
      printRow(s, measureStation(s, obs, esbc / "ESBC00DNK_R_20201770000_01D_MN.rnx"));
    } else {
      std::printf("esbc: real data set absent (%s), see ../shared/data/README.md\n", obs.c_str());
    }
  } catch (const std::exception& e) {
    std::cerr << "ommgps-bench: " << e.what() << "\n";
    return 1;
  }
  std::printf(
      "epochs/s: epochs of the file / %s time of the process; MB: peak resident memory of\n"
      "the process; spp and rnx2rtkp: GPS only, L1, mask 15, broadcast iono, Saastamoinen, no\n"
      "RAIM; match: the whole `ommgps match` (setup, engine, post-processing, truth and beacon\n"
      "evaluation, report) writing a GeoPackage; csv: the same writing CSV tables, the peer of\n"
      "rnx2rtkp's text output; rtk-all and csv/all: rnx2rtkp on every system of the file, as\n"
      "tight uses them (systems=auto); csvG/rtk: tight's CSV on GPS alone (systems=G) against\n"
      "rnx2rtkp on GPS alone. fleet: the trips matched by one `ommgps batch`; its other\n"
      "columns add up one process per trip.\n"
      "The station is matched as a parked bus (a route through it, a still odometer, its\n"
      "position as truth). Work folder: %s\n",
      s.wall_clock ? "wall" : "CPU (user + system)", s.work.c_str());
  return 0;
}
