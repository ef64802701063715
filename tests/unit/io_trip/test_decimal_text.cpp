#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "ommgps/io/decimal_text.hpp"

using ommgps::io::writeDecimal10;

namespace {

std::string fast(double v) {
  char buf[32];
  return std::string(buf, writeDecimal10(buf, buf + sizeof buf, v));
}

std::string printfG10(double v) {
  char buf[64];
  return std::string(buf, std::snprintf(buf, sizeof buf, "%.10g", v));
}

std::string toCharsG10(double v) {
  char buf[64];
  return std::string(buf,
                     std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10).ptr);
}

// The values where a hand-made %.10g goes wrong: around every power of ten in and beyond
// the fixed range, on the rounding boundary 9.9999999995 10^k, and on exact ties.
std::vector<double> edgeValues() {
  std::vector<double> v = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.1,
                           1e-4,
                           9.99999999995e-5,
                           1e10,
                           9999999999.5,
                           9999999999.4,
                           1234567890.5,
                           1234567891.5,
                           0.5,
                           2.5,
                           1e-300,
                           5e-324,
                           1.7976931348623157e308,
                           INFINITY,
                           -INFINITY,
                           NAN,
                           0x1p-14};
  for (int k = -7; k <= 12; ++k) {
    const double p = std::pow(10.0, k);
    for (double m : {1.0, 9.9999999995, 9.99999999949999, 9.9999999995000001, 1.00000000005,
                     1.00000000015, 1.23456789055, 5.0}) {
      double x = m * p;
      for (int step = 0; step < 40; ++step) {
        v.push_back(x);
        v.push_back(-x);
        x = std::nextafter(x, 0.0);
      }
    }
  }
  for (int i = 0; i < 20000; ++i) {
    v.push_back(i + 0.5);           // ties at the integer digit
    v.push_back((i + 0.5) / 1024);  // exact binary fractions, ties at deep digits
    v.push_back(i * 0.001);
  }
  return v;
}

}  // namespace

TEST(Decimal10, EdgeValuesAsPrintf) {
  for (double v : edgeValues()) {
    ASSERT_EQ(fast(v), printfG10(v)) << std::hexfloat << v;
  }
}

// Route coordinates, heights, steps and factors of every magnitude, and random bit
// patterns, against std::to_chars (itself as printf, which the first test checks).
TEST(Decimal10, RandomValuesAsToChars) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> coordinate(-700000.0, 700000.0), exponent(-8.0, 12.0);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 300000; ++i) {
    const double c = coordinate(rng), m = std::pow(10.0, exponent(rng));
    std::uint64_t b = bits(rng);
    double r = 0.0;
    std::memcpy(&r, &b, sizeof r);
    for (double v : {c, m, -m, r}) ASSERT_EQ(fast(v), toCharsG10(v)) << std::hexfloat << v;
  }
}
