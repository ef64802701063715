#pragma once
// The one way the trip writers put a finished text on disk (private to io).

#include <fstream>
#include <stdexcept>
#include <string>

namespace ommgps::io {

inline void writeTextFile(const std::string& path, const std::string& text, const char* what) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error(std::string("cannot write ") + what + " " + path);
}

}  // namespace ommgps::io
