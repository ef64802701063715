#pragma once
// The coordinate chain of ALGORITHMS.md section 1.1: WGS84 ECEF (EPSG:4978) <-> the route's
// projected grid (E, N) plus WGS84 ellipsoidal height h, and the geoid separation N_g
// (h = H + N_g) that turns h into the orthometric height H of the DTM.
//
// The horizontal step is PROJ's best operation from WGS84 to the grid (e.g. OSTN15 where its
// grid is found, else OS's Helmert for EPSG:27700). It is done in 2D: the ellipsoidal height
// passes through unchanged, so toEcef and fromEcef are exact inverses (round trip << 1 mm);
// a Helmert's dependence of the horizontal position on height is ~0.2 mm per 50 m and ignored.
//
// One object per thread (each owns its PROJ context).

#include <memory>
#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"

namespace ommgps::geo {

struct GeoidModel {
  enum class Kind {
    kAuto,      // the CRS's own vertical datum if compound, else EGM96 (egm96_15.gtx)
    kGrid,      // a geoid grid: a file name on PROJ's search path, or a path
    kConstant,  // constant_m everywhere
    kNone       // N_g = 0: "orthometric" heights are ellipsoidal
  };
  Kind kind = Kind::kAuto;
  std::string grid;          // for kGrid, e.g. "uk_os_OSGM15_GB.tif"
  double constant_m = 46.0;  // m, N_g for kConstant and the fallback where no geoid is found
                             // (central London) [R] §1.1 geoid_constant_m

  // "auto", "none", a number (metres), else a grid name or path.
  static GeoidModel parse(const std::string& text);
};

struct FramesOptions {
  GeoidModel geoid;
  std::vector<std::string> search_paths;  // folders PROJ searches first for grids
};

struct GridPoint {
  Vec2 en;               // m, in the route CRS
  double h_ellipsoidal;  // m, WGS84
};

class Frames {
 public:
  // crs: the route's projected CRS (anything PROJ reads; compound with a vertical datum is
  // allowed). A geographic or unknown CRS is an InputError.
  explicit Frames(const std::string& crs, FramesOptions options = {});
  ~Frames();
  Frames(Frames&&) noexcept;
  Frames& operator=(Frames&&) noexcept;

  Vec3 toEcef(const Vec2& en, double h_ellipsoidal) const;
  GridPoint fromEcef(const Vec3& ecef) const;
  // WGS84 latitude/longitude (rad) of a grid point, with h = h_ellipsoidal.
  Geodetic geodetic(const Vec2& en, double h_ellipsoidal = 0.0) const;
  Vec2 toGrid(const Geodetic& wgs84) const;

  // N_g at a grid point (m, h = H + N_g). Where the geoid grid does not cover the point,
  // the constant fallback with a warning.
  double geoidSeparation(const Vec2& en) const;
  double orthometricHeight(const Vec2& en, double h_ellipsoidal) const {
    return h_ellipsoidal - geoidSeparation(en);
  }
  double ellipsoidalHeight(const Vec2& en, double h_orthometric) const {
    return h_orthometric + geoidSeparation(en);
  }
  // WGS84 latitude, longitude and ellipsoidal height of a grid point at orthometric height
  // H: ellipsoidalHeight and geodetic with one grid-to-WGS84 conversion instead of two.
  Geodetic geodeticAtOrthometric(const Vec2& en, double h_orthometric) const;

  const std::string& crsName() const;
  const std::string& crsWkt() const;
  // e.g. "OSGM15 grid uk_os_OSGM15_GB.tif", "constant 46.000 m (fallback)".
  const std::string& geoidDescription() const;
  // PROJ's name of the WGS84 -> grid operation, e.g. "OSGB36 to WGS 84 (6) + British National
  // Grid".
  std::string horizontalOperation() const;
  // Everything the caller should tell the user: missing grids, fallbacks, ballpark datums.
  std::vector<std::string> warnings() const;

 private:
  double separationAt(const Geodetic& wgs84) const;  // with a geoid model

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::geo
