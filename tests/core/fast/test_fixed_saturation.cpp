// Error bound of the fixed-point saturations (include/snarc/core/fast/fixed_saturation.hpp)
// against Saturation<double>, on dense grids (strided floats of every binade from 2^-30 to
// beyond L + 9w, both signs) and random samples, for the scenario's saturations and extremes.
#include "snarc/core/fast/fixed_saturation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "test_config.hpp"

namespace core = snarc::core;
namespace fx = snarc::core::fast::fx;
using snarc::core::SaturationKind;
using snarc::core::fast::FastSaturation;
using snarc::core::fast::kSaturationRelError;

namespace {

core::Saturation<float> sat(SaturationKind k, float M, float L) {
  core::Saturation<float> s;
  s.kind = k;
  s.M = M;
  s.L = L;
  return s;
}

// Max |s_fast - s| / M over the grid and random arguments; asserts |s_fast| <= M and oddness.
double worst_error(const core::Saturation<float>& s, std::uint64_t random_cases) {
  EXPECT_EQ(s.validate(), core::Status::Ok);
  const FastSaturation f = FastSaturation::from(s);
  core::Saturation<double> d;
  d.kind = s.kind;
  d.M = static_cast<double>(s.M);
  d.L = static_cast<double>(s.L);
  double worst = 0;
  const auto check = [&](float x) {
    const float y = f.value(x);
    const double err = std::fabs(static_cast<double>(y) - d.value(static_cast<double>(x)));
    worst = err > worst ? err : worst;
    EXPECT_LE(std::fabs(y), s.M) << "x = " << x;
    EXPECT_EQ(fx::bits(f.value(-x)), fx::bits(y) ^ 0x80000000u) << "x = " << x;
  };
  const float top = s.kind == SaturationKind::LinearTanh ? s.L + 9.0f * (s.M - s.L) : 9.0f * s.M;
  const std::uint32_t hi = fx::bits(top * 4.0f);
  for (std::uint32_t b = 0x30800000u; b < hi; b += 61) check(fx::from_bits(b));
  std::mt19937_64 g(snarc::test::config().seed);
  for (std::uint64_t k = 0; k < random_cases; ++k)
    check(static_cast<float>(snarc::test::uniform(g, -2.0 * static_cast<double>(top), 2.0 * static_cast<double>(top))));
  return worst / static_cast<double>(s.M);
}

}  // namespace

TEST(FastSaturation, WithinItsBound) {
  struct Case {
    const char* name;
    core::Saturation<float> s;
  } cases[] = {
      {"paper error sat (29), M 0.1 L 0.05", sat(SaturationKind::LinearTanh, 0.1f, 0.05f)},
      {"paper control sat (29), M 6 L 4.8", sat(SaturationKind::LinearTanh, 6.0f, 4.8f)},
      {"tanh type, M 1", sat(SaturationKind::Tanh, 1.0f, 0.5f)},
      {"tanh type, M 24", sat(SaturationKind::Tanh, 24.0f, 0.5f)},
      {"(29), narrow tanh zone, L = 0.999 M", sat(SaturationKind::LinearTanh, 2.0f, 1.998f)},
      {"(29), narrow linear zone, L = 1e-6 M", sat(SaturationKind::LinearTanh, 3.0f, 3e-6f)},
      {"(29), tiny, M 1e-6", sat(SaturationKind::LinearTanh, 1e-6f, 4e-7f)},
      {"(29), large, M 1e4", sat(SaturationKind::LinearTanh, 1e4f, 7e3f)},
  };
  for (const Case& c : cases) {
    const double w = worst_error(c.s, snarc::test::cases(200000));
    EXPECT_LE(w, kSaturationRelError) << c.name;
    std::printf("%-40s max |error| / M = %.3g (bound %.3g)\n", c.name, w, kSaturationRelError);
  }
}

TEST(FastSaturation, LinearZoneIsExactAndSpecialValuesPass) {
  const FastSaturation f = FastSaturation::from(sat(SaturationKind::LinearTanh, 0.1f, 0.05f));
  for (float x : {0.0f, -0.0f, 1e-30f, 0.01f, -0.0312f, 0.05f, -0.05f})
    EXPECT_EQ(fx::bits(f.value(x)), fx::bits(x)) << x;
  EXPECT_EQ(f.value(INFINITY), 0.1f);
  EXPECT_EQ(f.value(-INFINITY), -0.1f);
  EXPECT_EQ(f.value(1e30f), 0.1f);
  EXPECT_TRUE(std::isnan(f.value(NAN)));
  const FastSaturation id = FastSaturation::from(sat(SaturationKind::Identity, 1.0f, 0.5f));
  EXPECT_EQ(id.value(123.0f), 123.0f);
  // Monotone across the knee: s is C1 there, the fixed-point branch must not step back.
  const FastSaturation c = FastSaturation::from(sat(SaturationKind::LinearTanh, 6.0f, 4.8f));
  float prev = c.value(4.8f);
  for (std::uint32_t b = fx::bits(4.8f) + 1; b < fx::bits(4.8f) + 4096; ++b) {
    const float y = c.value(fx::from_bits(b));
    EXPECT_GE(y, prev) << fx::from_bits(b);
    prev = y;
  }
}

// The fixed-input forms used by the fixed-point signal path (fixed_signals.hpp): value_q on
// Q26 angles (every 97th unit up to 4 (L + 9 w), both signs) within the bound plus one unit of
// Q26, |s| <= M; value_frac and value_frac_q on their own Q(frac) input within the bound. Saturations with
// M 2^26 >= 2^30 are refused by set_input_format (the controller then stays in float).
TEST(FastSaturation, FixedInputFormsWithinTheirBounds) {
  const core::Saturation<float> cases[] = {
      sat(SaturationKind::LinearTanh, 0.1f, 0.05f), sat(SaturationKind::LinearTanh, 6.0f, 4.8f),
      sat(SaturationKind::Tanh, 1.0f, 0.5f),        sat(SaturationKind::LinearTanh, 2.0f, 1.998f),
      sat(SaturationKind::LinearTanh, 3.0f, 3e-6f), sat(SaturationKind::LinearTanh, 1e-6f, 4e-7f),
      sat(SaturationKind::Tanh, 24.0f, 0.5f),       sat(SaturationKind::LinearTanh, 1e4f, 7e3f)};
  for (const auto& s : cases) {
    FastSaturation f = FastSaturation::from(s);
    core::Saturation<double> d{s.kind, static_cast<double>(s.M), static_cast<double>(s.L)};
    const double M = static_cast<double>(s.M);
    const bool ok = f.set_input_format(26);
    EXPECT_EQ(ok, std::ldexp(M, 26) < 0x1p30) << s.M;
    if (ok) {
      const double top = s.kind == SaturationKind::LinearTanh ? d.L + 9.0 * (M - d.L) : 9.0 * M;
      const auto hi = static_cast<std::int64_t>(std::fmin(std::ldexp(4.0 * top, 26), 0x1p30));
      double worst = 0;
      for (std::int64_t x = 0; x <= hi; x += 1 + hi / 2000003) {
        const auto xq = static_cast<std::int32_t>(x);
        const std::int32_t y = f.value_q(xq);
        const double err = std::fabs(std::ldexp(y, -26) - d.value(std::ldexp(static_cast<double>(x), -26)));
        worst = std::fmax(worst, err);
        ASSERT_LE(std::ldexp(y, -26), M) << x;
        ASSERT_EQ(f.value_q(-xq), -y) << x;
      }
      EXPECT_LE(worst, kSaturationRelError * M + 0x1p-26) << s.M;
      std::printf("value_q   M %-8g max |error| = %.3g (bound %.3g)\n", M, worst, kSaturationRelError * M + 0x1p-26);
    }
    const std::int64_t tq = f.top_q();
    double worst = 0, worst_q = 0;
    for (std::int64_t x = -tq - 1000; x <= tq + 1000; x += 1 + tq / 1000003) {
      const float y = f.value_frac(x);
      const double want = d.value(std::ldexp(static_cast<double>(x), -f.frac));
      worst = std::fmax(worst, std::fabs(static_cast<double>(y) - want));
      ASSERT_LE(std::fabs(y), s.M) << x;
      // The same in Q(frac), without the float (the controller's fixed-point sum of (10)).
      const double yq = std::ldexp(static_cast<double>(f.value_frac_q(x)), -f.frac);
      worst_q = std::fmax(worst_q, std::fabs(yq - want));
      ASSERT_LE(std::fabs(yq), M) << x;
      ASSERT_EQ(f.value_frac_q(-x), -f.value_frac_q(x)) << x;
    }
    EXPECT_LE(worst, kSaturationRelError * M) << s.M;
    EXPECT_LE(worst_q, kSaturationRelError * M) << s.M;
    std::printf("value_frac M %-8g max |error| / M = %.3g (bound %.3g)\n", M, worst / M, kSaturationRelError);
  }
}
