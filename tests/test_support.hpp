#pragma once
// Locations of test inputs. Real data lives outside the project (../shared/data); a test
// that needs it calls requireSharedData() and is skipped with a message where it is absent.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace ommgps::test {

inline std::filesystem::path sharedData() {
  if (const char* env = std::getenv("OMMGPS_SHARED_DATA")) return env;
  return OMMGPS_SHARED_DATA;
}

inline std::filesystem::path testData() {
  return OMMGPS_TEST_DATA;
}
inline std::filesystem::path sourceDir() {
  return OMMGPS_SOURCE_DIR;
}
inline std::filesystem::path binaryDir() {
  return OMMGPS_BINARY_DIR;
}

// A fresh, empty folder for one test's outputs.
inline std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("ommgps-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ommgps::test

// Skips the current test where a file of ../shared/data is missing.
#define OMMGPS_REQUIRE_SHARED(relative)                                                       \
  do {                                                                                        \
    if (!std::filesystem::exists(::ommgps::test::sharedData() / (relative)))                  \
      GTEST_SKIP() << "real data set absent: " << (::ommgps::test::sharedData() / (relative)) \
                   << " (see ../shared/data/README.md)";                                      \
  } while (0)
