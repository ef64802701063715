#include "ommgps/pipeline/trip_list.hpp"

#include <filesystem>
#include <sstream>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/csv_table.hpp"

namespace ommgps::pipeline {
namespace {

constexpr char kExpected[] =
    "obs or fixes, out (and optionally odometer, id, nav, route, shape_id, dtm, "
    "pulses_per_metre, fix_time_field, beacons, truth, report)";

// The current row's columns by name; paths resolved against the list's folder, empty when
// blank or absent.
class Row {
 public:
  Row(const io::CsvTable& t, const std::filesystem::path& folder) : t_(t), folder_(folder) {}
  std::string text(const char* column) const {
    const auto c = t_.find(column);
    return c ? t_.field(*c) : std::string();
  }
  std::string path(const char* column) const { return resolved(text(column)); }
  std::string required(const char* column) const {
    const std::string p = path(column);
    if (p.empty()) throw InputError(t_.path(), t_.line(), std::string("no ") + column + " given");
    return p;
  }
  std::vector<std::string> paths(const char* column) const {  // separated by '|'
    std::vector<std::string> out;
    std::istringstream all(text(column));
    for (std::string p; std::getline(all, p, '|');) {
      if (!p.empty()) out.push_back(resolved(p));
    }
    return out;
  }

 private:
  std::string resolved(const std::string& p) const {
    if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
    return (folder_ / p).string();
  }
  const io::CsvTable& t_;
  std::filesystem::path folder_;
};

TripListEntry entryOf(const io::CsvTable& t, const Row& row) {
  TripListEntry e;
  e.line = t.line();
  e.id = row.text("id");
  if (e.id.empty()) e.id = "line " + std::to_string(t.line());
  e.route = row.path("route");
  e.shape_id = row.text("shape_id");
  e.dtm = row.path("dtm");
  e.navigation = row.paths("nav");
  TripStreams& s = e.run.streams;
  s.observations = row.path("obs");
  s.fixes = row.path("fixes");
  if (s.observations.empty() == s.fixes.empty()) {
    throw InputError(t.path(), t.line(), "give either obs or fixes, not both or neither");
  }
  if (const std::string f = row.text("fix_time_field"); !f.empty()) s.fix_time_field = f;
  s.odometer = row.path("odometer");  // the paper's loop needs it; the trip's run says so
  if (const auto c = t.find("pulses_per_metre"))
    s.pulses_per_metre = t.optionalNumber(*c).value_or(0.0);
  e.run.output = row.required("out");
  e.run.beacons = row.path("beacons");
  e.run.truth = row.path("truth");
  e.report = row.path("report");
  return e;
}

}  // namespace

std::vector<TripListEntry> readTripList(const std::string& path) {
  io::CsvTable t(path);
  if (!t.find("out") || !(t.find("obs") || t.find("fixes"))) {
    throw InputError(path, 1, std::string("expected the columns ") + kExpected);
  }
  const Row row(t, std::filesystem::path(path).parent_path());
  std::vector<TripListEntry> trips;
  while (t.next()) trips.push_back(entryOf(t, row));
  if (trips.empty()) throw InputError(path, "no trip rows after the header");
  return trips;
}

}  // namespace ommgps::pipeline
