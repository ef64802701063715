#pragma once
// Writing one CSV field (RFC 4180): as it is, or quoted with its quotes doubled when it holds
// a delimiter, a quote or a line break.

#include <algorithm>
#include <string>
#include <string_view>

namespace ommgps::io {

// Appends the field to `out` (for writers that build rows in one buffer).
inline void appendCsvField(std::string& out, std::string_view s) {
  // One pass over the field: find_first_of searched the three characters one at a time.
  if (std::none_of(s.begin(), s.end(), [](char c) { return c == ',' || c == '"' || c == '\n'; })) {
    out += s;
    return;
  }
  out += '"';
  for (char c : s) {
    if (c == '"') out += '"';  // "" is a literal quote
    out += c;
  }
  out += '"';
}

inline std::string csvField(std::string_view s) {
  std::string field;
  appendCsvField(field, s);
  return field;
}

}  // namespace ommgps::io
