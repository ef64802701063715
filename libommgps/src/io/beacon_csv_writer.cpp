#include "ommgps/io/beacon_csv_writer.hpp"

#include <cstdio>

#include "ommgps/io/trip_csv_columns.hpp"
#include "text_file.hpp"

namespace ommgps::io {

void writeBeaconCsv(const std::string& path, const std::vector<BeaconRow>& rows) {
  using namespace trip_csv;
  std::string text = std::string(kId) + "," + kTime + "," + kX + "," + kY + "\n";
  for (const auto& r : rows) {
    char xy[64];
    std::snprintf(xy, sizeof xy, ",%.3f,%.3f\n", r.position.x(), r.position.y());
    text += r.id + "," + r.time.iso() + xy;
  }
  writeTextFile(path, text, "beacon CSV");
}

}  // namespace ommgps::io
