// ommgps-spp-compare: `ommgps spp` beside RTKLIB's rnx2rtkp on the same files in one run.
// Prints, per case and tool: epochs, epochs solved, median and 95th percentile horizontal
// error against the reference, the largest 3D error of an epoch the tool calls solved,
// the mean and 95th percentile of |speed - reference speed| from Doppler (dv_; a static
// station's reference speed is 0, smartLoc's the central difference of the NovAtel GT),
// throughput (epochs/s, wall clock of the whole process) and peak resident memory. Both
// tools get the same models, set explicitly: single point, L1, 15 deg mask, broadcast
// ionosphere, Saastamoinen; RAIM-FDE on both sides in the rows marked so.
//
// Static stations: each system the station's files hold alone (G, E, C, R), then all of
// them, against the station's IGS SINEX position where the excerpt holds it, else the
// median of rnx2rtkp's own GPS solution (the header says which). Rows: "ommgps default"
// (chi-square and GDOP test, as `ommgps spp` runs by default and rnx2rtkp always does:
// the like-for-like row), "--no-validate" (every solved epoch), and for smartLoc --raim
// (like for like with rnx2rtkp's RAIM-FDE) and the DTM-aided runs. "common" columns: the
// epochs both tools solved.
//
// Usage: ommgps-spp-compare [--data DIR] [--work DIR] [--ommgps-spp PATH]

#include <cpl_conv.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "child_process.hpp"
#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "rnx2rtkp.hpp"

namespace fs = std::filesystem;
using ommgps::GpsTime;
using ommgps::Vec3;
using ommgps::bench::Process;
using ommgps::bench::runChild;
using ommgps::bench::runRnx2rtkpSpp;

namespace {

constexpr double kMatchToleranceS = 0.06;  // s, GT rows at 0.2/0.3 s against RINEX epochs
// s; rnx2rtkp stamps its solutions with the receiver-clock-corrected time (ms away)
constexpr double kSameEpochS = 0.02;
constexpr double kMaxGtGapS = 0.7;   // s, GT rows farther apart give no reference velocity
constexpr double kDtmCellM = 5.0;    // m, stand-in DTM spacing
constexpr double kDtmReachM = 60.0;  // m, a node takes the nearest GT height this close
const GpsTime kSmartlocT0 = GpsTime::fromWeekTow(1900, 126641.7);  // libRSF t = 0 (README)

struct Fix {
  GpsTime t;
  Vec3 x;
  Vec3 v = Vec3::Constant(NAN);  // m/s, from Doppler where the tool gives it
};

// Three numbers of a CSV or whitespace row from column i on, NaN where absent or empty.
Vec3 vectorAt(const std::vector<std::string>& f, std::size_t i) {
  if (f.size() < i + 3 || f[i].empty()) return Vec3::Constant(NAN);
  return Vec3(std::stod(f[i]), std::stod(f[i + 1]), std::stod(f[i + 2]));
}

std::optional<GpsTime> parseTime(std::string text) {
  std::replace(text.begin(), text.end(), '/', '-');
  return GpsTime::parseIso(text);
}

// Our CSV: time,x,y,z,lat,lon,h,nsat,pdop,status,vx,vy,vz,...; counts every row in *epochs.
std::vector<Fix> readOurs(const fs::path& csv, long* epochs) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<Fix> out;
  *epochs = 0;
  while (std::getline(in, line)) {
    ++*epochs;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (f.size() < 10 || f[9] != "ok") continue;
    if (const auto t = parseTime(f[0])) out.push_back({*t, vectorAt(f, 1), vectorAt(f, 10)});
  }
  return out;
}

// rnx2rtkp xyz output: "yyyy/mm/dd hh:mm:ss.sss x y z Q ns sdx sdy sdz sdxy sdyz sdzx age
// ratio vx vy vz ...", '%' comments.
std::vector<Fix> readRtklib(const fs::path& pos) {
  std::ifstream in(pos);
  std::vector<Fix> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '%') continue;
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string item; ss >> item;) f.push_back(item);
    if (f.size() < 5) continue;
    // rnx2rtkp writes a velocity of exactly 0 where it estimated none (no Doppler).
    Vec3 v = vectorAt(f, 16);
    if (v == Vec3::Zero()) v = Vec3::Constant(NAN);
    if (const auto t = parseTime(f[0] + " " + f[1])) out.push_back({*t, vectorAt(f, 2), v});
  }
  return out;
}

double horizontalError(const Vec3& x, const Vec3& ref) {
  const ommgps::Geodetic g = ommgps::ecefToGeodetic(ref);
  const Vec3 enu = ommgps::enuRotation(g.lat, g.lon) * (x - ref);
  return std::hypot(enu.x(), enu.y());
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = p * (v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  return i + 1 < v.size() ? v[i] + (pos - i) * (v[i + 1] - v[i]) : v[i];
}

// Reference at a fix's time: a fixed point, or the nearest GT row within tolerance.
struct Reference {
  std::optional<Vec3> fixed;
  std::vector<Fix> trajectory;
  std::optional<Vec3> at(const GpsTime& t) const {
    if (fixed) return fixed;
    const auto it = std::lower_bound(trajectory.begin(), trajectory.end(), t,
                                     [](const Fix& f, const GpsTime& q) { return f.t < q; });
    for (auto c : {it, it == trajectory.begin() ? it : it - 1}) {
      if (c != trajectory.end() && std::fabs(c->t - t) < kMatchToleranceS) return c->x;
    }
    return std::nullopt;
  }
  // Velocity at t: zero for a fixed point, else the central difference of the GT rows
  // either side of the nearest one (0.2-0.3 s apart).
  std::optional<Vec3> velocityAt(const GpsTime& t) const {
    if (fixed) return Vec3::Zero();
    const auto it = std::lower_bound(trajectory.begin(), trajectory.end(), t,
                                     [](const Fix& f, const GpsTime& q) { return f.t < q; });
    if (it == trajectory.begin() || it == trajectory.end() || it + 1 == trajectory.end())
      return std::nullopt;
    const Fix &a = *(it - 1), &b = *(it + 1);
    if (b.t - a.t > kMaxGtGapS) return std::nullopt;
    return (b.x - a.x) / (b.t - a.t);
  }
};

struct Result {
  long epochs = 0, solved = 0;
  double median = NAN, p95 = NAN;                // over all epochs the tool solved
  double max3d = NAN;                            // m, largest 3D error of a solved epoch
  double speed_mean = NAN, speed_p95 = NAN;      // m/s, |speed - reference speed|
  long common = 0;                               // epochs both tools solved
  double common_median = NAN, common_p95 = NAN;  // over those
  Process process;
};

struct Errors {
  std::vector<double> all, common, speed;
  double max3d = NAN;
};

// Horizontal errors of `fixes`; `common` keeps those at epochs `other` also solved.
Errors errors(const std::vector<Fix>& fixes, const std::vector<Fix>& other, const Reference& ref) {
  Errors e;
  std::size_t j = 0;
  for (const auto& f : fixes) {
    const auto x = ref.at(f.t);
    if (!x) continue;
    e.all.push_back(horizontalError(f.x, *x));
    e.max3d = std::isnan(e.max3d) ? (f.x - *x).norm() : std::max(e.max3d, (f.x - *x).norm());
    const auto v = ref.velocityAt(f.t);
    if (v && f.v.allFinite()) e.speed.push_back(std::fabs(f.v.norm() - v->norm()));
    while (j < other.size() && other[j].t < f.t - kSameEpochS) ++j;
    if (j < other.size() && std::fabs(other[j].t - f.t) < kSameEpochS)
      e.common.push_back(e.all.back());
  }
  return e;
}

Result evaluate(const std::vector<Fix>& fixes, const std::vector<Fix>& other, long epochs,
                const Reference& ref, const Process& p) {
  Result r;
  r.epochs = epochs;
  r.solved = static_cast<long>(fixes.size());
  r.process = p;
  const Errors e = errors(fixes, other, ref);
  r.median = percentile(e.all, 0.5);
  r.p95 = percentile(e.all, 0.95);
  r.max3d = e.max3d;
  if (!e.speed.empty()) {
    double sum = 0.0;
    for (double d : e.speed) sum += d;
    r.speed_mean = sum / e.speed.size();
  }
  r.speed_p95 = percentile(e.speed, 0.95);
  r.common = static_cast<long>(e.common.size());
  r.common_median = percentile(e.common, 0.5);
  r.common_p95 = percentile(e.common, 0.95);
  return r;
}

struct Variant {
  std::string label;
  std::vector<std::string> options;  // more ommgps spp options
  bool like_for_like = false;        // rnx2rtkp's row is printed after this one
};

struct Case {
  std::string name;
  fs::path obs;
  std::vector<fs::path> navs;
  std::string systems;  // "G" or "G,R,E,C"
  std::vector<Variant> variants;
  bool rtklib_raim = false;
};

void printHeader() {
  std::printf("%-22s %-22s %6s %6s %6s %8s %8s %8s | %6s %8s %8s | %7s %7s | %9s %7s\n", "case",
              "tool", "epochs", "solved", "share", "med_h", "p95_h", "max_3d", "common", "med_h",
              "p95_h", "dv_mean", "dv_p95", "epochs/s", "peak_MB");
}

void printRow(const std::string& name, const std::string& tool, const Result& r) {
  const double rate = r.process.seconds > 0 ? r.epochs / r.process.seconds : NAN;
  std::printf(
      "%-22s %-22s %6ld %6ld %5.1f%% %8.3f %8.3f %8.2f | %6ld %8.3f %8.3f | %7.3f %7.3f | %9.0f "
      "%7.1f%s\n",
      name.c_str(), tool.c_str(), r.epochs, r.solved, 100.0 * r.solved / std::max(1L, r.epochs),
      r.median, r.p95, r.max3d, r.common, r.common_median, r.common_p95, r.speed_mean, r.speed_p95,
      rate, r.process.peak_mb, r.process.exit_code == 0 ? "" : "  (exit code != 0)");
}

void runCase(const Case& c, const Reference& ref, const fs::path& work, const std::string& spp) {
  const fs::path pos = work / (c.name + ".pos");
  const Process pr = runRnx2rtkpSpp(c.obs, c.navs, c.systems, pos, work, c.name, c.rtklib_raim);
  const std::vector<Fix> rtk_fixes = readRtklib(pos);
  for (const auto& v : c.variants) {
    const std::string stem = c.name + " " + v.label;
    const fs::path csv = work / (stem + ".csv");
    std::vector<std::string> ours = {spp,         "spp",     "--obs", c.obs.string(),
                                     "--systems", c.systems, "--out", csv.string()};
    for (const auto& n : c.navs) ours.insert(ours.end(), {"--nav", n.string()});
    ours.insert(ours.end(), v.options.begin(), v.options.end());
    const Process po = runChild(ours, work / (stem + ".ommgps.log"));
    long epochs = 0;
    const std::vector<Fix> fixes = readOurs(csv, &epochs);
    const Result ro = evaluate(fixes, rtk_fixes, epochs, ref, po);
    printRow(c.name, "ommgps " + v.label, ro);
    if (v.like_for_like) {
      const Result rr = evaluate(rtk_fixes, fixes, epochs, ref, pr);
      printRow(c.name, c.rtklib_raim ? "rnx2rtkp raim" : "rnx2rtkp", rr);
    }
  }
}

std::vector<Fix> readGroundTruth(const fs::path& gt) {
  std::ifstream in(gt);
  std::vector<Fix> out;
  for (std::string tag; in >> tag;) {
    double t, x, y, z;
    in >> t >> x >> y >> z;
    std::string rest;
    std::getline(in, rest);
    if (tag == "point3") out.push_back({kSmartlocT0 + t, Vec3(x, y, z)});
  }
  return out;
}

// The stand-in DTM of the data README: GT ellipsoidal heights on a 5 m UTM 33N grid, each
// node the nearest GT height within 60 m. Written with GDAL as GeoTIFF.
void writeTrajectoryDtm(const std::vector<Fix>& gt, const fs::path& path) {
  const ommgps::geo::CrsTransform to_utm("EPSG:4326", "EPSG:32633");
  std::vector<Vec3> pts;
  for (const auto& f : gt) {
    const auto g = ommgps::ecefToGeodetic(f.x);
    const auto en =
        to_utm.forward(ommgps::Vec2(g.lon * ommgps::kRadToDeg, g.lat * ommgps::kRadToDeg));
    if (en) pts.emplace_back(en->x(), en->y(), g.h);
  }
  double e0 = 1e300, e1 = -1e300, n0 = 1e300, n1 = -1e300;
  for (const auto& p : pts)
    e0 = std::min(e0, p.x()), e1 = std::max(e1, p.x()), n0 = std::min(n0, p.y()),
    n1 = std::max(n1, p.y());
  e0 -= kDtmReachM, n0 -= kDtmReachM, e1 += kDtmReachM, n1 += kDtmReachM;
  const int cols = static_cast<int>((e1 - e0) / kDtmCellM) + 1,
            rows = static_cast<int>((n1 - n0) / kDtmCellM) + 1;
  std::vector<float> z(static_cast<std::size_t>(cols) * rows, -9999.0f);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double e = e0 + (c + 0.5) * kDtmCellM, n = n1 - (r + 0.5) * kDtmCellM;
      double best = kDtmReachM * kDtmReachM;
      for (const auto& p : pts) {
        const double d2 = (p.x() - e) * (p.x() - e) + (p.y() - n) * (p.y() - n);
        if (d2 < best)
          best = d2, z[static_cast<std::size_t>(r) * cols + c] = static_cast<float>(p.z());
      }
    }
  }
  GDALAllRegister();
  GDALDatasetH ds =
      GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), cols, rows, 1, GDT_Float32, nullptr);
  double gt_[6] = {e0, kDtmCellM, 0, n1, 0, -kDtmCellM};
  GDALSetGeoTransform(ds, gt_);
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  OSRImportFromEPSG(srs, 32633);
  char* wkt = nullptr;
  OSRExportToWkt(srs, &wkt);
  GDALSetProjection(ds, wkt);
  CPLFree(wkt);
  OSRDestroySpatialReference(srs);
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  GDALSetRasterNoDataValue(band, -9999.0);
  if (GDALRasterIO(band, GF_Write, 0, 0, cols, rows, z.data(), cols, rows, GDT_Float32, 0, 0) !=
      CE_None) {
    std::cerr << "writing " << path << " failed\n";
  }
  GDALClose(ds);
}

// The station's IGS SINEX position (STAX/STAY/STAZ of its 4-letter code) from the excerpt.
std::optional<Vec3> sinexPosition(const fs::path& snx, const std::string& marker) {
  std::ifstream in(snx);
  Vec3 x = Vec3::Constant(NAN);
  const std::string code = marker.substr(0, 4);
  for (std::string line; std::getline(in, line);) {
    std::stringstream ss(line);
    std::string idx, type, site, pt, soln, epoch, unit, s;
    double value = NAN;
    if (line.empty() || line[0] == '*') continue;
    if (!(ss >> idx >> type >> site >> pt >> soln >> epoch >> unit >> s >> value)) continue;
    if (site != code) continue;
    if (type == "STAX") x.x() = value;
    if (type == "STAY") x.y() = value;
    if (type == "STAZ") x.z() = value;
  }
  if (!x.allFinite()) return std::nullopt;
  return x;
}

Vec3 componentMedian(const std::vector<Fix>& fixes) {
  Vec3 m;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> v;
    for (const auto& f : fixes) v.push_back(f.x[k]);
    m[k] = percentile(v, 0.5);
  }
  return m;
}

struct Station {
  std::string name;
  fs::path obs;
  std::vector<fs::path> navs;
  std::vector<std::string> systems;  // each alone, then all together where more than one
  std::vector<std::string> more;     // other combinations, e.g. G,R against G alone
};

// The reference of a static station, and what it is, for the header line.
Reference stationReference(const Station& st, const fs::path& snx, const fs::path& work) {
  Reference ref;
  const std::string marker =
      ommgps::gnss::RinexObservationReader(st.obs.string()).header().marker_name;
  if (const auto x = sinexPosition(snx, marker)) {
    ref.fixed = x;
    std::printf("%s: reference = IGS SINEX position of %s (%s)\n", st.name.c_str(),
                marker.substr(0, 4).c_str(), snx.filename().c_str());
    return ref;
  }
  const fs::path pos = work / (st.name + " reference.pos");
  runRnx2rtkpSpp(st.obs, st.navs, "G", pos, work, st.name + " reference");
  const std::vector<Fix> fixes = readRtklib(pos);
  ref.fixed = componentMedian(fixes);
  std::printf(
      "%s: reference = median of rnx2rtkp's GPS solution (%zu epochs; '%s' not in the "
      "SINEX excerpt)\n",
      st.name.c_str(), fixes.size(), marker.c_str());
  return ref;
}

void runStation(const Station& st, const fs::path& snx, const fs::path& work,
                const std::string& spp) {
  if (!fs::exists(st.obs)) {
    std::printf("%-22s absent: %s\n", st.name.c_str(), st.obs.c_str());
    return;
  }
  const Reference ref = stationReference(st, snx, work);
  const std::vector<Variant> variants = {{"default", {}, true},
                                         {"--no-validate", {"--no-validate"}}};
  std::vector<std::string> cases = st.systems;
  if (st.systems.size() > 1) {
    std::string all;
    for (const auto& sys : st.systems) all += (all.empty() ? "" : ",") + sys;
    cases.push_back(all);
  }
  cases.insert(cases.end(), st.more.begin(), st.more.end());
  for (const auto& sys : cases) {
    runCase({st.name + " " + sys, st.obs, st.navs, sys, variants, false}, ref, work, spp);
  }
}

void runSmartloc(const fs::path& sl, const fs::path& work, const std::string& spp) {
  Reference gt;
  gt.trajectory = readGroundTruth(sl / "Berlin_Potsdamer_Platz_GT.txt");
  const fs::path dtm = work / "smartloc_gt_dtm.tif";
  writeTrajectoryDtm(gt.trajectory, dtm);
  std::printf(
      "smartLoc: reference = NovAtel GT (libRSF t = 0 at GPS week 1900 TOW 126641.7);\n"
      "DTM = stand-in from the GT ellipsoidal antenna heights (%s), so --geoid 0\n"
      "--antenna-height 0; no real DTM covers the site. rnx2rtkp with RAIM-FDE on.\n",
      dtm.c_str());
  const std::vector<std::string> aid = {"--dtm", dtm.string(), "--dtm-crs", "EPSG:32633"};
  std::vector<std::string> aid3 = aid;
  aid3.insert(aid3.end(), {"--max-sats", "3"});
  std::vector<std::string> aid_raim = aid;
  aid_raim.push_back("--raim");
  const std::vector<fs::path> navs = {sl / "brdc1580.16n", sl / "brdc1580.16g"};
  const fs::path obs = sl / "Berlin_Potsdamer_Platz.obs";
  const std::vector<Variant> urban = {{"default", {}},
                                      {"--no-validate", {"--no-validate"}},
                                      {"--raim", {"--raim"}, true},
                                      {"DTM-aided", aid},
                                      {"DTM-aided --raim", aid_raim}};
  runCase({"smartloc G,R", obs, navs, "G,R", urban, true}, gt, work, spp);
  std::vector<Variant> gps = urban;
  gps.push_back({"DTM-aided, 3 sats", aid3});
  runCase({"smartloc G", obs, {navs[0]}, "G", gps, true}, gt, work, spp);
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<ommgps::bench::BenchOptions> options;
  try {
    options.emplace(argc, argv, std::vector<std::string>{"data", "work", "ommgps-spp"});
  } catch (const std::invalid_argument& e) {
    std::cerr << "ommgps-spp-compare: " << e.what() << " (see --help)\n";
    return 2;
  }
  if (options->help()) {
    std::printf(
        "usage: ommgps-spp-compare [--data DIR] [--work DIR] [--ommgps-spp PATH]\n"
        "`ommgps spp` beside rnx2rtkp on the stations and smartLoc of DIR (../shared/data).\n");
    return 0;
  }
  const fs::path data = options->text("data", OMMGPS_SHARED_DATA);
  const fs::path work =
      options->text("work", (fs::temp_directory_path() / "ommgps-spp-compare").string());
  const std::string spp = options->text("ommgps-spp", OMMGPS_SPP_BINARY);
  fs::create_directories(work);
  const fs::path st = data / "static";
  const fs::path snx = st / "igs20P2131_station_coords_excerpt.snx";
  const fs::path geonet = st / "geonet-0759-3040-2005", esbc = st / "esbc-2020-177";
  // SLAC's observations hold R and E too, but its only navigation file is GPS's.
  const std::vector<Station> stations = {
      {"geonet-0759", geonet / "07590920.05o", {geonet / "07590920.05n"}, {"G"}, {}},
      {"geonet-3040", geonet / "30400920.05o", {geonet / "30400920.05n"}, {"G"}, {}},
      {"slac", st / "slac-2021-118/slac1180.21o", {st / "slac-2021-118/brdc1180.21n"}, {"G"}, {}},
      {"esbc-24h",
       esbc / "ESBC00DNK_R_20201770000_01D_30S_MO.rnx.gz",
       {esbc / "ESBC00DNK_R_20201770000_01D_MN.rnx"},
       {"G", "E", "C", "R"},
       {"G,R"}},
  };
  printHeader();
  for (const auto& station : stations) runStation(station, snx, work, spp);
  const fs::path sl = data / "smartloc-berlin-potsdamer-platz";
  if (!fs::exists(sl / "Berlin_Potsdamer_Platz.obs")) {
    std::printf("smartLoc absent: %s\n", sl.c_str());
    return 0;
  }
  runSmartloc(sl, work, spp);
  return 0;
}
