#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/csv_table.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::io;

namespace {

std::string writeTable(const std::string& name, const std::string& text) {
  const auto path = test::scratchDir("csv_table_" + name) / (name + ".csv");
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// The rule CsvTable::number keeps: strtod must read the whole text to a finite double
// without ERANGE.
std::optional<double> byStrtod(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

// Each text as the one data field of a table, read back with CsvTable::number.
std::vector<std::optional<double>> readNumbers(const std::string& name,
                                               const std::vector<std::string>& texts) {
  std::string file = "v\n";
  for (const auto& t : texts) file += "\"" + t + "\"\n";  // quoted: blanks inside are kept
  CsvTable table(writeTable(name, file));
  std::vector<std::optional<double>> out;
  while (table.next()) {
    try {
      out.push_back(table.number(0));
    } catch (const InputError&) {
      out.push_back(std::nullopt);
    }
  }
  return out;
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expectAsStrtod(const std::string& name, const std::vector<std::string>& texts) {
  const auto got = readNumbers(name, texts);
  ASSERT_EQ(got.size(), texts.size());
  for (size_t i = 0; i < texts.size(); ++i) {
    const auto want = byStrtod(texts[i]);
    ASSERT_EQ(got[i].has_value(), want.has_value()) << "'" << texts[i] << "'";
    if (want) {
      EXPECT_TRUE(sameBits(*got[i], *want)) << "'" << texts[i] << "'";
    }
  }
}

}  // namespace

// Every text strtod takes or refuses, the reader takes or refuses alike, to the same bits:
// signs, hex, C blanks strtod skips, zeros, subnormals (ERANGE), overflow, inf and nan.
TEST(CsvTableNumber, AcceptsExactlyWhatStrtodAccepts) {
  expectAsStrtod("edge", {"0",
                          "-0",
                          "0.0",
                          "+1.5",
                          "-1.5",
                          "1.",
                          ".5",
                          "-.5",
                          "1e5",
                          "1E+05",
                          "1e-5",
                          "0x1p4",
                          "0X10",
                          "\v7",
                          "\f8",
                          "1e",
                          "1e+",
                          "--1",
                          "+-1",
                          "1.5.2",
                          "1,5",
                          "12abc",
                          "abc",
                          "inf",
                          "-inf",
                          "nan",
                          "INFINITY",
                          "1e308",
                          "1.8e308",
                          "1e-307",
                          "2.2250738585072014e-308",
                          "2.2250738585072011e-308",
                          "4.9e-324",
                          "1e-400",
                          "0e-400",
                          "00012.5",
                          "1_000",
                          "٣"});
  ASSERT_EQ(readNumbers("overflow", {"1e999"}), std::vector<std::optional<double>>{std::nullopt});
  EXPECT_EQ(readNumbers("plus", {"+2.5"}).front(), 2.5);
  EXPECT_EQ(readNumbers("hex", {"0x1p4"}).front(), 16.0);
}

// Decimal texts as the trip files write them (%.10g and %.17g of random magnitudes),
// and their halfway neighbours, give strtod's double bit for bit.
TEST(CsvTableNumber, RandomDecimalsGiveStrtodsBits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  std::vector<std::string> texts;
  char buf[64];
  for (int i = 0; i < 4000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    for (const char* format : {"%.10g", "%.17g", "%.3f", "%.25e"}) {
      std::snprintf(buf, sizeof buf, format, v);
      texts.push_back(buf);
    }
  }
  expectAsStrtod("random", texts);
}

// Quotes protect delimiters, "" is a quote, fields are trimmed (inside quotes too), a row
// shorter than the header reads blank, and each row's fields replace the previous row's.
TEST(CsvTableSplit, QuotesBlanksAndShortRows) {
  CsvTable t(writeTable("split",
                        "a;b;c\n"
                        " 1 ;\"x;y\";\"say \"\"hi\"\"\"\n"
                        "\n"
                        "\" spaced \";;\"open;quote\n"
                        "only\n"));
  ASSERT_EQ(t.header(), (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_TRUE(t.next());
  EXPECT_EQ(t.field(0), "1");
  EXPECT_EQ(t.field(1), "x;y");
  EXPECT_EQ(t.field(2), "say \"hi\"");
  EXPECT_EQ(t.number(0), 1.0);
  ASSERT_TRUE(t.next());
  EXPECT_EQ(t.line(), 4);
  EXPECT_EQ(t.field(0), "spaced");
  EXPECT_EQ(t.field(1), "");
  EXPECT_EQ(t.field(2), "open;quote");
  ASSERT_TRUE(t.next());
  EXPECT_EQ(t.field(0), "only");
  EXPECT_EQ(t.field(1), "");
  EXPECT_EQ(t.field(2), "");
  EXPECT_FALSE(t.optionalNumber(1).has_value());
  EXPECT_FALSE(t.next());
}

TEST(CsvTableSplit, TabDelimitedWithBlankEnds) {
  CsvTable t(writeTable("tabs", "time\tx\r\n2024-03-12T09:00:00\t 12.5 \r\n"));
  ASSERT_EQ(t.header(), (std::vector<std::string>{"time", "x"}));
  ASSERT_TRUE(t.next());
  EXPECT_EQ(t.time(0), GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0}));
  EXPECT_EQ(t.number(1), 12.5);
}

TEST(CsvTable, FractionReadIsTheBytesOfTheLinesReadOverTheFileSize) {
  // The header "t,v\r\n" is 5 bytes; the rows "1,2\n" and "3,4\n" 4 each, the blank line 1
  // (read with the row after it), "5,6\n" 4 and "7,8" 3 without its \n: 21 bytes in all.
  CsvTable table(writeTable("fraction", "t,v\r\n1,2\n3,4\n\n5,6\n7,8"));
  EXPECT_DOUBLE_EQ(table.fractionRead(), 5.0 / 21.0);
  ASSERT_TRUE(table.next());
  EXPECT_DOUBLE_EQ(table.fractionRead(), 9.0 / 21.0);
  ASSERT_TRUE(table.next());
  EXPECT_DOUBLE_EQ(table.fractionRead(), 13.0 / 21.0);
  ASSERT_TRUE(table.next());  // past the blank line
  EXPECT_DOUBLE_EQ(table.fractionRead(), 18.0 / 21.0);
  ASSERT_TRUE(table.next());
  EXPECT_DOUBLE_EQ(table.fractionRead(), 1.0);  // 22 counted for 21 read: capped
  EXPECT_FALSE(table.next());
  EXPECT_DOUBLE_EQ(table.fractionRead(), 1.0);
}
