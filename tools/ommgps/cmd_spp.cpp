// ommgps spp: height-aided single point positioning of a RINEX observation file, one row
// per epoch (issue 3). The file loop and the DTM height aid are pipeline::SppRun's.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/io/run_parameters.hpp"
#include "ommgps/io/vector_writer.hpp"
#include "ommgps/pipeline/spp_run.hpp"
#include "progress.hpp"
#include "trip_options.hpp"

namespace ommgps::cli {
namespace {

std::vector<OptionSpec> specs() {
  std::vector<OptionSpec> out = {
      {"obs", "OBS", "RINEX 2/3 observation file (plain, gzip or Hatanaka)"},
      {"nav", "NAV", "RINEX navigation file; the records of all files are merged", true},
      {"systems", "LIST", "systems to use, comma separated from G,R,E,C,J (default G; systems)"},
      {"elevation-mask", "DEG",
       "elevation mask at the a priori position (default 15; elevation_mask_deg)"},
      {"dtm", "DTM", "terrain raster for height aiding (heights orthometric unless --geoid 0)"},
      {"dtm-crs", "CRS", "CRS in which the DTM is queried, e.g. EPSG:27700 (needed with --dtm)"},
      {"geoid", "M", "geoid undulation N added to DTM heights (default 0: ellipsoidal DTM)"},
      {"antenna-height", "M", "antenna height above the DTM surface (default 0)"},
      {"sigma-h", "M", "standard deviation of the height aid (default 3; sigma_h_m)"},
      {"max-sats", "N",
       "keep only the N highest satellites after the mask (default all; max_satellites)"},
      {"validate", "", "chi-square and GDOP test of each epoch (the default; spp_validate=true)"},
      {"no-validate", "",
       "no chi-square or GDOP test: every solved epoch is ok (spp_validate=false)"},
      {"raim", "", "validation plus single-satellite exclusion (default off; raim_fde=true)"},
      {"no-iono", "", "no Klobuchar ionosphere correction (iono=false)"},
      {"no-tropo", "", "no Saastamoinen troposphere correction (tropo=false)"},
      {"out", "OUT.csv|OUT.gpkg",
       "one row per epoch: time,x,y,z,lat,lon,h,nsat,pdop,status,vx,vy,vz,clock_drift_mps "
       "(GPKG: layer 'spp')"},
  };
  for (auto& spec : parameterOptionSpecs()) out.push_back(std::move(spec));  // --config --param
  return out;
}

// Each solver flag is an alias of one registry parameter (`ommgps params`), applied after
// --config and before --param, so that a --param given beside its flag wins.
struct FlagAlias {
  const char* flag;
  const char* parameter;
  const char* value;  // nullptr: the flag's own value
};
const FlagAlias kAliases[] = {
    {"systems", "systems", nullptr},
    {"elevation-mask", "elevation_mask_deg", nullptr},
    {"max-sats", "max_satellites", nullptr},
    {"sigma-h", "sigma_h_m", nullptr},
    {"validate", "spp_validate", "true"},
    {"no-validate", "spp_validate", "false"},
    {"raim", "raim_fde", "true"},
    {"no-iono", "iono", "false"},
    {"no-tropo", "tropo", "false"},
};

io::RunParameters sppParameters(const CliArgs& args) {
  if (args.has("raim") && args.has("no-validate")) {
    throw UsageError("--raim needs the validation that --no-validate turns off");
  }
  io::RunParameters p;
  const io::ParameterRegistry registry;
  if (const auto config = args.get("config")) registry.applyConfig(p, *config);
  for (const auto& a : kAliases) {
    if (args.has(a.flag)) registry.set(p, a.parameter, a.value ? a.value : args.require(a.flag));
  }
  for (const auto& a : args.all("param")) registry.assign(p, a);
  // RAIM-FDE excludes a satellite when the validation fails, so it implies the validation.
  if (p.engine.spp.raim_fde) p.engine.spp.validate = true;
  return p;
}

// One row per epoch, to CSV or (by the .gpkg extension) a GeoPackage point layer in
// EPSG:4979 (lon, lat, ellipsoidal h); failed epochs keep their row, empty coordinates.
class EpochWriter {
 public:
  virtual ~EpochWriter() = default;
  virtual void add(const GpsTime& time, const gnss::SppSolution& s) = 0;
  virtual void finish() = 0;
};

class CsvEpochWriter : public EpochWriter {
 public:
  explicit CsvEpochWriter(const std::string& path) : path_(path), out_(path) {
    if (!out_) throw InputError(path, "cannot create the output file");
    out_ << "time,x,y,z,lat,lon,h,nsat,pdop,status,vx,vy,vz,clock_drift_mps\n";
  }
  void add(const GpsTime& time, const gnss::SppSolution& s) override {
    out_ << time.iso(3) << ',';
    if (s.ok()) {
      const Geodetic g = ecefToGeodetic(s.position);
      char buf[160];
      std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,%.9f,%.9f,%.4f,", s.position.x(),
                    s.position.y(), s.position.z(), g.lat * kRadToDeg, g.lon * kRadToDeg, g.h);
      out_ << buf;
    } else {
      out_ << ",,,,,,";
    }
    out_ << s.nsat << ',';
    if (s.ok() && std::isfinite(s.dop.pdop)) {
      out_ << std::fixed << std::setprecision(2) << s.dop.pdop;
    }
    out_ << ',' << gnss::statusText(s);
    for (const double v : {s.velocity.x(), s.velocity.y(), s.velocity.z(), s.clock_drift_mps}) {
      out_ << ',';
      if (std::isfinite(v)) out_ << std::fixed << std::setprecision(4) << v;
    }
    out_ << '\n';
  }
  void finish() override {
    out_.close();
    if (!out_) throw InputError(path_, "write failed");
  }

 private:
  std::string path_;
  std::ofstream out_;
};

class GpkgEpochWriter : public EpochWriter {
 public:
  explicit GpkgEpochWriter(const std::string& path) : writer_(path, "EPSG:4979") {
    using io::FieldType;
    layer_ = writer_.addLayer("spp", io::GeometryType::kPoint25D,
                              {{"time", FieldType::kTime},
                               {"x", FieldType::kReal},
                               {"y", FieldType::kReal},
                               {"z", FieldType::kReal},
                               {"lat", FieldType::kReal},
                               {"lon", FieldType::kReal},
                               {"h", FieldType::kReal},
                               {"nsat", FieldType::kInteger},
                               {"pdop", FieldType::kReal},
                               {"status", FieldType::kString},
                               {"vx", FieldType::kReal},
                               {"vy", FieldType::kReal},
                               {"vz", FieldType::kReal},
                               {"clock_drift_mps", FieldType::kReal}});
  }
  void add(const GpsTime& time, const gnss::SppSolution& s) override {
    const auto real = [&](double v) -> io::FieldValue {
      if (s.ok() && std::isfinite(v)) return v;
      return std::monostate{};
    };
    const Geodetic g = ecefToGeodetic(s.position);
    const Vec3 point =
        s.ok() ? Vec3(g.lon * kRadToDeg, g.lat * kRadToDeg, g.h) : Vec3::Constant(NAN);
    writer_.addPoint(layer_, point,
                     {time.iso(3), real(s.position.x()), real(s.position.y()), real(s.position.z()),
                      real(g.lat * kRadToDeg), real(g.lon * kRadToDeg), real(g.h),
                      static_cast<std::int64_t>(s.nsat), real(s.dop.pdop), gnss::statusText(s),
                      real(s.velocity.x()), real(s.velocity.y()), real(s.velocity.z()),
                      real(s.clock_drift_mps)});
  }
  void finish() override { writer_.commit(); }

 private:
  io::VectorWriter writer_;
  int layer_ = 0;
};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::unique_ptr<EpochWriter> epochWriter(const std::string& path) {
  if (endsWith(path, ".csv")) return std::make_unique<CsvEpochWriter>(path);
  if (endsWith(path, ".gpkg")) return std::make_unique<GpkgEpochWriter>(path);
  throw UsageError("--out: '" + path + "' must end in .csv or .gpkg");
}

int runSpp(int argc, char** argv) {
  const std::vector<OptionSpec> option_specs = specs();
  const CliArgs args(option_specs, argc, argv);
  if (args.helpRequested()) {
    std::cout << "Usage: ommgps spp --obs OBS --nav NAV [--nav NAV...] [--systems G,E,C,R]\n"
                 "       [--elevation-mask DEG] [--dtm DTM --dtm-crs CRS] [--antenna-height M]\n"
                 "       [--no-validate | --raim] [--config FILE] [--param NAME=VALUE...]\n"
                 "       --out OUT.csv|OUT.gpkg\n\n"
                 "Single point positioning per epoch (broadcast orbits, Klobuchar, Saastamoinen,\n"
                 "one receiver clock per system), height-aided where a DTM is given: the aid\n"
                 "point is the previous solution (the last DTM height found where the DTM has\n"
                 "none there). Times are ISO 8601 in the GPS time scale,\n"
                 "x,y,z ECEF m, lat,lon deg, h ellipsoidal m, vx,vy,vz ECEF m/s and\n"
                 "clock_drift_mps from the Doppler of the satellites used (empty without);\n"
                 "failed epochs keep their row with\n"
                 "empty coordinates and the status saying why. By default every epoch is\n"
                 "tested (chi-square and GDOP): a failing one has the status\n"
                 "'validation-failed: <test and values>'. Solver flags are aliases of the\n"
                 "parameters of 'ommgps params'.\n\n"
              << CliArgs::describe(option_specs);
    return 0;
  }
  const std::string out_path = args.require("out");
  const io::RunParameters params = sppParameters(args);
  pipeline::SppRunOptions options;
  options.spp = params.engine.spp;
  options.sigma_h_m = params.engine.height.sigma_h_m;
  options.navigation = args.all("nav");
  if (options.navigation.empty()) throw UsageError("missing required option '--nav'");
  if (args.has("dtm")) {
    options.dtm = args.require("dtm");
    options.dtm_crs = args.require("dtm-crs");
    options.geoid_m = args.number("geoid", options.geoid_m);
    options.antenna_height_m = args.number("antenna-height", options.antenna_height_m);
  }
  options.observations = args.require("obs");
  pipeline::SppRun run(options);
  const auto out = epochWriter(out_path);
  pipeline::SppRunSummary summary;
  {
    Progress line;
    long n = 0, solved = 0;
    summary = run.run([&](const GpsTime& t, const gnss::SppSolution& s) {
      out->add(t, s);
      solved += s.ok();
      if (++n % Progress::kCountStep == 0 && line.enabled()) {
        line.count(n, t.iso(0) + "  " + std::to_string(solved) + " solved");
      }
      return true;
    });
  }
  out->finish();
  for (const auto& w : summary.warnings) std::cerr << "warning: " << w << "\n";
  std::cerr << "ommgps spp: " << summary.solved << " of " << summary.epochs << " epochs solved -> "
            << out_path << "\n";
  return 0;
}

const CommandRegistrar kRegistered{{"spp", "single point positioning per epoch", runSpp}};

}  // namespace
}  // namespace ommgps::cli
