#pragma once
// Helpers of the bad-input catalogue: the catalogue's files and the message a reader gives.

#include <fstream>
#include <functional>
#include <string>

#include "ommgps/core/input_error.hpp"
#include "test_support.hpp"

namespace ommgps::test {

inline std::string badInput(const std::string& name) {
  return (testData() / "bad_inputs" / name).string();
}

// The InputError text of running f, "" if it ran through; any other exception fails the test
// by escaping (a reader must only ever answer bad input with InputError).
inline std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A file of `header` then one line of `size` copies of `fill`, in a scratch folder.
inline std::string longLineFile(const std::string& name, const std::string& header, char fill,
                                size_t size) {
  const std::string path = (scratchDir("bad-inputs-" + name) / name).string();
  std::ofstream(path, std::ios::binary) << header << std::string(size, fill) << "\n";
  return path;
}

constexpr size_t kTenMegabytes = 10u << 20;

}  // namespace ommgps::test
