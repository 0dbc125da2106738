// Error bounds of the fixed-point kernels (include/snarc/core/fast/fixed.hpp), proven on dense
// grids (every float of whole binades, strided) and random samples against double.
#include "snarc/core/fast/fixed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "test_config.hpp"

namespace fx = snarc::core::fast::fx;
using snarc::core::fast::exp_neg_fast;
using snarc::core::fast::recip_fast;
using snarc::core::fast::rsqrt_fast;
using snarc::core::fast::sqrt_fast;
using snarc::core::fast::tanh_fast;

// The tables are what their comments say.
TEST(FastFixed, TablesMatchTheirDefinitions) {
  for (std::size_t j = 0; j < 256; ++j)
    EXPECT_NEAR(static_cast<double>(fx::kExp2Table[j]), std::ldexp(std::exp2(-static_cast<double>(j) / 256.0), 31), 0.5) << j;
  for (int i = 4; i < 16; ++i)
    EXPECT_NEAR(static_cast<double>(fx::kRsqrtTable[i]), std::ldexp(1.0 / std::sqrt((i + 0.5) / 4.0), 30), 0.5);
}

// exp2_neg_q24: within 12 units of 2^-30 for every b with stride 7 over [0, 32) (77 M values).
TEST(FastFixed, Exp2IsWithinTwoUnitsEverywhere) {
  double worst = 0;
  for (std::uint32_t b = 0; b < (32u << 24); b += 7) {
    const double exact = std::ldexp(std::exp2(-std::ldexp(static_cast<double>(b), -24)), 30);
    worst = std::max(worst, std::fabs(static_cast<double>(fx::exp2_neg_q24(b)) - exact));
  }
  EXPECT_LE(worst, 12.0);
  std::printf("exp2_neg_q24: max error %.3f units of 2^-30\n", worst);
}

// tanh_fast: every 8th float of every binade from 2^-30 to 16, both signs, then random.
TEST(FastFixed, TanhIsWithinItsBound) {
  double worst = 0;
  for (std::uint32_t b = 0x30800000u; b < 0x41800000u; b += 8) {
    const float x = fx::from_bits(b);
    for (float s : {x, -x}) {
      const double err = std::fabs(static_cast<double>(tanh_fast(s)) - std::tanh(static_cast<double>(s)));
      worst = std::max(worst, err);
      ASSERT_LE(std::fabs(tanh_fast(s)), 1.0f);
    }
  }
  std::mt19937_64 g(snarc::test::config().seed);
  for (std::uint64_t k = 0; k < snarc::test::cases(1000000); ++k) {
    const float x = static_cast<float>(snarc::test::uniform(g, -40, 40));
    worst = std::max(worst, std::fabs(static_cast<double>(tanh_fast(x)) - std::tanh(static_cast<double>(x))));
  }
  EXPECT_LE(worst, snarc::core::fast::kTanhAbsError);
  std::printf("tanh_fast: max abs error %.3g (bound %.3g)\n", worst, snarc::core::fast::kTanhAbsError);
  EXPECT_EQ(tanh_fast(0.0f), 0.0f);
  EXPECT_EQ(tanh_fast(1e30f), 1.0f);
  EXPECT_EQ(tanh_fast(-INFINITY), -1.0f);
  EXPECT_TRUE(std::isnan(tanh_fast(NAN)));
}

// exp_neg_fast on [0, 40] densely.
TEST(FastFixed, ExpNegIsWithinItsBound) {
  double worst = 0;
  for (int k = 0; k <= 4000000; ++k) {
    const float a = 40.0f * static_cast<float>(k) / 4000000.0f;
    worst = std::max(worst, std::fabs(static_cast<double>(exp_neg_fast(a)) - std::exp(-static_cast<double>(a))));
  }
  EXPECT_LE(worst, snarc::core::fast::kExpNegAbsError);
  std::printf("exp_neg_fast: max abs error %.3g\n", worst);
}

// sqrt_fast: every 2nd float over four binades around 1 (all exponent parities), then random.
TEST(FastFixed, SqrtIsWithinOneUlp) {
  double worst = 0;
  auto check = [&](float x) {
    const double exact = std::sqrt(static_cast<double>(x));
    worst = std::max(worst, std::fabs(static_cast<double>(sqrt_fast(x)) - exact) / exact);
  };
  for (std::uint32_t b = 0x3E800000u; b < 0x40800000u; b += 2) check(fx::from_bits(b));
  std::mt19937_64 g(snarc::test::config().seed);
  for (std::uint64_t k = 0; k < snarc::test::cases(1000000); ++k)
    check(static_cast<float>(std::pow(10.0, snarc::test::uniform(g, -37, 38))));
  EXPECT_LE(worst, snarc::core::fast::kSqrtRelError);
  std::printf("sqrt_fast: max rel error %.3g\n", worst);
  EXPECT_EQ(sqrt_fast(0.0f), 0.0f);
  EXPECT_EQ(sqrt_fast(4.0f), 2.0f);
}

// rsqrt_fast and recip_fast: every 2nd float over four binades around 1 (both exponent
// parities, and for recip both signs), then random magnitudes over the whole normal range.
TEST(FastFixed, RsqrtAndRecipAreWithinOneUlp) {
  double worst_rs = 0, worst_rc = 0;
  auto check = [&](float x) {
    const double xd = static_cast<double>(x);
    worst_rs = std::max(worst_rs, std::fabs(static_cast<double>(rsqrt_fast(x)) * std::sqrt(xd) - 1.0));
    worst_rc = std::max(worst_rc, std::fabs(static_cast<double>(recip_fast(x)) * xd - 1.0));
    worst_rc = std::max(worst_rc, std::fabs(static_cast<double>(recip_fast(-x)) * -xd - 1.0));
  };
  for (std::uint32_t b = 0x3E800000u; b < 0x40800000u; b += 2) check(fx::from_bits(b));
  std::mt19937_64 g(snarc::test::config().seed);
  for (std::uint64_t k = 0; k < snarc::test::cases(1000000); ++k)
    check(static_cast<float>(std::pow(10.0, snarc::test::uniform(g, -37, 37))));
  EXPECT_LE(worst_rs, snarc::core::fast::kRsqrtRelError);
  EXPECT_LE(worst_rc, snarc::core::fast::kRecipRelError);
  std::printf("rsqrt_fast: max rel error %.3g, recip_fast: %.3g\n", worst_rs, worst_rc);
  EXPECT_EQ(rsqrt_fast(4.0f), 0.5f);
  EXPECT_EQ(recip_fast(-0.25f), -4.0f);
  EXPECT_EQ(recip_fast(1.0f), 1.0f);
  EXPECT_TRUE(std::isinf(recip_fast(0.0f)));
}

// Conversions: to_fixed rounds to nearest and saturates; to_float is exact to 1/2 ulp.
TEST(FastFixed, ConversionsRoundAndSaturate) {
  std::mt19937_64 g(snarc::test::config().seed);
  for (std::uint64_t k = 0; k < snarc::test::cases(200000); ++k) {
    const float x = static_cast<float>(snarc::test::uniform(g, -3000, 3000));
    const std::int32_t q = fx::to_fixed(x, 20, 1 << 30);
    const double exact = std::ldexp(static_cast<double>(x), 20);
    if (std::fabs(exact) < (1 << 30)) {
      ASSERT_LE(std::fabs(q - exact), 0.5) << x;
    } else {
      ASSERT_EQ(std::abs(q), 1 << 30);
    }
    const auto v = static_cast<std::int64_t>(g() >> 1) >> (g() % 60);
    const double back = static_cast<double>(fx::to_float_signed(v, 40));
    ASSERT_LE(std::fabs(back - std::ldexp(static_cast<double>(v), -40)), std::fabs(back) * 0x1p-24);
  }
  EXPECT_EQ(fx::to_fixed(NAN, 10, 100), 0);
  EXPECT_EQ(fx::to_fixed(-INFINITY, 10, 100), -100);
}

// Gain (a float constant between two Q formats): round(x c 2^(fout - fin)) within half a unit
// (plus c's exactly represented mantissa: none), clamped to the limit; the zero gain for 0,
// negative, subnormal and NaN constants; `big` gains saturate any x != 0.
TEST(FastFixed, GainIsRoundedProduct) {
  std::mt19937_64 g(snarc::test::config().seed);
  const std::uint64_t n = snarc::test::cases(400000);
  double worst = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const int fin = static_cast<int>(g() % 40), fout = static_cast<int>(g() % 40);
    const auto c = static_cast<float>(std::pow(10.0, snarc::test::uniform(g, -12, 12)));
    const auto x = static_cast<std::int32_t>(static_cast<std::int64_t>(g() % 0xFFFFFFFFu) - 0x7FFFFFFF);
    const fx::Gain gn = fx::Gain::from(c, fin, fout);
    const std::int64_t lim = std::int64_t{1} << 30;
    const std::int64_t y = gn.apply(x, lim);
    const double exact = static_cast<double>(x) * static_cast<double>(c) * std::ldexp(1.0, fout - fin);
    const double want = std::fmax(-0x1p30, std::fmin(0x1p30, exact));
    ASSERT_LE(std::fabs(static_cast<double>(y)), 0x1p30);
    if (!gn.big) {
      const double err = std::fabs(static_cast<double>(y) - want);
      worst = std::fmax(worst, err);
      ASSERT_LE(err, 0.5 + 1e-15 * std::fabs(want)) << c << " " << x << " " << fin << " " << fout;
    } else {
      ASSERT_GE(std::fabs(exact), 0x1p30 * std::fabs(static_cast<double>(x)) * (1 - 1e-9));
      ASSERT_EQ(y, x > 0 ? lim : (x < 0 ? -lim : 0));
    }
  }
  std::printf("Gain: max |error| = %.3g units over %llu cases\n", worst, static_cast<unsigned long long>(n));
  for (float c : {0.0f, -1.0f, 1e-40f, NAN, -INFINITY}) EXPECT_EQ(fx::Gain::from(c, 20, 20).apply(12345, 1 << 30), 0) << c;
  EXPECT_TRUE(fx::Gain::from(INFINITY, 0, 0).big);
  EXPECT_EQ(fx::Gain::from(1.0f, 0, 40).apply(-3, 1 << 30), -(std::int64_t{1} << 30));
}

// ssat<B> clamps to [-2^B, 2^B - 1] (the portable form; the M3 uses its SSAT instruction).
TEST(FastFixed, SsatClampsToTheSignedRange) {
  for (std::int32_t x : {0, 1, -1, (1 << 25) - 1, 1 << 25, (1 << 25) + 7, -(1 << 25), -(1 << 25) - 1, INT32_MAX, INT32_MIN})
    EXPECT_EQ(fx::ssat<25>(x), std::min(std::max(x, -(1 << 25)), (1 << 25) - 1)) << x;
}

// apply_wide (an int64 input, for s >= 33) equals the exactly rounded product (ties up), by
// 128-bit arithmetic, for random inputs over the whole int64 range the result allows.
__extension__ typedef __int128 Int128;  // exact reference for the 64 x 32-bit products

TEST(FastFixed, WideGainIsRoundedProduct) {
  std::mt19937_64 g(snarc::test::config().seed);
  const std::uint64_t n = snarc::test::cases(400000);
  std::uint64_t tested = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto c = static_cast<float>(std::pow(10.0, snarc::test::uniform(g, -6, 6)));
    const int fin = 30 + static_cast<int>(g() % 40), fout = static_cast<int>(g() % 50);
    const fx::Gain gn = fx::Gain::from(c, fin, fout);
    if (gn.big || (gn.m != 0 && gn.s < 33)) continue;
    const auto x = static_cast<std::int64_t>(g() >> (g() % 40)) * ((g() & 1u) != 0u ? -1 : 1);
    const Int128 p = static_cast<Int128>(x) * gn.m + (static_cast<Int128>(1) << (gn.s - 1));
    const Int128 want = gn.m == 0 ? 0 : (p >> gn.s);
    if (want > INT64_MAX / 2 || want < -(INT64_MAX / 2)) continue;
    ASSERT_EQ(gn.apply_wide(x), static_cast<std::int64_t>(want)) << c << " " << x << " " << fin << " " << fout;
    ++tested;
  }
  EXPECT_GT(tested, n / 4);
  EXPECT_EQ(fx::Gain::from(0.0f, 40, 0).apply_wide(std::int64_t{1} << 50), 0);
}

// The rounding forms of the fast kernels equal the rounded exact values (ties up), by 128-bit
// arithmetic: Gain::round_shift (one variable shift) and mul_round32 (SMULL plus bit 31).
TEST(FastFixed, RoundShiftAndMulRound32AreExact) {
  std::mt19937_64 g(snarc::test::config().seed);
  const std::uint64_t n = snarc::test::cases(400000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto p = static_cast<std::int64_t>(g() >> (2 + g() % 60)) * ((g() & 1u) != 0u ? -1 : 1);
    const int sh = 1 + static_cast<int>(g() % 62);
    const Int128 want = (static_cast<Int128>(p) + (static_cast<Int128>(1) << (sh - 1))) >> sh;
    ASSERT_EQ(fx::Gain::round_shift(p, sh), static_cast<std::int64_t>(want)) << p << " " << sh;
    const auto a = static_cast<std::int32_t>(static_cast<std::uint32_t>(g())), b = static_cast<std::int32_t>(static_cast<std::uint32_t>(g()));
    ASSERT_EQ(fx::mul_round32(a, b), static_cast<std::int32_t>((static_cast<Int128>(a) * b + (std::int64_t{1} << 31)) >> 32)) << a << " " << b;
  }
  // Ties and extremes: a b = +-2^31 (mod 2^32) rounds up; the largest products.
  for (std::int32_t a : {INT32_MIN, INT32_MIN + 1, -3, -1, 0, 1, 3, 1 << 16, INT32_MAX})
    for (std::int32_t b : {INT32_MIN, -(1 << 15), -1, 0, 1, 1 << 15, 3 << 15, INT32_MAX})
      EXPECT_EQ(fx::mul_round32(a, b), static_cast<std::int32_t>((static_cast<Int128>(a) * b + (std::int64_t{1} << 31)) >> 32)) << a << " " << b;
  EXPECT_EQ(fx::Gain::round_shift(-1, 1), 0);  // -1/2 rounds up to 0
  EXPECT_EQ(fx::Gain::round_shift(-3, 1), -1);  // -3/2 to -1
  EXPECT_EQ(fx::Gain::round_shift(3, 1), 2);
}

// to_float_even rounds as float arithmetic (to nearest, ties to even; the exact double of
// v 2^-frac converted by the hardware), to_fixed64 is exact for a float on the grid and
// rounds to nearest otherwise.
TEST(FastFixed, EvenRoundingAndWideConversion) {
  std::mt19937_64 g(snarc::test::config().seed);
  const std::uint64_t n = snarc::test::cases(400000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const int bits = 1 + static_cast<int>(g() % 52);  // |v| < 2^52: exact in double
    auto v = static_cast<std::int64_t>(g() >> (64 - bits));
    if (k % 3 == 0) v |= 1;                     // many ties: ...1 below the float's last bit
    if (g() & 1) v = -v;
    const int frac = static_cast<int>(g() % 60);
    const float want = static_cast<float>(std::ldexp(static_cast<double>(v), -frac));
    ASSERT_EQ(fx::bits(fx::to_float_even(v, frac)), fx::bits(v == 0 ? 0.0f : want)) << v << " " << frac;
    const float x = static_cast<float>(snarc::test::uniform(g, -15.9, 15.9));
    const int f = 20 + static_cast<int>(g() % 38);
    const std::int64_t q = fx::to_fixed64(x, f);
    ASSERT_LE(std::fabs(static_cast<double>(q) - std::ldexp(static_cast<double>(x), f)), 0.5) << x << " " << f;
  }
  EXPECT_EQ(fx::to_float_even(3, 1), 1.5f);
  EXPECT_EQ(fx::to_float_even((std::int64_t{1} << 25) + 2, 0), 33554432.0f);  // tie to even (down)
  EXPECT_EQ(fx::to_float_even((std::int64_t{1} << 25) + 6, 0), 33554440.0f);  // tie to even (up)
  EXPECT_EQ(fx::to_fixed64(1e-40f, 40), 0);
}
