#include "trip_cut.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "ommgps/simulation/trip_simulator.hpp"

namespace ommgps::bench {
namespace fs = std::filesystem;
namespace {

std::ifstream openIn(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return in;
}

// "> 2024 03 12 09 00  0.0000000  0  9": the epoch line of a RINEX 3 observation record.
GpsTime epochTime(const std::string& line) {
  CalendarTime c{};
  if (std::sscanf(line.c_str(), "> %d %d %d %d %d %lf", &c.year, &c.month, &c.day, &c.hour,
                  &c.minute, &c.second) != 6) {
    throw std::runtime_error("not a RINEX 3 epoch line: " + line);
  }
  return GpsTime::fromCalendar(c);
}

long cutObservations(const fs::path& from, const fs::path& to, const GpsTime& start,
                     const GpsTime& end) {
  std::ifstream in = openIn(from);
  std::ofstream out(to);
  std::string line;
  while (std::getline(in, line)) {
    out << line << '\n';
    if (line.find("END OF HEADER") != std::string::npos) break;
  }
  long epochs = 0;
  bool keep = false;  // the records of an epoch in the window
  while (std::getline(in, line)) {
    if (line.rfind("> ", 0) == 0) {
      const GpsTime t = epochTime(line);
      if (t >= end) break;
      keep = t >= start;
      epochs += keep;
    }
    if (keep) out << line << '\n';
  }
  return epochs;
}

// Column `column` (0-based) of a CSV row; empty where the row has fewer.
std::string field(const std::string& row, int column) {
  std::size_t begin = 0;
  for (int i = 0; i < column && begin != std::string::npos; ++i) {
    begin = row.find(',', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos) return "";
  return row.substr(begin, row.find(',', begin) - begin);
}

// The header and the rows in [start, end) of a CSV whose column `time_column` is an ISO time.
// Returns the number of rows kept.
long cutCsv(const fs::path& from, const fs::path& to, int time_column, const GpsTime& start,
            const GpsTime& end) {
  std::ifstream in = openIn(from);
  std::ofstream out(to);
  std::string line;
  if (std::getline(in, line)) out << line << '\n';
  long rows = 0;
  while (std::getline(in, line)) {
    const auto t = GpsTime::parseIso(field(line, time_column));
    if (!t) throw std::runtime_error(from.string() + ": no time in row '" + line + "'");
    if (*t >= start && *t < end) {
      out << line << '\n';
      ++rows;
    }
  }
  return rows;
}

}  // namespace

CutCounts cutTrip(const fs::path& from, const fs::path& to, GpsTime start, GpsTime end) {
  using sim::TripFiles;
  fs::create_directories(to);
  cutCsv(from / TripFiles::kOdometer, to / TripFiles::kOdometer, 0, start, end);
  cutCsv(from / TripFiles::kTruth, to / TripFiles::kTruth, 0, start, end);
  CutCounts n;
  n.beacons = cutCsv(from / TripFiles::kBeacons, to / TripFiles::kBeacons, 1, start, end);
  n.epochs =
      cutObservations(from / TripFiles::kObservations, to / TripFiles::kObservations, start, end);
  return n;
}

}  // namespace ommgps::bench
