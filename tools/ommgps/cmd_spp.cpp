// ommgps spp: height-aided single point positioning of a RINEX observation file, one row
// per epoch (issue 3). The DTM-to-h_aid glue lives here: the gnss module knows no terrain.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/gnss/spp_solver.hpp"

namespace ommgps::cli {
namespace {

// An a priori position older than this is not trusted for the mask and the aid point [R].
constexpr double kAprioriMaxAgeS = 60.0;

const std::vector<OptionSpec> kSpecs = {
    {"obs", "OBS", "RINEX 2/3 observation file (plain, gzip or Hatanaka)"},
    {"nav", "NAV", "RINEX navigation file; the records of all files are merged", true},
    {"systems", "LIST", "systems to use, comma separated from G,R,E,C,J (default G)"},
    {"elevation-mask", "DEG", "elevation mask at the a priori position (default 15)"},
    {"dtm", "DTM", "terrain raster for height aiding (heights orthometric unless --geoid 0)"},
    {"dtm-crs", "CRS", "CRS in which the DTM is queried, e.g. EPSG:27700 (needed with --dtm)"},
    {"geoid", "M", "geoid undulation N added to DTM heights (default 0: ellipsoidal DTM)"},
    {"antenna-height", "M", "antenna height above the DTM surface (default 0)"},
    {"sigma-h", "M", "standard deviation of the height aid (default 3)"},
    {"max-sats", "N", "keep only the N highest satellites after the mask (default all)"},
    {"validate", "", "reject epochs failing the chi-square or GDOP test (default off)"},
    {"raim", "", "--validate plus single-satellite exclusion (default off)"},
    {"no-iono", "", "no Klobuchar ionosphere correction"},
    {"no-tropo", "", "no Saastamoinen troposphere correction"},
    {"out", "OUT.csv", "output: one row per epoch: time,x,y,z,lat,lon,h,nsat,pdop,status"},
};

std::vector<gnss::System> parseSystems(const std::string& list) {
  std::vector<gnss::System> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.size() != 1 || std::string("GRECJ").find(item[0]) == std::string::npos) {
      throw UsageError("--systems: '" + item + "' is not one of G, R, E, C, J");
    }
    out.push_back(static_cast<gnss::System>(item[0]));
  }
  if (out.empty()) throw UsageError("--systems: empty list");
  return out;
}

gnss::SppOptions sppOptions(const CliArgs& args) {
  gnss::SppOptions o;
  if (const auto s = args.get("systems")) o.systems = parseSystems(*s);
  o.elevation_mask_deg = args.number("elevation-mask", o.elevation_mask_deg);
  o.max_satellites = static_cast<int>(args.number("max-sats", 0));
  if (o.max_satellites < 0) throw UsageError("--max-sats must be >= 0");
  o.raim_fde = args.has("raim");
  o.validate = o.raim_fde || args.has("validate");
  o.use_ionosphere = !args.has("no-iono");
  o.use_troposphere = !args.has("no-tropo");
  return o;
}

// h_aid = DTM height + geoid undulation + antenna height at a horizontal position (7.8).
class HeightAid {
 public:
  HeightAid(const CliArgs& args)
      : terrain_(args.require("dtm"), args.require("dtm-crs")),
        to_dtm_("EPSG:4326", args.require("dtm-crs")),
        offset_m_(args.number("geoid", 0.0) + args.number("antenna-height", 0.0)) {}

  // Where the DTM has no height at the aid point (outside it, NODATA) the last height found
  // is used: the terrain is continuous where the vehicle drives. NaN before any was found.
  double at(const Vec3& ecef) {
    const Geodetic g = ecefToGeodetic(ecef);
    const auto en = to_dtm_.forward(Vec2(g.lon * kRadToDeg, g.lat * kRadToDeg));
    const auto h = en ? terrain_.height(*en) : std::nullopt;
    if (h) last_ = *h + offset_m_;
    return last_;
  }

 private:
  geo::Terrain terrain_;
  geo::CrsTransform to_dtm_;
  double offset_m_;
  double last_ = NAN;
};

void writeRow(std::ostream& out, const gnss::ObservationEpoch& epoch, const gnss::SppSolution& s) {
  char buf[256];
  if (s.ok()) {
    const Geodetic g = ecefToGeodetic(s.position);
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,%.9f,%.9f,%.4f,%d,", s.position.x(),
                  s.position.y(), s.position.z(), g.lat * kRadToDeg, g.lon * kRadToDeg, g.h,
                  s.nsat);
    out << epoch.time.iso(3) << ',' << buf;
    if (std::isfinite(s.dop.pdop)) out << std::fixed << std::setprecision(2) << s.dop.pdop;
  } else {
    out << epoch.time.iso(3) << ",,,,,,," << s.nsat << ',';
  }
  out << ',' << gnss::toString(s.status) << '\n';
}

int runSpp(int argc, char** argv) {
  const CliArgs args(kSpecs, argc, argv);
  if (args.helpRequested()) {
    std::cout << "Usage: ommgps spp --obs OBS --nav NAV [--nav NAV...] [--systems G,E,C,R]\n"
                 "       [--elevation-mask DEG] [--dtm DTM --dtm-crs CRS] [--antenna-height M]\n"
                 "       --out OUT.csv\n\n"
                 "Single point positioning per epoch (broadcast orbits, Klobuchar, Saastamoinen,\n"
                 "one receiver clock per system), height-aided where a DTM is given: the aid\n"
                 "point is the previous solution (the last DTM height found where the DTM has\n"
                 "none there). Times are ISO 8601 in the GPS time scale,\n"
                 "x,y,z ECEF m, lat,lon deg, h ellipsoidal m; failed epochs keep their row with\n"
                 "empty coordinates and the status saying why.\n\n"
              << CliArgs::describe(kSpecs);
    return 0;
  }
  const std::string out_path = args.require("out");
  if (out_path.size() < 4 || out_path.substr(out_path.size() - 4) != ".csv") {
    throw UsageError(
        "--out: only CSV output (.csv) is available; GeoPackage output waits for "
        "the io vector writer");
  }
  const gnss::SppOptions options = sppOptions(args);
  const gnss::SppSolver solver(options);
  std::unique_ptr<gnss::SppSolver> seeder;
  if (options.max_satellites > 0) {
    gnss::SppOptions full = options;
    full.max_satellites = 0;
    seeder = std::make_unique<gnss::SppSolver>(full);
  }
  gnss::NavigationStore nav;
  for (const auto& path : args.all("nav")) nav.add(gnss::readRinexNavigation(path));
  if (args.all("nav").empty()) throw UsageError("missing required option '--nav'");
  std::unique_ptr<HeightAid> height;
  if (args.has("dtm")) height = std::make_unique<HeightAid>(args);
  gnss::SppAiding aid;
  aid.sigma_h_m = args.number("sigma-h", aid.sigma_h_m);

  gnss::RinexObservationReader reader(args.require("obs"));
  std::ofstream out(out_path);
  if (!out) throw InputError(out_path, "cannot create the output file");
  out << "time,x,y,z,lat,lon,h,nsat,pdop,status\n";
  std::optional<Vec3> last;
  GpsTime last_time;
  if (height && reader.header().approx_position) last = reader.header().approx_position;
  gnss::ObservationEpoch epoch;
  long solved = 0, epochs = 0;
  while (reader.next(epoch)) {
    if (last && !height && epoch.time - last_time > kAprioriMaxAgeS) last.reset();
    const bool with_apriori = last.has_value();
    aid.apriori_ecef = Vec3::Zero();
    if (with_apriori) {
      aid.apriori_ecef = *last;
      aid.height_m = height ? height->at(*last) : NAN;
    }
    if (!with_apriori && seeder) {
      // Start-up of a reduced-set run: a full-set solution seeds the a priori (7.8).
      const gnss::SppSolution seed = seeder->solve(epoch, nav);
      if (seed.ok()) {
        aid.apriori_ecef = seed.position;
        aid.height_m = height ? height->at(seed.position) : NAN;
      }
    }
    const bool aided = with_apriori || aid.apriori_ecef.norm() > 0.0;
    const gnss::SppSolution s = solver.solve(epoch, nav, aided ? &aid : nullptr);
    if (s.ok()) {
      last = s.position;
      last_time = epoch.time;
      ++solved;
    }
    ++epochs;
    writeRow(out, epoch, s);
  }
  out.close();
  if (!out) throw InputError(out_path, "write failed");
  std::cerr << "ommgps spp: " << solved << " of " << epochs << " epochs solved -> " << out_path
            << "\n";
  return 0;
}

const CommandRegistrar kRegistered{{"spp", "single point positioning per epoch (CSV)", runSpp}};

}  // namespace
}  // namespace ommgps::cli
