// Series values as text (series_text.hpp): the fixed-decimal path, which almost every value
// takes, goes through integers and a two-digit table instead of a floating-point formatter.
#include "series_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>

namespace snarc::app {

namespace {

constexpr std::array<double, 13> kPow10 = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12};
constexpr std::array<unsigned long long, 13> kPow10Int = {1ULL,           10ULL,           100ULL,          1000ULL,
                                                          10000ULL,       100000ULL,       1000000ULL,      10000000ULL,
                                                          100000000ULL,   1000000000ULL,   10000000000ULL,  100000000000ULL,
                                                          1000000000000ULL};
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839404142434445464748495051525354"
    "555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";

// Fixed notation with d decimals, trailing zeros dropped, from the integer n = round(v 10^d)
// (|v| 10^d < 2^53, so n is exact; within 10^-d / 2 of v up to one rounding of the product).
char* put_fixed(char* p, double v, int d) {
  const long long n = std::llround(v * kPow10[static_cast<std::size_t>(d)]);
  if (n == 0) {
    *p++ = '0';
    return p;
  }
  const unsigned long long u = n < 0 ? 0ULL - static_cast<unsigned long long>(n) : static_cast<unsigned long long>(n);
  if (n < 0) *p++ = '-';
  const unsigned long long scale = kPow10Int[static_cast<std::size_t>(d)];
  p = std::to_chars(p, p + 24, u / scale).ptr;
  unsigned long long frac = u % scale;
  if (frac == 0) return p;
  int digits = d;
  while (frac % 10 == 0) {
    frac /= 10;
    --digits;
  }
  *p++ = '.';
  char* const end = p + digits;
  char* q = end;
  for (; q - p >= 2; frac /= 100) {
    q -= 2;
    std::memcpy(q, kPairs + 2 * (frac % 100), 2);
  }
  if (q > p) *--q = static_cast<char>('0' + frac % 10);
  return end;
}

}  // namespace

char* put_field(char* p, double v, const ColumnFormat& f) {
  if (std::isnan(v)) return p;
  if (std::isinf(v)) {
    const char* text = v > 0 ? "inf" : "-inf";
    const std::size_t len = v > 0 ? 3 : 4;
    std::memcpy(p, text, len);
    return p + len;
  }
  if (f.decimals >= 0 && f.decimals <= 12 && std::fabs(v) * kPow10[static_cast<std::size_t>(f.decimals)] < 9e15)
    return put_fixed(p, v, f.decimals);
  char* const b = p;
  char* const limit = p + kMaxFieldChars;
  char* e = nullptr;
  if (f.decimals >= 0 && std::fabs(v) < 1e15) {
    e = std::to_chars(b, limit, v, std::chars_format::fixed, f.decimals).ptr;
    if (f.decimals > 0) {
      while (e[-1] == '0') --e;
      if (e[-1] == '.') --e;
    }
    if (e - b == 2 && b[0] == '-' && b[1] == '0') e = b + 1, b[0] = '0';  // "-0" after rounding
  } else if (f.significant > 0) {
    e = std::to_chars(b, limit, v, std::chars_format::general, f.significant).ptr;
  } else {
    e = std::to_chars(b, limit, v).ptr;
  }
  return e;
}

}  // namespace snarc::app
