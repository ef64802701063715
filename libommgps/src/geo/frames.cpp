#include "ommgps/geo/frames.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"

namespace ommgps::geo {
namespace {
constexpr const char* kWgs84LonLat = "EPSG:4326";
constexpr const char* kWgs84LonLatH = "EPSG:4979";
// EGM96 as Debian's proj-data and PROJ-data name it: the global fallback of kAuto.
const char* const kGlobalGeoids[] = {"egm96_15.gtx", "us_nga_egm96_15.tif"};

// N_g = grid value: vgridshift's forward step adds multiplier x grid value to z.
std::string geoidPipeline(const std::string& grid) {
  return "+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad +step +proj=vgridshift "
         "+grids=" +
         grid + " +multiplier=1 +step +proj=unitconvert +xy_in=rad +xy_out=deg";
}

// The last result of a conversion, kept because the engine converts the same point twice in
// a row: this epoch's Ref' for the corrections, then as the next epoch's height aid.
template <class Key, class Value>
class LastResult {
 public:
  template <class Compute>
  const Value& get(const Key& key, Compute&& compute) {
    if (!key_ || *key_ != key) {
      key_.reset();
      value_ = compute();  // may throw: then nothing is kept
      key_ = key;
    }
    return value_;
  }

 private:
  std::optional<Key> key_;
  Value value_{};
};

std::string metres(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", v);
  return text;
}
}  // namespace

GeoidModel GeoidModel::parse(const std::string& text) {
  GeoidModel m;
  if (text.empty() || text == "auto") return m;
  if (text == "none") {
    m.kind = Kind::kNone;
    return m;
  }
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() && *end == '\0') {
    m.kind = Kind::kConstant;
    m.constant_m = v;
  } else {
    m.kind = Kind::kGrid;
    m.grid = text;
  }
  return m;
}

struct Frames::Impl {
  CrsInfo crs;
  std::optional<CrsTransform> horizontal;  // WGS84 lon/lat <-> grid E/N
  std::optional<CrsTransform> geoid;       // WGS84 lon/lat/h=0 -> z = N_g, or -> H = -N_g
  bool geoid_gives_height = false;         // geoid maps to the compound CRS (z = H)
  double constant = 0.0;                   // N_g where `geoid` is absent or fails
  std::string geoid_description;
  std::vector<std::string> warnings;
  mutable std::size_t geoid_misses = 0;
  mutable LastResult<Vec2, Vec2> last_lonlat;        // grid E/N -> WGS84 lon/lat (deg)
  mutable LastResult<Vec2, double> last_separation;  // WGS84 lon/lat (rad) -> N_g

  Vec2 lonLat(const Vec2& en) const;
  double separation(const Geodetic& g) const;

  void useConstant(double n, const std::string& why) {
    geoid.reset();
    constant = n;
    geoid_description = "constant " + metres(n) + why;
  }

  // Tries a geoid grid; false (with a warning) if PROJ cannot open it.
  bool tryGrid(const std::string& grid, const FramesOptions& o) {
    const std::string name =
        std::filesystem::exists(grid) ? std::filesystem::absolute(grid).string() : grid;
    try {
      geoid.emplace(CrsTransform::pipeline(geoidPipeline(name), o.search_paths));
      geoid_description = "geoid grid " + grid;
      return true;
    } catch (const InputError&) {
      return false;
    }
  }

  void chooseGeoid(const FramesOptions& o) {
    const GeoidModel& g = o.geoid;
    constant = g.constant_m;  // also where a grid does not cover a point
    const std::string fallback = " (fallback, geoid_constant_m)";
    switch (g.kind) {
      case GeoidModel::Kind::kNone:
        useConstant(0.0, " (none: heights stay ellipsoidal)");
        return;
      case GeoidModel::Kind::kConstant:
        useConstant(g.constant_m, "");
        return;
      case GeoidModel::Kind::kGrid:
        if (tryGrid(g.grid, o)) return;
        warnings.push_back("geoid grid '" + g.grid +
                           "' not found on PROJ's search path; using N = " + metres(g.constant_m));
        useConstant(g.constant_m, fallback);
        return;
      case GeoidModel::Kind::kAuto:
        if (crs.kind == CrsKind::kCompound) {
          if (tryCompound(o)) return;
        } else {
          for (const char* grid : kGlobalGeoids) {
            if (tryGrid(grid, o)) return;
          }
          warnings.push_back("no EGM96 grid (egm96_15.gtx) on PROJ's search path");
        }
        warnings.back() += "; using N = " + metres(g.constant_m);
        useConstant(g.constant_m, fallback);
        return;
    }
  }

  // The compound CRS's own vertical datum; false (with a warning) where PROJ only has a
  // ballpark (N = 0) transformation, i.e. its geoid grid is missing.
  bool tryCompound(const FramesOptions& o) {
    geoid.emplace(kWgs84LonLatH, crs.wkt, o.search_paths);
    geoid_gives_height = true;
    const Vec2& c = crs.area_centre;
    const auto probe = geoid->forward(Vec3(c.x(), c.y(), 0.0));
    if (probe && !geoid->lastOperationIsBallpark()) {
      geoid_description = "vertical datum of the CRS: " + geoid->lastOperation();
      return true;
    }
    warnings.push_back("PROJ has no geoid model for the vertical datum of '" + crs.name +
                       "' (its grid is missing)");
    geoid_gives_height = false;
    return false;
  }
};

Frames::Frames(const std::string& crs, FramesOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.crs = describeCrs(crs);
  if (m.crs.horizontal == CrsKind::kGeographic) {
    throw InputError("CRS '" + m.crs.name + "'",
                     "is geographic (degrees); the route needs a projected CRS in metres, e.g. "
                     "its UTM zone (EPSG:326zz north, EPSG:327zz south, or --crs utm)");
  }
  if (m.crs.horizontal != CrsKind::kProjected) {
    throw InputError("CRS '" + m.crs.name + "'", "is not a projected CRS (easting, northing)");
  }
  m.horizontal.emplace(kWgs84LonLat, m.crs.horizontal_wkt, options.search_paths);
  if (m.horizontal->forward(m.crs.area_centre) && m.horizontal->lastOperationIsBallpark()) {
    m.warnings.push_back("PROJ knows no datum transformation from WGS84 to '" + m.crs.name +
                         "': positions may be off by metres");
  }
  m.chooseGeoid(options);
}

Frames::~Frames() = default;
Frames::Frames(Frames&&) noexcept = default;
Frames& Frames::operator=(Frames&&) noexcept = default;

Vec2 Frames::Impl::lonLat(const Vec2& en) const {
  const CrsTransform& t = *horizontal;
  auto ll = t.inverse(en);
  // PROJ inverts a Helmert to first order only (~1 mm off at the Earth's radius): one
  // fixed-point step makes this the exact inverse of toGrid, so round trips close.
  const auto en0 = ll ? t.forward(*ll) : std::nullopt;
  const auto back = en0 ? t.inverse(*en0) : std::nullopt;
  if (back) *ll += *ll - *back;
  if (!ll) {
    throw std::domain_error("grid point (" + std::to_string(en.x()) + ", " +
                            std::to_string(en.y()) + ") is outside the domain of " + crs.name);
  }
  return *ll;
}

Geodetic Frames::geodetic(const Vec2& en, double h_ellipsoidal) const {
  const Vec2& ll = impl_->last_lonlat.get(en, [&] { return impl_->lonLat(en); });
  return {ll.y() * kDegToRad, ll.x() * kDegToRad, h_ellipsoidal};
}

Vec2 Frames::toGrid(const Geodetic& g) const {
  const auto en = impl_->horizontal->forward(Vec2(g.lon * kRadToDeg, g.lat * kRadToDeg));
  if (!en) {
    throw std::domain_error("latitude " + std::to_string(g.lat * kRadToDeg) + ", longitude " +
                            std::to_string(g.lon * kRadToDeg) + " is outside the domain of " +
                            impl_->crs.name);
  }
  return *en;
}

Vec3 Frames::toEcef(const Vec2& en, double h_ellipsoidal) const {
  return geodeticToEcef(geodetic(en, h_ellipsoidal));
}

GridPoint Frames::fromEcef(const Vec3& ecef) const {
  const Geodetic g = ecefToGeodetic(ecef);
  return {toGrid(g), g.h};
}

double Frames::geoidSeparation(const Vec2& en) const {
  return impl_->geoid ? separationAt(geodetic(en)) : impl_->constant;
}

Geodetic Frames::geodeticAtOrthometric(const Vec2& en, double h_orthometric) const {
  Geodetic g = geodetic(en);
  g.h = h_orthometric + (impl_->geoid ? separationAt(g) : impl_->constant);
  return g;
}

double Frames::separationAt(const Geodetic& g) const {
  const Impl& m = *impl_;
  return m.last_separation.get(Vec2(g.lon, g.lat), [&] { return m.separation(g); });
}

double Frames::Impl::separation(const Geodetic& g) const {
  const auto out = geoid->forward(Vec3(g.lon * kRadToDeg, g.lat * kRadToDeg, 0.0));
  if (!out || (geoid_gives_height && geoid->lastOperationIsBallpark())) {
    ++geoid_misses;
    return constant;
  }
  return geoid_gives_height ? -out->z() : out->z();
}

const std::string& Frames::crsName() const {
  return impl_->crs.name;
}
const std::string& Frames::crsWkt() const {
  return impl_->crs.wkt;
}
const std::string& Frames::geoidDescription() const {
  return impl_->geoid_description;
}
std::string Frames::horizontalOperation() const {
  return impl_->horizontal->lastOperation();
}

std::vector<std::string> Frames::warnings() const {
  std::vector<std::string> all = impl_->warnings;
  if (impl_->geoid_misses > 0) {
    all.push_back(std::to_string(impl_->geoid_misses) + " point(s) outside " +
                  impl_->geoid_description + "; used N = " + metres(impl_->constant));
  }
  return all;
}

}  // namespace ommgps::geo
