#pragma once
// Writing one CSV field (RFC 4180): as it is, or quoted with its quotes doubled when it holds
// a delimiter, a quote or a line break.

#include <string>
#include <string_view>

namespace ommgps::io {

inline std::string csvField(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string_view("\"\"") : std::string_view(&c, 1);
  return q + "\"";
}

}  // namespace ommgps::io
