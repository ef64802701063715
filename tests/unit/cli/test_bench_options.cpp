// The bench programs' options: what is given is read, what is not is refused by name.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../../../tools/bench/bench_options.hpp"

namespace {

using ommgps::bench::BenchOptions;

// argv of a command line: the strings outlive the options read from them.
struct CommandLine {
  explicit CommandLine(std::vector<std::string> given) : words(std::move(given)) {
    for (auto& w : words) argv.push_back(w.data());
  }
  int argc() const { return static_cast<int>(argv.size()); }
  std::vector<std::string> words;
  std::vector<char*> argv;
};

const std::vector<std::string> kNames = {"hours", "repeat", "fleet", "work"};

BenchOptions parse(std::vector<std::string> words) {
  CommandLine c(std::move(words));
  return BenchOptions(c.argc(), c.argv.data(), kNames);
}

std::string refusal(std::vector<std::string> words) {
  try {
    parse(std::move(words));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(BenchOptions, GivenValuesAreReadAndTheRestFallBack) {
  const BenchOptions o = parse({"bench", "--hours", "1,8,24", "--repeat", "3", "--fleet", "8x0.5"});
  EXPECT_FALSE(o.help());
  EXPECT_EQ(o.reals("hours", "2"), (std::vector<double>{1, 8, 24}));
  EXPECT_EQ(o.integer("repeat", 1), 3);
  EXPECT_EQ(o.reals("fleet", "8x1", 'x'), (std::vector<double>{8, 0.5}));
  EXPECT_EQ(o.text("work", "/tmp/w"), "/tmp/w");
  EXPECT_EQ(parse({"bench"}).reals("hours", "1,2"), (std::vector<double>{1, 2}));
  EXPECT_TRUE(parse({"bench", "-h"}).help());
}

TEST(BenchOptions, MistakesAreRefusedByName) {
  EXPECT_EQ(refusal({"bench", "--hour", "1"}), "unknown option '--hour'");
  EXPECT_EQ(refusal({"bench", "8"}), "unknown option '8'");
  EXPECT_EQ(refusal({"bench", "--work"}), "--work needs a value");
  CommandLine c({"bench", "--repeat", "3x", "--hours", "1,,8"});
  const BenchOptions o(c.argc(), c.argv.data(), kNames);
  const auto message = [&](auto read) {
    try {
      read();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message([&] { o.integer("repeat", 1); }),
            "--repeat: expected a whole number, got '3x'");
  EXPECT_EQ(message([&] { o.reals("hours", ""); }),
            "--hours: expected numbers joined by ',', got ''");
}

}  // namespace
