#pragma once
// The readers take paths, so each fuzz input is written to a file first: one per process,
// reused, in /dev/shm where it exists (no disk traffic at tens of thousands of runs a second).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace ommgps::fuzz {

// Writes the bytes to this process's input file with the given extension (readers of
// some formats go by it) and returns its path.
inline std::string writeInputFile(const uint8_t* data, size_t size, const std::string& ext) {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    fs::path d = base / ("ommgps-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  const std::string path = (dir / ("input" + ext)).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace ommgps::fuzz
