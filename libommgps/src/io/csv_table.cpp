#include "ommgps/io/csv_table.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "ommgps/core/input_error.hpp"

namespace ommgps::io {
namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

bool sameName(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// Splits one line; double quotes protect delimiters and "" is a literal quote.
std::vector<std::string> split(const std::string& line, char delimiter) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == delimiter) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

bool blank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

}  // namespace

CsvTable::CsvTable(std::string path) : path_(std::move(path)), in_(path_, std::ios::binary) {
  if (!in_) throw InputError(path_, "cannot open the file for reading");
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    if (line_ == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    if (!blank(line)) break;
  }
  if (blank(line)) throw InputError(path_, "the file is empty: expected a header row");
  const size_t commas = std::count(line.begin(), line.end(), ',');
  const size_t semis = std::count(line.begin(), line.end(), ';');
  const size_t tabs = std::count(line.begin(), line.end(), '\t');
  delimiter_ = tabs > commas && tabs > semis ? '\t' : (semis > commas ? ';' : ',');
  header_ = split(line, delimiter_);
}

std::optional<size_t> CsvTable::find(std::string_view name) const {
  for (size_t i = 0; i < header_.size(); ++i) {
    if (sameName(header_[i], name)) return i;
  }
  return std::nullopt;
}

size_t CsvTable::require(std::string_view name, std::string_view expected_columns) const {
  if (const auto i = find(name)) return *i;
  std::string found;
  for (const auto& h : header_) found += (found.empty() ? "" : ",") + h;
  throw InputError(path_, 1,
                   "no column '" + std::string(name) + "' in the header row '" + found +
                       "': expected columns " + std::string(expected_columns));
}

bool CsvTable::next() {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    if (blank(line)) continue;
    fields_ = split(line, delimiter_);
    return true;
  }
  return false;
}

const std::string& CsvTable::field(size_t column) const {
  static const std::string kEmpty;
  return column < fields_.size() ? fields_[column] : kEmpty;
}

void CsvTable::fail(size_t column, const std::string& expected) const {
  const std::string name = column < header_.size() ? header_[column] : "?";
  std::string text = field(column);
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  throw InputError(path_, line_,
                   "column '" + name + "': expected " + expected + ", found '" + text + "'");
}

double CsvTable::number(size_t column) const {
  const std::string& text = field(column);
  if (text.empty()) fail(column, "a number");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    fail(column, "a finite number");
  }
  return v;
}

std::optional<double> CsvTable::optionalNumber(size_t column) const {
  if (field(column).empty()) return std::nullopt;
  return number(column);
}

GpsTime CsvTable::time(size_t column) const {
  const auto t = GpsTime::parseIso(field(column));
  if (!t) fail(column, "an ISO 8601 time such as 2024-03-12T09:00:00 (GPS) or ...Z (UTC)");
  return *t;
}

}  // namespace ommgps::io
