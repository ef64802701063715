#include "ommgps/io/csv_table.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "ommgps/core/input_error.hpp"

namespace ommgps::io {
namespace {

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

void trimInPlace(std::string& s) {
  size_t end = s.size(), first = 0;
  while (end > 0 && isBlank(s[end - 1])) --end;
  while (first < end && isBlank(s[first])) ++first;
  s.erase(end);
  s.erase(0, first);
}

// The next quote, or delimiter outside quotes, at or after i; npos if none. A loop, as
// find_first_of with a set is several times slower on these short lines.
size_t nextSpecial(const std::string& line, size_t i, char delimiter, bool quoted) {
  for (; i < line.size(); ++i) {
    if (line[i] == '"' || (!quoted && line[i] == delimiter)) return i;
  }
  return std::string::npos;
}

bool sameName(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// Splits one line into out[0, count), returned, reusing the strings' storage from line to
// line; each field is trimmed. Double quotes protect delimiters and "" is a literal quote.
size_t splitInto(const std::string& line, char delimiter, std::vector<std::string>& out) {
  size_t count = 0;
  const auto nextField = [&]() -> std::string& {
    if (count == out.size()) out.emplace_back();
    out[count].clear();
    return out[count++];
  };
  std::string* cur = &nextField();
  bool quoted = false;
  for (size_t i = 0; i < line.size();) {
    const size_t stop = nextSpecial(line, i, delimiter, quoted);
    cur->append(line, i, stop - i);  // a run of plain characters at once
    if (stop == std::string::npos) break;
    i = stop + 1;
    if (quoted && i < line.size() && line[i] == '"') {
      *cur += '"';
      ++i;
    } else if (line[stop] == '"') {
      quoted = !quoted;
    } else {
      trimInPlace(*cur);
      cur = &nextField();
    }
  }
  trimInPlace(*cur);
  return count;
}

// strtod's number, for text the fast path leaves: a sign '+', hex, blanks, zero, subnormal
// (which sets ERANGE), out of range or not a number at all. Nullopt where it is refused.
std::optional<double> strtodNumber(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

// The number of text exactly as strtod reads it (both are correctly rounded), at
// from_chars's cost for the plain decimals of normal magnitude that make up a trip file.
std::optional<double> parseNumber(const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (r.ec == std::errc() && r.ptr == end && std::isnormal(v)) return v;
  return strtodNumber(text);
}

bool blank(const std::string& line) {
  return std::all_of(line.begin(), line.end(), isBlank);
}

}  // namespace

CsvTable::CsvTable(std::string path) : path_(std::move(path)), in_(path_, std::ios::binary) {
  if (!in_) throw InputError(path_, "cannot open the file for reading");
  std::error_code size_error;
  file_bytes_ = std::filesystem::file_size(path_, size_error);
  if (size_error) file_bytes_ = 0;
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    bytes_read_ += line.size() + 1;
    if (line_ == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    if (!blank(line)) break;
  }
  if (blank(line)) throw InputError(path_, "the file is empty: expected a header row");
  const size_t commas = std::count(line.begin(), line.end(), ',');
  const size_t semis = std::count(line.begin(), line.end(), ';');
  const size_t tabs = std::count(line.begin(), line.end(), '\t');
  delimiter_ = tabs > commas && tabs > semis ? '\t' : (semis > commas ? ';' : ',');
  header_.resize(splitInto(line, delimiter_, header_));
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
  while (std::getline(in_, line_text_)) {
    ++line_;
    bytes_read_ += line_text_.size() + 1;
    if (blank(line_text_)) continue;
    field_count_ = splitInto(line_text_, delimiter_, fields_);
    return true;
  }
  return false;
}

double CsvTable::fractionRead() const {
  if (file_bytes_ == 0) return 0.0;
  return std::min(1.0, double(bytes_read_) / double(file_bytes_));  // the last line may lack \n
}

const std::string& CsvTable::field(size_t column) const {
  static const std::string kEmpty;
  return column < field_count_ ? fields_[column] : kEmpty;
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
  const std::optional<double> v = parseNumber(text);
  if (!v) fail(column, "a finite number");
  return *v;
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
