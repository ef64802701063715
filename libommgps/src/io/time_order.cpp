#include "ommgps/io/time_order.hpp"

#include "ommgps/core/input_error.hpp"

namespace ommgps::io {

bool acceptNextTime(const CsvTable& table, const GpsTime& t, std::optional<GpsTime>& last,
                    DefectTally& defects) {
  if (last && t == *last) {
    defects.add("repeated time", table.line());
    return false;
  }
  if (last && t < *last) {
    throw InputError(table.path(), table.line(),
                     "time " + t.iso() + " is before the previous row's " + last->iso() +
                         ": expected rows in increasing time");
  }
  last = t;
  return true;
}

}  // namespace ommgps::io
