// Integer kernels of the fast controller (snarc::core::fast): float <-> fixed-point conversions
// by bit manipulation (no soft-float call), 2^-b and tanh in fixed point. Written for a
// Cortex-M3 (32x32->64 multiply and 32-bit divide in hardware, no FPU); exact C++ integer
// arithmetic, so the host computes bit-identical results.
//
// Error bounds (proven on dense and random samples in tests/core/fast/test_fixed.cpp):
//   exp2_neg_q24(b):  |result - 2^-x 2^30| <= 12 (units of 2^-30, i.e. 1.1e-8), x = b 2^-24.
//   tanh_fast(x):     |tanh_fast(x) - tanh(x)| <= kTanhAbsError = 1.2e-7 for every float x,
//                     |tanh_fast(x)| <= 1 exactly, odd, NaN passes through.
//   exp_neg_fast(a):  |exp_neg_fast(a) - e^-a| <= kExpNegAbsError = 1.2e-7 for a >= 0.
//   sqrt_fast(x):     relative error <= kSqrtRelError = 1.2e-7 (1 float ulp) for x >= 0.
//   rsqrt_fast(x), recip_fast(x): relative error <= 1.2e-7 (1 float ulp) for normal x.
//   Gain::apply:      within half a unit of the exact product (the constant's mantissa is exact);
//                     apply_exact and apply_wide (int64 input) too, unclamped.
//   to_float_even:    as float arithmetic (nearest, ties to even); to_fixed64: nearest.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#if defined(__ARM_FEATURE_SAT)
#include <arm_acle.h>
#endif

namespace snarc::core::fast {

/// Documented (and tested) absolute error of tanh_fast.
inline constexpr double kTanhAbsError = 1.2e-7;
/// Documented (and tested) relative error of sqrt_fast.
inline constexpr double kSqrtRelError = 1.2e-7;
/// Documented (and tested) relative errors of rsqrt_fast and recip_fast.
inline constexpr double kRsqrtRelError = 1.2e-7;
inline constexpr double kRecipRelError = 1.2e-7;
/// Documented (and tested) absolute error of exp_neg_fast.
inline constexpr double kExpNegAbsError = 1.2e-7;

namespace fx {

// 2^-j/256 in Q31 (unsigned, rounded), j = 0..255, from a constexpr series of e^-x in double
// (x = j ln2 / 256 < ln2, 24 terms: remainder < 1e-22; tested against std::exp2).
constexpr std::array<std::uint32_t, 256> exp2_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::size_t j = 0; j < 256; ++j) {
    const double x = static_cast<double>(j) * 0.693147180559945309417232121458 / 256.0;
    double term = 1.0, sum = 1.0;
    for (int n = 1; n < 24; ++n) {
      term *= -x / n;
      sum += term;
    }
    t[j] = static_cast<std::uint32_t>(sum * 2147483648.0 + 0.5);
  }
  return t;
}
inline constexpr std::array<std::uint32_t, 256> kExp2Table = exp2_table();
// Taylor coefficients of 2^-r = e^{-r ln2} in Q31: ln2, ln2^2/2.
inline constexpr std::uint32_t kC1 = 1488522236u, kC2 = 515882496u;
// 2 log2(e) in Q30.
inline constexpr std::uint32_t k2Log2eQ30 = 3098164009u;
// log2(e) in Q30.
inline constexpr std::uint32_t kLog2eQ30 = 1549082005u;

constexpr std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x); }
constexpr float from_bits(std::uint32_t b) { return std::bit_cast<float>(b); }

/// x clamped to [-2^B, 2^B - 1]: one SSAT where the target has it (the M3), else two compares.
template <int B>
constexpr std::int32_t ssat(std::int32_t x) {
  static_assert(B >= 0 && B <= 30, "SSAT saturates to 1..31 bits plus sign");
#if defined(__ARM_FEATURE_SAT)
  if (!std::is_constant_evaluated()) return __ssat(x, B + 1);
#endif
  constexpr std::int32_t hi = (std::int32_t{1} << B) - 1, lo = -(std::int32_t{1} << B);
  return x > hi ? hi : (x < lo ? lo : x);
}

// (a b) >> 32: a Q32 fraction times a Q31 number gives Q31 (one UMULL).
constexpr std::uint32_t mulhi32(std::uint32_t a, std::uint32_t b) {
  return static_cast<std::uint32_t>((static_cast<std::uint64_t>(a) * b) >> 32);
}

/// (a b + 2^31) >> 32 (a b 2^-32 rounded, ties up) as the high word plus bit 31 of the low
/// one: one SMULL and one add.
constexpr std::int32_t mul_round32(std::int32_t a, std::int32_t b) {
  const std::int64_t p = static_cast<std::int64_t>(a) * b;
  return static_cast<std::int32_t>(p >> 32) + static_cast<std::int32_t>(static_cast<std::uint32_t>(p) >> 31);
}

/// round(x 2^frac), saturated to [-lim, lim] (lim > 0); NaN and subnormals give 0.
/// Rounds half away from zero: the error is <= 2^-frac / 2 inside the range.
constexpr std::int32_t to_fixed(float x, int frac, std::int32_t lim) {
  const std::uint32_t b = bits(x);
  const int e = static_cast<int>((b >> 23) & 0xFFu);
  std::uint32_t a = 0;
  if (e == 0xFF) {
    if ((b & 0x7FFFFFu) != 0u) return 0;
    a = static_cast<std::uint32_t>(lim);
  } else if (e != 0) {
    const std::uint32_t m = (b & 0x7FFFFFu) | 0x800000u;
    const int sh = e - 150 + frac;  // x 2^frac = m 2^sh
    if (sh >= 8) a = static_cast<std::uint32_t>(lim);
    else if (sh >= 0) a = m << sh;
    else if (sh > -25) a = ((m >> (-sh - 1)) + 1u) >> 1;
    if (a > static_cast<std::uint32_t>(lim)) a = static_cast<std::uint32_t>(lim);
  }
  return (b >> 31) != 0u ? -static_cast<std::int32_t>(a) : static_cast<std::int32_t>(a);
}

/// x 2^frac rounded (half away from zero) to int64, for finite x with |x| 2^frac < 2^62 and
/// frac - 150 + (x's exponent field) <= 38; subnormals give 0.
constexpr std::int64_t to_fixed64(float x, int frac) {
  const std::uint32_t b = bits(x);
  const int e = static_cast<int>((b >> 23) & 0xFFu);
  if (e == 0) return 0;
  const std::uint64_t m = (b & 0x7FFFFFu) | 0x800000u;
  const int sh = e - 150 + frac;
  std::uint64_t a = 0;
  if (sh >= 0) a = m << sh;
  else if (sh > -25) a = ((m >> (-sh - 1)) + 1u) >> 1;
  return (b >> 31) != 0u ? -static_cast<std::int64_t>(a) : static_cast<std::int64_t>(a);
}

/// v 2^-frac as a float, rounded to nearest (ties away); v 2^-frac must be a normal float.
constexpr float to_float(std::uint64_t v, int frac) {
  if (v == 0u) return 0.0f;
  int top = 63 - std::countl_zero(v);
  std::uint32_t m = 0;
  if (top > 23) {
    const int s = top - 23;
    m = static_cast<std::uint32_t>(((v >> (s - 1)) + 1u) >> 1);
    if ((m >> 24) != 0u) {
      m >>= 1;
      ++top;
    }
  } else {
    m = static_cast<std::uint32_t>(v) << (23 - top);
  }
  const auto e = static_cast<std::uint32_t>(top - frac + 127);
  return from_bits((e << 23) | (m & 0x7FFFFFu));
}

/// v 2^-frac rounded to nearest with ties to even, as float arithmetic rounds (to_float rounds
/// ties away from zero, which would bias a state rounded every step); v 2^-frac normal or 0.
constexpr float to_float_even(std::int64_t v, int frac) {
  if (v == 0) return 0.0f;
  const std::uint64_t a = v < 0 ? 0u - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  int top = 63 - std::countl_zero(a);
  std::uint32_t m = 0;
  if (top > 23) {
    const int s = top - 23;
    const std::uint64_t rem = a & ((std::uint64_t{1} << s) - 1u), half = std::uint64_t{1} << (s - 1);
    m = static_cast<std::uint32_t>(a >> s);
    if (rem > half || (rem == half && (m & 1u) != 0u)) ++m;
    if ((m >> 24) != 0u) {
      m >>= 1;
      ++top;
    }
  } else {
    m = static_cast<std::uint32_t>(a) << (23 - top);
  }
  const auto e = static_cast<std::uint32_t>(top - frac + 127);
  return from_bits((v < 0 ? 0x80000000u : 0u) | (e << 23) | (m & 0x7FFFFFu));
}

/// Signed form of to_float.
constexpr float to_float_signed(std::int64_t v, int frac) {
  const float a = to_float(v < 0 ? 0u - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v), frac);
  return v < 0 ? -a : a;
}

/// A constant c >= 0 between two fixed-point formats: x in Q(fin) times c gives round(x m 2^-s)
/// in Q(fout), m in [2^30, 2^31) (c's 24-bit mantissa, exact), one 32x32->64 multiply. `big`:
/// c 2^(fout - fin) >= 2^30, so any x != 0 saturates a limit <= 2^30.
struct Gain {
  std::int32_t m = 0;
  int s = 1;
  bool big = false;

  /// From a float c >= 0 (0, subnormal, negative or NaN: the zero gain; +inf: big).
  static constexpr Gain from(float c, int fin, int fout) {
    const std::uint32_t b = bits(c);
    const int e = static_cast<int>(b >> 23);  // sign bit set gives e > 255
    Gain g;
    if (e == 0xFF) {
      g.big = (b & 0x7FFFFFu) == 0u;
      return g;
    }
    if (e == 0 || e > 0xFF) return g;
    const int sh = 157 - e + fin - fout;  // c 2^(fout - fin) = m 2^-sh
    if (sh > 62) return g;                // |x m| < 2^62: rounds to 0
    if (sh < 1) {
      g.big = true;
      return g;
    }
    g.m = static_cast<std::int32_t>(((b & 0x7FFFFFu) | 0x800000u) << 7);
    g.s = sh;
    return g;
  }

  /// round(x c 2^(fout - fin)) (ties up) for a gain that is not big, unclamped: for products
  /// whose range the caller has bounded (no saturation needed).
  constexpr std::int64_t apply_exact(std::int32_t x) const { return round_shift(static_cast<std::int64_t>(x) * m, s); }

  /// floor((p + 2^(k-1)) 2^-k) for k >= 1 as floor((floor(p 2^(1-k)) + 1) / 2), the same
  /// value: one variable 64-bit shift and no run-time 2^(k-1).
  static constexpr std::int64_t round_shift(std::int64_t p, int k) { return ((p >> (k - 1)) + 1) >> 1; }

  /// round(x c 2^(fout - fin)) (ties up) for an int64 x, as apply_exact: x m by a signed
  /// 32 x 32 product of its high word and an unsigned one of its low word; needs s >= 33 (or the
  /// zero gain) and a result within int64.
  constexpr std::int64_t apply_wide(std::int64_t x) const {
    if (m == 0) return 0;
    const std::int64_t hi = static_cast<std::int64_t>(static_cast<std::int32_t>(x >> 32)) * m;
    const auto lo = static_cast<std::int64_t>(
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) * static_cast<std::uint32_t>(m)) >> 32);
    return round_shift(hi + lo, s - 32);
  }

  /// round(x c 2^(fout - fin)) (ties up) clamped to [-lim, lim]; lim <= 2^62, and <= 2^30 if big.
  constexpr std::int64_t apply(std::int32_t x, std::int64_t lim) const {
    if (big) return x > 0 ? lim : (x < 0 ? -lim : 0);
    const std::int64_t v = round_shift(static_cast<std::int64_t>(x) * m, s);
    return v > lim ? lim : (v < -lim ? -lim : v);
  }
};

/// 2^-x in Q30 for x = b 2^-24 >= 0: 2^-i by a shift, 2^-j/256 from the table, 2^-r
/// (r < 1/256) by a quadratic Taylor polynomial (remainder <= (ln2/256)^3/6 = 3.3e-9 relative,
/// 3.6 units). Result within 12 units of 2^-30 of the exact value (the remainder plus
/// rounding); 0 once x >= 31.
constexpr std::uint32_t exp2_neg_q24(std::uint32_t b) {
  const std::uint32_t i = b >> 24;
  if (i >= 31u) return 0u;
  const std::uint32_t f = b & 0xFFFFFFu;
  const std::uint32_t u = (f & 0xFFFFu) << 8;  // r = (f mod 2^16) 2^-24 in Q32, r < 2^-8
  std::uint32_t p = kC1 - mulhi32(u, kC2);
  p = 0x80000000u - mulhi32(u, p);  // 2^-r in Q31
  const auto v = static_cast<std::uint32_t>((static_cast<std::uint64_t>(kExp2Table[f >> 16]) * p) >> 32);
  return (v + ((1u << i) >> 1)) >> i;
}

// 1/sqrt(v) at the midpoints of [i/4, (i+1)/4), i = 4..15, in Q30 (entries 0..3 unused).
inline constexpr std::uint32_t kRsqrtTable[16] = {
    0u, 0u, 0u, 0u, 1012333500u, 915690104u, 842312387u, 784150157u,
    736580814u, 696735698u, 662727842u, 633258380u, 607400100u, 584471019u, 563956835u, 545461392u};

/// 1/sqrt(v) in Q30 for v in Q28 in [1, 4): a 12-entry table (error < 6.1 %) and three Newton
/// steps (error < 1e-9).
constexpr std::uint32_t rsqrt_q28(std::uint32_t v) {
  std::uint32_t y = kRsqrtTable[v >> 26];
  for (int it = 0; it < 3; ++it) {
    const auto y2 = static_cast<std::uint32_t>((static_cast<std::uint64_t>(y) * y) >> 30);
    const auto vy2 = static_cast<std::uint32_t>((static_cast<std::uint64_t>(v) * y2) >> 28);
    y = static_cast<std::uint32_t>((static_cast<std::uint64_t>(y) * (0xC0000000u - vy2)) >> 31);
  }
  return y;
}

/// 2^60 / d (1/x in Q30 for x = d 2^-30) for d in [2^30, 2^31]: a 16-bit estimate by the
/// hardware divider and one Newton step (relative error < 2^-27).
constexpr std::uint32_t recip_q30(std::uint32_t d) {
  std::uint32_t y = (0x80000000u / (d >> 15)) << 14;
  const auto t = static_cast<std::uint32_t>((static_cast<std::uint64_t>(d) * y) >> 30);
  return static_cast<std::uint32_t>((static_cast<std::uint64_t>(y) * (0x80000000u - t)) >> 30);
}

}  // namespace fx

/// sqrt(x) for x >= 0 (NaN, +inf and negative x give std::sqrt's result): v = mantissa in
/// [1, 4) with an even exponent, 1/sqrt(v) by fx::rsqrt_q28, sqrt = v / sqrt(v), rounded to float.
inline float sqrt_fast(float x) {
  const std::uint32_t b = fx::bits(x);
  if (b - 0x00800000u >= 0x7F000000u) return std::sqrt(x);  // 0, subnormal, inf, NaN, negative
  int e = static_cast<int>(b >> 23) - 127;
  std::uint32_t m = (b & 0x7FFFFFu) | 0x800000u;
  if ((e & 1) != 0) {
    m <<= 1;
    e -= 1;
  }
  const std::uint32_t v = m << 5;  // Q28, in [1, 4)
  const auto r = static_cast<std::uint32_t>((static_cast<std::uint64_t>(v) * fx::rsqrt_q28(v)) >> 28);  // Q30
  return fx::to_float(r, 30 - e / 2);
}

/// 1/sqrt(x) for x > 0 with relative error <= kRsqrtRelError (other x: 1 / std::sqrt(x)).
inline float rsqrt_fast(float x) {
  const std::uint32_t b = fx::bits(x);
  if (b - 0x00800000u >= 0x7F000000u) return 1.0f / std::sqrt(x);  // 0, subnormal, inf, NaN, negative
  int e = static_cast<int>(b >> 23) - 127;
  std::uint32_t m = (b & 0x7FFFFFu) | 0x800000u;
  if ((e & 1) != 0) {
    m <<= 1;
    e -= 1;
  }
  return fx::to_float(fx::rsqrt_q28(m << 5), 30 + e / 2);
}

/// 1/x for finite x != 0 with relative error <= kRecipRelError (0, subnormal, inf, NaN: 1/x).
inline float recip_fast(float x) {
  const std::uint32_t b = fx::bits(x), ab = b & 0x7FFFFFFFu;
  if (ab - 0x00800000u >= 0x7F000000u) return 1.0f / x;
  const int e = static_cast<int>(ab >> 23) - 127;
  const std::uint32_t d = ((ab & 0x7FFFFFu) | 0x800000u) << 7;  // mantissa in Q30, [1, 2)
  return fx::from_bits((b & 0x80000000u) | fx::bits(fx::to_float(fx::recip_q30(d), 30 + e)));
}

namespace fx {

/// tanh(a 2^-26) in Q30 for 0 <= a < 9 2^26 (the kernel of tanh_fast, same error bound):
/// E = e^{-2x} = 2^{-2x log2 e} by exp2_neg_q24, 1/(1+E) by the hardware divider (16-bit
/// estimate) and one Newton step, tanh x = 1 - 2E/(1+E); result in [0, 2^30].
constexpr std::uint32_t tanh_q26(std::uint32_t a) {
  const auto b = static_cast<std::uint32_t>((static_cast<std::uint64_t>(a) * k2Log2eQ30) >> 32);  // Q24
  const std::uint32_t e = exp2_neg_q24(b);  // Q30
  const std::uint32_t d = (1u << 30) + e;   // 1 + E in Q30, in [1, 2]
  const std::uint32_t y = recip_q30(d);     // 1/(1+E) in Q30
  const auto two_e_y = static_cast<std::int32_t>((static_cast<std::uint64_t>(e) * y) >> 29);
  const std::int32_t th = (1 << 30) - two_e_y;
  return th < 0 ? 0u : static_cast<std::uint32_t>(th);
}

}  // namespace fx

/// tanh(x) with |error| <= kTanhAbsError: |x| to Q26 and fx::tanh_q26; |x| >= 9 gives +-1
/// (1 - tanh 9 = 3.0e-8).
inline float tanh_fast(float x) {
  const std::uint32_t bx = fx::bits(x);
  const std::uint32_t ax = bx & 0x7FFFFFFFu, sign = bx & 0x80000000u;
  if (ax >= 0x41100000u) return ax > 0x7F800000u ? x : fx::from_bits(sign | 0x3F800000u);  // |x| >= 9
  if (ax < 0x32000000u) return x;  // |x| < 2^-27: tanh x = x to float precision
  const auto a = static_cast<std::uint32_t>(fx::to_fixed(fx::from_bits(ax), 26, 0x7FFFFFFF));  // Q26
  return fx::from_bits(sign | fx::bits(fx::to_float(fx::tanh_q26(a), 30)));
}

/// e^-a for a >= 0 (a < 0 is treated as 0) with |error| <= kExpNegAbsError.
inline float exp_neg_fast(float a) {
  if (!(a > 0.0f)) return 1.0f;
  const std::int32_t aq = fx::to_fixed(a, 24, 31 << 24);  // Q24, saturated at 31
  const auto b = static_cast<std::uint32_t>((static_cast<std::uint64_t>(static_cast<std::uint32_t>(aq)) * fx::kLog2eQ30) >> 30);
  return fx::to_float(fx::exp2_neg_q24(b), 30);
}

}  // namespace snarc::core::fast
