#include "ommgps/io/decimal_text.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace ommgps::io {
namespace {

__extension__ typedef unsigned __int128 Wide;  // holds m 10^k exactly: < 2^53 * 10^14

constexpr std::uint64_t kPow10[] = {
    1ull,           10ull,           100ull,           1000ull,           10000ull,
    100000ull,      1000000ull,      10000000ull,      100000000ull,      1000000000ull,
    10000000000ull, 100000000000ull, 1000000000000ull, 10000000000000ull, 100000000000000ull};

// floor(m 2^-s 10^k), exactly, and the sign of the rest minus one half.
struct Scaled {
  std::uint64_t floor = 0;
  int rest_vs_half = 0;
};
Scaled scaled(std::uint64_t m, int s, int k) {
  const Wide p = Wide(m) * kPow10[k];
  const Wide rest = p & ((Wide(1) << s) - 1), half = Wide(1) << (s - 1);
  return {static_cast<std::uint64_t>(p >> s), rest > half ? 1 : (rest == half ? 0 : -1)};
}

// The ten significant digits of a, rounded half to even from its exact binary value, with
// the decimal exponent x of the first one (1e-4 <= a < 1e10 after rounding); false
// outside that range, where %.10g writes an exponent.
bool tenDigits(double a, std::uint64_t& digits, int& x) {
  // Below 2^-14 nothing rounds up to 1e-4; the bounds keep 10^k within the table.
  if (!(a >= 0x1p-14 && a < 1e10)) return false;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &a, sizeof a);
  const int e = static_cast<int>(bits >> 52) - 1022;  // a in [2^(e-1), 2^e): a normal double
  const std::uint64_t m = (bits & ((1ull << 52) - 1)) | (1ull << 52);
  const int s = 53 - e;  // a = m 2^-s, s in [19, 66]
  // floor((e - 1) log10 2), >= -5: the exponent X of a or X - 1
  x = ((e - 1) * 1233 + 4096 * 20) / 4096 - 20;
  Scaled d = scaled(m, s, 9 - x);
  if (d.floor >= kPow10[10]) d = scaled(m, s, 9 - ++x);
  if (d.floor < kPow10[9] || d.floor >= kPow10[10]) return false;
  digits = d.floor + (d.rest_vs_half > 0 || (d.rest_vs_half == 0 && (d.floor & 1)));
  if (digits == kPow10[10]) {  // 9.9999999995 rounds up to 10.00000000
    digits = kPow10[9];
    ++x;
  }
  return x >= -4 && x <= 9;
}

// "00", "01", ..., "99".
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> pairs{};
  for (int i = 0; i < 100; ++i) {
    pairs[2 * i] = static_cast<char>('0' + i / 10);
    pairs[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return pairs;
}();

// The five decimal digits of v < 100000: two pairs and one, from 32-bit divisions.
void fiveDigits(std::uint32_t v, char* out) {
  const std::uint32_t rest = v % 10000;
  out[0] = static_cast<char>('0' + v / 10000);
  std::memcpy(out + 1, &kDigitPairs[2 * (rest / 100)], 2);
  std::memcpy(out + 3, &kDigitPairs[2 * (rest % 100)], 2);
}

// %f of the digits d_0..d_9 with the first at 10^x, trailing fraction zeros dropped.
char* writeFixed(char* p, std::uint64_t digits, int x) {
  char d[10];  // two halves, independent: a chain of ten divisions by 10 was most of the cost
  fiveDigits(static_cast<std::uint32_t>(digits / 100000), d);
  fiveDigits(static_cast<std::uint32_t>(digits % 100000), d + 5);
  int end = 10;
  while (end > x + 1 && end > 1 && d[end - 1] == '0') --end;
  if (x < 0) {
    *p++ = '0';
    *p++ = '.';
    for (int i = -1; i > x; --i) *p++ = '0';
    return std::copy(d, d + end, p);
  }
  p = std::copy(d, d + x + 1, p);
  if (end > x + 1) {
    *p++ = '.';
    p = std::copy(d + x + 1, d + end, p);
  }
  return p;
}

}  // namespace

char* writeDecimal10(char* first, char* last, double v) {
  const double a = std::fabs(v);
  std::uint64_t digits = 0;
  int x = 0;
  if (tenDigits(a, digits, x)) {
    if (std::signbit(v)) *first++ = '-';
    return writeFixed(first, digits, x);
  }
  // Exponent forms, zero, subnormals, inf and NaN: rare in the outputs.
  return std::to_chars(first, last, v, std::chars_format::general, 10).ptr;
}

}  // namespace ommgps::io
