#pragma once
// Coordinate reference systems through PROJ: what a CRS is, the UTM zone for a place, and a
// point transformation between two CRSs (or along an explicit PROJ pipeline).
//
// Axis order is always "GIS order": longitude/easting first, latitude/northing second, in
// degrees for geographic CRSs and metres otherwise (PROJ's normalisation for visualisation).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"

namespace ommgps::geo {

enum class CrsKind { kGeographic, kProjected, kGeocentric, kCompound, kVertical, kOther };

struct CrsInfo {
  CrsKind kind = CrsKind::kOther;
  std::string name;                      // PROJ's name, e.g. "OSGB36 / British National Grid"
  std::string id;                        // "EPSG:27700" where PROJ knows one, else empty
  std::string wkt;                       // WKT2:2019, for writing outputs
  CrsKind horizontal = CrsKind::kOther;  // of the horizontal part (the CRS itself if not compound)
  std::string horizontal_wkt;            // WKT of that horizontal part
  // WGS84 longitude, latitude (degrees) of the middle of its area of use; (0, 0) if unknown.
  Vec2 area_centre{0.0, 0.0};
  // Its area of use, WGS84 degrees: west, south, east, north (east < west across the
  // antimeridian); nullopt if PROJ gives none.
  std::optional<std::array<double, 4>> area_of_use;
};

// Throws InputError("CRS '<text>'", ...) when PROJ does not know the CRS. `text` is anything
// PROJ reads: "EPSG:27700", WKT, PROJJSON, a PROJ string.
CrsInfo describeCrs(const std::string& text);

// The WGS84 UTM zone EPSG code (326zz north, 327zz south) containing a point, in degrees.
int utmEpsg(double lon_deg, double lat_deg);
// "EPSG:32630 (WGS 84 / UTM zone 30N)".
std::string utmDescription(int epsg);

class CrsTransform {
 public:
  // from -> to, PROJ's best operation available here (grids on the search path).
  // search_paths are extra folders PROJ looks in first (geoid and datum grids).
  CrsTransform(const std::string& from, const std::string& to,
               const std::vector<std::string>& search_paths = {});
  // An explicit PROJ operation, e.g. "+proj=helmert +x=... +convention=position_vector".
  static CrsTransform pipeline(const std::string& operation,
                               const std::vector<std::string>& search_paths = {});
  ~CrsTransform();
  CrsTransform(CrsTransform&&) noexcept;
  CrsTransform& operator=(CrsTransform&&) noexcept;

  // nullopt where PROJ fails (outside the operation's domain, missing grid).
  std::optional<Vec3> forward(const Vec3& p) const;
  std::optional<Vec3> inverse(const Vec3& p) const;
  std::optional<Vec2> forward(const Vec2& p) const;
  std::optional<Vec2> inverse(const Vec2& p) const;

  // The name of the operation PROJ used for the last point (e.g. "OSGB36 to WGS 84 (6)"),
  // and whether it was a "ballpark" one (no datum shift known: metres of error).
  std::string lastOperation() const;
  bool lastOperationIsBallpark() const;

 private:
  struct Impl;
  explicit CrsTransform(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::geo
