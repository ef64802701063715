#include "ommgps/io/truth_csv_writer.hpp"

#include <cstdio>

#include "ommgps/io/trip_csv_columns.hpp"
#include "text_file.hpp"

namespace ommgps::io {

void writeTruthCsv(const std::string& path, const std::vector<TruthRow>& rows) {
  using namespace trip_csv;
  std::string text = std::string(kTime) + "," + kX + "," + kY + "," + kZ + "," + kChainage + "," +
                     kSpeed + "," + kOdometerScale + "," + kAntennaEcef[0] + "," + kAntennaEcef[1] +
                     "," + kAntennaEcef[2] + "\n";
  for (const auto& r : rows) {
    char fields[240];
    const Vec3& e = r.antenna_ecef;
    std::snprintf(fields, sizeof fields, ",%.3f,%.3f,%.3f,%.3f,%.3f,%.6f,%.3f,%.3f,%.3f\n",
                  r.position.x(), r.position.y(), r.position.z(), r.chainage_m, r.speed_mps,
                  r.odometer_scale, e.x(), e.y(), e.z());
    text += r.time.iso() + fields;
  }
  writeTextFile(path, text, "truth CSV");
}

}  // namespace ommgps::io
