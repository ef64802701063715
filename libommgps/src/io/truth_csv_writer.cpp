#include "ommgps/io/truth_csv_writer.hpp"

#include <cstdio>

#include "ommgps/io/trip_csv_columns.hpp"
#include "text_file.hpp"

namespace ommgps::io {

void writeTruthCsv(const std::string& path, const std::vector<TruthRow>& rows) {
  using namespace trip_csv;
  std::string text = std::string(kTime) + "," + kX + "," + kY + "," + kZ + "," + kChainage + "," +
                     kSpeed + "," + kOdometerScale + "\n";
  for (const auto& r : rows) {
    char fields[160];
    std::snprintf(fields, sizeof fields, ",%.3f,%.3f,%.3f,%.3f,%.3f,%.6f\n", r.position.x(),
                  r.position.y(), r.position.z(), r.chainage_m, r.speed_mps, r.odometer_scale);
    text += r.time.iso() + fields;
  }
  writeTextFile(path, text, "truth CSV");
}

}  // namespace ommgps::io
