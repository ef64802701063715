#include "ommgps/io/odometer_csv_writer.hpp"

#include <string>

#include "ommgps/io/trip_csv_columns.hpp"
#include "text_file.hpp"

namespace ommgps::io {

void writeOdometerCsv(const std::string& path, const std::vector<OdometerCountRow>& rows) {
  std::string text = std::string(trip_csv::kTime) + "," + trip_csv::kCount + "\n";
  for (const auto& r : rows) text += r.time.iso() + "," + std::to_string(r.count) + "\n";
  writeTextFile(path, text, "odometer CSV");
}

}  // namespace ommgps::io
