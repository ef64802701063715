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
#include "ommgps/io/vector_writer.hpp"
#include "ommgps/pipeline/spp_run.hpp"

namespace ommgps::cli {
namespace {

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
    {"out", "OUT.csv|OUT.gpkg",
     "one row per epoch: time,x,y,z,lat,lon,h,nsat,pdop,status (GPKG: layer 'spp')"},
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
    out_ << "time,x,y,z,lat,lon,h,nsat,pdop,status\n";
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
    out_ << ',' << gnss::toString(s.status) << '\n';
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
                               {"status", FieldType::kString}});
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
                      static_cast<std::int64_t>(s.nsat), real(s.dop.pdop),
                      std::string(gnss::toString(s.status))});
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
  const CliArgs args(kSpecs, argc, argv);
  if (args.helpRequested()) {
    std::cout << "Usage: ommgps spp --obs OBS --nav NAV [--nav NAV...] [--systems G,E,C,R]\n"
                 "       [--elevation-mask DEG] [--dtm DTM --dtm-crs CRS] [--antenna-height M]\n"
                 "       --out OUT.csv|OUT.gpkg\n\n"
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
  pipeline::SppRunOptions options;
  options.spp = sppOptions(args);
  options.navigation = args.all("nav");
  if (options.navigation.empty()) throw UsageError("missing required option '--nav'");
  if (args.has("dtm")) {
    options.dtm = args.require("dtm");
    options.dtm_crs = args.require("dtm-crs");
    options.geoid_m = args.number("geoid", options.geoid_m);
    options.antenna_height_m = args.number("antenna-height", options.antenna_height_m);
  }
  options.sigma_h_m = args.number("sigma-h", options.sigma_h_m);
  options.observations = args.require("obs");
  pipeline::SppRun run(options);
  const auto out = epochWriter(out_path);
  const pipeline::SppRunSummary summary =
      run.run([&](const GpsTime& t, const gnss::SppSolution& s) {
        out->add(t, s);
        return true;
      });
  out->finish();
  std::cerr << "ommgps spp: " << summary.solved << " of " << summary.epochs << " epochs solved -> "
            << out_path << "\n";
  return 0;
}

const CommandRegistrar kRegistered{{"spp", "single point positioning per epoch", runSpp}};

}  // namespace
}  // namespace ommgps::cli
