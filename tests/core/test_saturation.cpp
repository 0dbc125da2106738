// Definition 1 / Lemma 1 properties of every saturation function, on seeded random samples.
#include "snarc/core/saturation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "test_config.hpp"

using snarc::core::Saturation;
using snarc::core::SaturationKind;
using snarc::core::Status;
using snarc::test::uniform;

namespace {

// The functions under test: bounded ones with several (M, L) and the identity.
std::vector<Saturation<double>> functions() {
  return {{SaturationKind::Tanh, 1.0, 0.0},        {SaturationKind::Tanh, 0.05, 0.0},
          {SaturationKind::Tanh, 24.0, 0.0},       {SaturationKind::LinearTanh, 1.0, 0.5},
          {SaturationKind::LinearTanh, 0.3, 0.01}, {SaturationKind::LinearTanh, 12.0, 11.0},
          {SaturationKind::Identity, 1.0, 0.0}};
}

// Integral_0^xi s(k r) dr by composite Simpson's rule (accurate to ~1e-12 here).
double integral(const Saturation<double>& s, double k, double xi) {
  const int n = 2000;
  const double h = xi / n;
  double acc = s.value(0.0) + s.value(k * xi);
  for (int i = 1; i < n; ++i) acc += (i % 2 ? 4.0 : 2.0) * s.value(k * i * h);
  return acc * h / 3.0;
}

}  // namespace

TEST(Saturation, ValidateRejectsBadParameters) {
  EXPECT_EQ((Saturation<double>{SaturationKind::Tanh, 0.0, 0.0}.validate()), Status::InvalidSaturationBound);
  EXPECT_EQ((Saturation<double>{SaturationKind::Tanh, -1.0, 0.0}.validate()), Status::InvalidSaturationBound);
  EXPECT_EQ((Saturation<double>{SaturationKind::Tanh, NAN, 0.0}.validate()), Status::InvalidSaturationBound);
  EXPECT_EQ((Saturation<double>{SaturationKind::LinearTanh, 1.0, 1.0}.validate()), Status::InvalidSaturationKnee);
  EXPECT_EQ((Saturation<double>{SaturationKind::LinearTanh, 1.0, 2.0}.validate()), Status::InvalidSaturationKnee);
  EXPECT_EQ((Saturation<double>{SaturationKind::LinearTanh, 1.0, 0.0}.validate()), Status::InvalidSaturationKnee);
  EXPECT_EQ((Saturation<double>{SaturationKind::LinearTanh, 1.0, 0.5}.validate()), Status::Ok);
  EXPECT_EQ((Saturation<double>{SaturationKind::Identity, -1.0, 5.0}.validate()), Status::Ok);
}

TEST(Saturation, Eq29IsLinearInsideAndC1AtTheKnees) {
  const Saturation<double> s{SaturationKind::LinearTanh, 2.0, 0.7};
  for (double x : {-0.7, -0.3, 0.0, 0.2, 0.7}) {
    EXPECT_DOUBLE_EQ(s.value(x), x);
    EXPECT_DOUBLE_EQ(s.derivative(x), 1.0);
  }
  for (double knee : {-0.7, 0.7}) {
    const double h = 1e-7;
    EXPECT_NEAR(s.value(knee + h), s.value(knee - h), 3e-7);           // continuous
    EXPECT_NEAR(s.derivative(knee + h), s.derivative(knee - h), 1e-9);  // C1
    EXPECT_NEAR((s.value(knee + h) - s.value(knee)) / h, 1.0, 1e-6);  // slope 1 from outside
  }
  // Outside, the closed form of (29).
  EXPECT_NEAR(s.value(1.5), 0.7 + 1.3 * std::tanh(0.8 / 1.3), 1e-15);
  EXPECT_NEAR(s.value(-1.5), -0.7 + 1.3 * std::tanh(-0.8 / 1.3), 1e-15);
}

TEST(Saturation, DerivativeMatchesFiniteDifferences) {
  std::mt19937_64 g(snarc::test::config().seed);
  for (const auto& s : functions()) {
    for (int k = 0; k < 2000; ++k) {
      const double x = uniform(g, -5.0 * s.M, 5.0 * s.M);
      const double h = 1e-6 * s.M;
      EXPECT_NEAR(s.derivative(x), (s.value(x + h) - s.value(x - h)) / (2 * h), 1e-6) << x;
    }
  }
}

TEST(Saturation, Lemma1ItemsOnRandomSamples) {
  std::mt19937_64 g(snarc::test::config().seed + 1);
  const std::uint64_t n = snarc::test::cases(20000);
  for (const auto& s : functions()) {
    const double sm = s.max_slope();
    const double span = 10.0 * s.M;
    for (std::uint64_t c = 0; c < n; ++c) {
      const double x = uniform(g, -span, span);
      const double y = uniform(g, -span, span);
      const double k1 = uniform(g, 0.01, 10.0);
      const double k2 = uniform(g, 0.01, 10.0);
      const double sx = s.value(x);
      // Definition 1: sign, bound; Lemma 1 item 3: 0 < s' <= s'_M.
      if (x != 0.0) {
        EXPECT_GT(x * sx, 0.0);
      }
      if (s.bounded()) {
        EXPECT_LT(std::abs(sx), s.M + 1e-12);
      }
      EXPECT_GT(s.derivative(x), 0.0);
      EXPECT_LE(s.derivative(x), sm);
      // Item 1: y (s(x + y) - s(x)) > 0 (strictly increasing), for steps the double resolves.
      // (Only where double resolves the difference: within 5 tanh widths of the linear zone.)
      const double resolvable = s.kind == SaturationKind::LinearTanh ? s.L + 5 * (s.M - s.L) : 5 * s.M;
      if (std::abs(y) > 1e-9 * s.M && std::abs(x) < resolvable && std::abs(x + y) < resolvable) {
        EXPECT_GT(y * (s.value(x + y) - sx), 0.0) << x << " " << y;
      }
      // Item 7: |s(k1 x + k2 y) - s(k2 y)| <= s'_M k1 |x|, |s(k1 x) - s(k1 x - k2 y)| <= s'_M k2 |y|.
      EXPECT_LE(std::abs(s.value(k1 * x + k2 * y) - s.value(k2 * y)), sm * k1 * std::abs(x) * (1 + 1e-12) + 1e-12);
      EXPECT_LE(std::abs(s.value(k1 * x) - s.value(k1 * x - k2 * y)), sm * k2 * std::abs(y) * (1 + 1e-12) + 1e-12);
      // Item 8: |s(k1 x)| <= s'_M k1 |x|; item 10: s^2(x) <= s'_M^2 x^2.
      EXPECT_LE(std::abs(s.value(k1 * x)), sm * k1 * std::abs(x) * (1 + 1e-12));
      EXPECT_LE(sx * sx, sm * sm * x * x * (1 + 1e-12));
    }
  }
}

TEST(Saturation, Lemma1Item4IntegralBounds) {
  std::mt19937_64 g(snarc::test::config().seed + 2);
  const std::uint64_t n = snarc::test::cases(200);
  for (const auto& s : functions()) {
    const double sm = s.max_slope();
    for (std::uint64_t c = 0; c < n; ++c) {
      const double xi = uniform(g, -5.0 * s.M, 5.0 * s.M);
      const double k1 = uniform(g, 0.05, 5.0);
      const double in = integral(s, k1, xi);
      const double skx = s.value(k1 * xi);
      // Item 4 (and 5: positive for xi != 0).
      EXPECT_LE(skx * skx / (2 * k1 * sm), in * (1 + 1e-9) + 1e-12);
      EXPECT_LE(in, k1 * sm * xi * xi / 2 * (1 + 1e-9) + 1e-12);
      if (std::abs(xi) > 1e-6) {
        EXPECT_GT(in, 0.0);
      }
    }
  }
}

TEST(Saturation, Item2SlopeVanishesAtInfinityForBoundedKinds) {
  for (const auto& s : functions()) {
    if (!s.bounded()) continue;
    EXPECT_LT(s.derivative(60.0 * s.M), 1e-20);
    EXPECT_LT(s.derivative(-60.0 * s.M), 1e-20);
  }
}

TEST(Saturation, FloatInstantiationAgreesWithDouble) {
  const Saturation<float> sf{SaturationKind::LinearTanh, 2.0f, 0.5f};
  const Saturation<double> sd{SaturationKind::LinearTanh, 2.0, 0.5};
  for (double x = -6; x <= 6; x += 0.01)
    EXPECT_NEAR(static_cast<double>(sf.value(static_cast<float>(x))), sd.value(x), 1e-6);
}
