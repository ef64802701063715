#include "cli_args.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace ommgps::cli {

CliArgs::CliArgs(std::vector<OptionSpec> specs, int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      help_ = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "'");
    const std::string name = arg.substr(2);
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&](const OptionSpec& s) { return s.name == name; });
    if (spec == specs.end()) throw UsageError("unknown option '" + arg + "'");
    if (values_.count(name) && !spec->repeatable) {
      throw UsageError("option '" + arg + "' given more than once");
    }
    if (spec->value_name.empty()) {
      values_[name].push_back("");
    } else {
      if (i + 1 >= argc) throw UsageError("option '" + arg + "' needs a " + spec->value_name);
      values_[name].push_back(argv[++i]);
    }
  }
}

std::optional<std::string> CliArgs::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second.front();
}

std::string CliArgs::require(const std::string& name) const {
  const auto v = get(name);
  if (!v) throw UsageError("missing required option '--" + name + "'");
  return *v;
}

std::vector<std::string> CliArgs::all(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double CliArgs::number(const std::string& name, double fallback) const {
  const auto v = get(name);
  if (!v) return fallback;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (end == v->c_str() || *end != '\0') {
    throw UsageError("option '--" + name + "' expects a number, got '" + *v + "'");
  }
  return x;
}

std::string CliArgs::describe(const std::vector<OptionSpec>& specs) {
  std::ostringstream out;
  out << "Options:\n";
  for (const auto& s : specs) {
    std::string left = "  --" + s.name + (s.value_name.empty() ? "" : " " + s.value_name);
    if (left.size() < 30) left.resize(30, ' ');
    out << left << " " << s.help << (s.repeatable ? " (repeatable)" : "") << "\n";
  }
  out << "  --help                       this text\n";
  return out.str();
}

}  // namespace ommgps::cli
