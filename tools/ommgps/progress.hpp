#pragma once
// A one-line progress display on stderr for the long commands (spp, match, batch), drawn
// only when stderr is a terminal, so that logs and pipes get none of it.

#include <string>

namespace ommgps::cli {

class Progress {
 public:
  explicit Progress(bool quiet = false);
  ~Progress();  // clears the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // "[#######.............]  7/20 label": a bar where the total is known.
  void bar(long done, long total, const std::string& label);
  // "  epoch 1200  label": the count of a stream whose length is not known in advance;
  // redrawn every kCountStep calls.
  void count(long n, const std::string& label);
  bool enabled() const { return enabled_; }

  static constexpr long kCountStep = 200;

 private:
  void draw(const std::string& line);

  bool enabled_;
  std::size_t width_ = 0;  // of the last line drawn
};

}  // namespace ommgps::cli
