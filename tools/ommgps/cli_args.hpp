#pragma once
// A small, strict option parser for the subcommands: "--name value", "--flag", repeated
// options collected in order. Unknown options and missing values are usage errors.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ommgps::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;        // without the leading "--"
  std::string value_name;  // empty for a flag
  std::string help;
  bool repeatable = false;
};

class CliArgs {
 public:
  CliArgs(std::vector<OptionSpec> specs, int argc, char** argv);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  std::string require(const std::string& name) const;
  std::vector<std::string> all(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  bool helpRequested() const { return help_; }

  // "Options:" block for --help, one line per option.
  static std::string describe(const std::vector<OptionSpec>& specs);

 private:
  std::map<std::string, std::vector<std::string>> values_;
  bool help_ = false;
};

}  // namespace ommgps::cli
