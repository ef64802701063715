#include "ommgps/core/input_error.hpp"

namespace ommgps {
namespace {
std::string format(const std::string& source, long line, const std::string& problem) {
  std::string where = source;
  if (line > 0) where += ":" + std::to_string(line);
  return where + ": " + problem;
}
}  // namespace

InputError::InputError(std::string source, long line, const std::string& problem)
    : std::runtime_error(format(source, line, problem)),
      source_(std::move(source)),
      line_(line),
      problem_(problem) {}

}  // namespace ommgps
