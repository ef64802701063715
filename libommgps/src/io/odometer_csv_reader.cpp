#include "ommgps/io/odometer_csv_reader.hpp"

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/time_order.hpp"

namespace ommgps::io {
namespace {
constexpr const char* kExpected = "time and distance_m (metres) or count (pulses)";
}

OdometerCsvReader::OdometerCsvReader(const std::string& path) : table_(path) {
  time_col_ = table_.require("time", kExpected);
  if (const auto metres = table_.find("distance_m")) {
    value_col_ = *metres;
  } else if (const auto count = table_.find("count")) {
    value_col_ = *count;
    unit_ = Unit::Pulses;
  } else {
    table_.require("distance_m", kExpected);  // throws, naming what was expected
  }
}

bool OdometerCsvReader::next(OdometerReading& out) {
  while (table_.next()) {
    const GpsTime t = table_.time(time_col_);
    if (!acceptNextTime(table_, t, last_, defects_)) continue;
    out.time = t;
    out.value = table_.number(value_col_);
    out.line = table_.line();
    return true;
  }
  return false;
}

}  // namespace ommgps::io
