#include "ommgps/io/truth_csv_reader.hpp"

#include "ommgps/io/time_order.hpp"

namespace ommgps::io {
namespace {
constexpr const char* kExpected = "time,x,y[,z] (route CRS)";
}

TruthCsvReader::TruthCsvReader(const std::string& path)
    : table_(path),
      time_col_(table_.require("time", kExpected)),
      x_col_(table_.require("x", kExpected)),
      y_col_(table_.require("y", kExpected)),
      z_col_(table_.find("z")) {}

bool TruthCsvReader::next(TruthSample& out) {
  while (table_.next()) {
    const GpsTime t = table_.time(time_col_);
    if (!acceptNextTime(table_, t, last_, defects_)) continue;
    out.time = t;
    out.position = {table_.number(x_col_), table_.number(y_col_)};
    out.z = z_col_ ? table_.optionalNumber(*z_col_) : std::nullopt;
    out.line = table_.line();
    return true;
  }
  return false;
}

}  // namespace ommgps::io
