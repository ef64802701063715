#pragma once
// The bench programs' command lines: `--name value` pairs, each name one the program knows,
// and --help. A typo or a number that is not one is refused by name, where it used to be
// ignored or end the program on an uncaught std::stoi.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ommgps::bench {

class BenchOptions {
 public:
  // Throws std::invalid_argument naming an option not in `names`, or one without a value.
  BenchOptions(int argc, char** argv, const std::vector<std::string>& names);

  bool help() const { return help_; }
  std::string text(const std::string& name, const std::string& fallback) const;
  int integer(const std::string& name, int fallback) const;
  // The numbers of a list such as 1,8,24 (or 8x1 with separator 'x').
  std::vector<double> reals(const std::string& name, const std::string& fallback,
                            char separator = ',') const;

 private:
  std::map<std::string, std::string> given_;
  bool help_ = false;
};

}  // namespace ommgps::bench
