#pragma once
// The one way the trip writers put a finished text on disk (private to io): atomically, so
// that an interrupted run never leaves half a file under the final name.

#include <fstream>
#include <stdexcept>
#include <string>

#include "ommgps/io/atomic_output.hpp"

namespace ommgps::io {

inline void writeTextFile(const std::string& path, const std::string& text, const char* what) {
  AtomicOutput output(path);
  {
    std::ofstream out(output.tempPath(), std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error(std::string("cannot write ") + what + " " + path);
  }
  output.commit();
}

}  // namespace ommgps::io
