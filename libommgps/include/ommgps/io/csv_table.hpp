#pragma once
// A streaming reader of delimited text with a header row, for the trip inputs (odometer,
// beacons, truth, fixes). It keeps line numbers so every complaint can name file and line.

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::io {

class CsvTable {
 public:
  // Opens the file and reads the header row. The delimiter (',', ';' or tab) is taken from
  // the header. Throws InputError if the file cannot be read or has no header.
  explicit CsvTable(std::string path);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  // Column index by name (case-insensitive, surrounding blanks ignored), or nullopt.
  std::optional<size_t> find(std::string_view name) const;
  // Column index by name; InputError naming the file and the expected columns if absent.
  size_t require(std::string_view name, std::string_view expected_columns) const;

  // Advances to the next non-blank data row; false at the end of the file.
  bool next();
  long line() const { return line_; }
  // The share of the file's bytes read so far (0 to 1; 0 for an empty or unsized file), for
  // a progress bar that needs no second pass over the file.
  double fractionRead() const;
  const std::string& field(size_t column) const;

  // Field conversions that throw InputError naming file, line and column on bad text.
  double number(size_t column) const;
  std::optional<double> optionalNumber(size_t column) const;  // blank -> nullopt
  GpsTime time(size_t column) const;

 private:
  [[noreturn]] void fail(size_t column, const std::string& expected) const;

  std::string path_;
  std::ifstream in_;
  char delimiter_ = ',';
  std::vector<std::string> header_;
  std::string line_text_;            // the current line, its storage reused
  std::vector<std::string> fields_;  // [0, field_count_): the current row, storage reused
  size_t field_count_ = 0;
  long line_ = 0;
  std::uintmax_t bytes_read_ = 0, file_bytes_ = 0;
};

}  // namespace ommgps::io
