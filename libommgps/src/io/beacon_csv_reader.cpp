#include "ommgps/io/beacon_csv_reader.hpp"

#include <set>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/csv_table.hpp"

namespace ommgps::io {

std::vector<BeaconDetection> readBeaconCsv(const std::string& path) {
  constexpr const char* kExpected = "id,time,x,y (x, y in the route's CRS)";
  CsvTable table(path);
  const size_t id = table.require("id", kExpected), time = table.require("time", kExpected),
               x = table.require("x", kExpected), y = table.require("y", kExpected);
  std::vector<BeaconDetection> out;
  std::set<std::string> ids;
  while (table.next()) {
    BeaconDetection b{
        table.field(id), table.time(time), {table.number(x), table.number(y)}, table.line()};
    if (b.id.empty()) throw InputError(path, table.line(), "column 'id': expected a beacon id");
    if (!ids.insert(b.id).second) {
      throw InputError(path, table.line(), "beacon id '" + b.id + "' appears twice");
    }
    out.push_back(std::move(b));
  }
  if (out.empty()) throw InputError(path, "no beacon rows after the header");
  return out;
}

}  // namespace ommgps::io
