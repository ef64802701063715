#include "ommgps/io/fix_csv_reader.hpp"

#include <cmath>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/io/time_order.hpp"

namespace ommgps::io {
namespace {
constexpr const char* kExpected = "time,lat,lon (degrees) and optionally h,nsat,pdop,hdop";
}

FixCsvReader::FixCsvReader(const std::string& path)
    : table_(path),
      time_col_(table_.require("time", kExpected)),
      lat_col_(table_.require("lat", kExpected)),
      lon_col_(table_.require("lon", kExpected)),
      h_col_(table_.find("h")),
      nsat_col_(table_.find("nsat")),
      pdop_col_(table_.find("pdop")),
      hdop_col_(table_.find("hdop")) {}

bool FixCsvReader::next(gnss::PositionFix& out) {
  while (table_.next()) {
    if (table_.field(lat_col_).empty() || table_.field(lon_col_).empty()) {
      defects_.add("row without a position", table_.line());
      continue;
    }
    const GpsTime t = table_.time(time_col_);
    if (!acceptNextTime(table_, t, last_, defects_)) continue;
    const double lat = table_.number(lat_col_), lon = table_.number(lon_col_);
    if (std::fabs(lat) > 90.0 || std::fabs(lon) > 360.0) {
      throw InputError(table_.path(), table_.line(),
                       "lat/lon out of range: expected degrees, lat within +-90");
    }
    out.time = t;
    out.lat = lat * kDegToRad;
    out.lon = lon * kDegToRad;
    out.height = h_col_ ? table_.optionalNumber(*h_col_) : std::nullopt;
    const auto nsat = nsat_col_ ? table_.optionalNumber(*nsat_col_) : std::nullopt;
    if (nsat && !(*nsat >= 0.0 && *nsat < 1000.0)) {  // checked before the cast to int
      throw InputError(table_.path(), table_.line(),
                       "column '" + table_.header()[*nsat_col_] +
                           "': expected a satellite count from 0 to 999, found '" +
                           table_.field(*nsat_col_) + "'");
    }
    out.nsat = nsat ? static_cast<int>(*nsat) : -1;
    out.pdop =
        (pdop_col_ ? table_.optionalNumber(*pdop_col_) : std::nullopt).value_or(std::nan(""));
    out.hdop =
        (hdop_col_ ? table_.optionalNumber(*hdop_col_) : std::nullopt).value_or(std::nan(""));
    out.line = table_.line();
    return true;
  }
  return false;
}

}  // namespace ommgps::io
