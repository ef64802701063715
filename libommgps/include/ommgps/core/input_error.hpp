#pragma once
// The one exception type for bad input. Its message always names the input (file, layer,
// feature) and, where there is one, the line, then says what was expected.

#include <stdexcept>
#include <string>

namespace ommgps {

class InputError : public std::runtime_error {
 public:
  // source: a file path, "layer 'routes'", "feature 12 of layer 'routes'", ...
  // line: 1-based line number, or 0 where lines do not apply.
  InputError(std::string source, long line, const std::string& problem);
  InputError(std::string source, const std::string& problem)
      : InputError(std::move(source), 0, problem) {}

  const std::string& source() const { return source_; }
  long line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  long line_;
  std::string problem_;
};

// Throws InputError(path, "no such file") for a plain path that does not exist. A GDAL
// connection ("PG:...") or virtual path ("/vsizip/...") is left for its opener to judge.
void requireFile(const std::string& path);

}  // namespace ommgps
