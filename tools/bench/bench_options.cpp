#include "bench_options.hpp"

#include <algorithm>
#include <cstddef>
#include <sstream>

namespace ommgps::bench {
namespace {

// The whole of `value` read as a number by `parse` (std::stoi or std::stod), else a message
// naming the option.
template <typename Parse>
auto number(const std::string& name, const std::string& value, const std::string& expected,
            Parse parse) {
  std::size_t used = 0;
  try {
    const auto n = parse(value, &used);
    if (used == value.size()) return n;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("--" + name + ": expected " + expected + ", got '" + value + "'");
}

}  // namespace

BenchOptions::BenchOptions(int argc, char** argv, const std::vector<std::string>& names) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      help_ = true;
      continue;
    }
    const std::string name = arg.rfind("--", 0) == 0 ? arg.substr(2) : "";
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw std::invalid_argument("unknown option '" + arg + "'");
    if (i + 1 == argc) throw std::invalid_argument(arg + " needs a value");
    given_[name] = argv[++i];
  }
}

std::string BenchOptions::text(const std::string& name, const std::string& fallback) const {
  const auto it = given_.find(name);
  return it == given_.end() ? fallback : it->second;
}

int BenchOptions::integer(const std::string& name, int fallback) const {
  const auto it = given_.find(name);
  if (it == given_.end()) return fallback;
  return number(name, it->second, "a whole number",
                [](const std::string& s, std::size_t* used) { return std::stoi(s, used); });
}

std::vector<double> BenchOptions::reals(const std::string& name, const std::string& fallback,
                                        char separator) const {
  std::vector<double> out;
  std::stringstream in(text(name, fallback));
  for (std::string item; std::getline(in, item, separator);) {
    out.push_back(
        number(name, item, "numbers joined by '" + std::string(1, separator) + "'",
               [](const std::string& s, std::size_t* used) { return std::stod(s, used); }));
  }
  return out;
}

}  // namespace ommgps::bench
