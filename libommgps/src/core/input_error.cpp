#include "ommgps/core/input_error.hpp"

#include <filesystem>

namespace ommgps {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], or 0 (RFC 3629: no overlong forms,
// no surrogates, nothing above U+10FFFF).
size_t utf8SequenceLength(const std::string& text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  if (b < 0x80) return 1;
  size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b >= 0xC2 && b <= 0xDF) {
    n = 2;
  } else if (b >= 0xE0 && b <= 0xEF) {
    n = 3;
    if (b == 0xE0) lo = 0xA0;
    if (b == 0xED) hi = 0x9F;
  } else if (b >= 0xF0 && b <= 0xF4) {
    n = 4;
    if (b == 0xF0) lo = 0x90;
    if (b == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > text.size() || byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

// Messages quote file contents (headers, values) and end up in QGIS (QString::fromUtf8) and
// in JSON reports, where a stray Latin-1 byte becomes a replacement character or makes the
// JSON writer throw: bytes that are not UTF-8 are written as \xHH.
std::string printable(const std::string& text) {
  static const char* const kHex = "0123456789ABCDEF";
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    if (const size_t n = utf8SequenceLength(text, i)) {
      out.append(text, i, n);
      i += n;
    } else {
      const auto b = static_cast<unsigned char>(text[i++]);
      out += {'\\', 'x', kHex[b >> 4], kHex[b & 0xF]};
    }
  }
  return out;
}

std::string format(const std::string& source, long line, const std::string& problem) {
  std::string where = source;
  if (line > 0) where += ":" + std::to_string(line);
  return where + ": " + problem;
}

}  // namespace

InputError::InputError(std::string source, long line, const std::string& problem)
    : std::runtime_error(printable(format(source, line, problem))),
      source_(printable(source)),
      line_(line),
      problem_(printable(problem)) {}

void requireFile(const std::string& path) {
  const bool plain = path.find(':') == std::string::npos && path.rfind("/vsi", 0) != 0;
  if (plain && !std::filesystem::exists(path)) throw InputError(path, "no such file");
}

}  // namespace ommgps
