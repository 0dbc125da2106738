// The fixed-point RBF layer against the double RbfNetwork: evaluated sigma within
// kSigmaAbsError, and every centre it skips has sigma < 2^-31 (for any input).
#include "snarc/core/fast/fixed_rbf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fast/fast_fixture.hpp"
#include "test_config.hpp"

namespace core = snarc::core;
using snarc::test::uniform;

template <std::size_t L>
void check_layer(std::uint64_t cases) {
  const auto pf = snarc::test::fast::trajectory_params<L>();
  const auto pd = snarc::test::fast::to_double(pf);
  core::fast::FixedRbf<2, L> rbf;
  ASSERT_EQ(rbf.configure(pf.network), core::Status::Ok);
  std::mt19937_64 g(snarc::test::config().seed + L);
  double worst = 0, worst_skipped = 0;
  std::size_t evaluated = 0;
  for (std::uint64_t k = 0; k < cases; ++k) {
    // Near the reference (the usual case), off it by up to 1, or anywhere (|x| <= 1e4).
    const auto r = snarc::test::fast::ref(uniform(g, 0, 7));
    const int mode = static_cast<int>(k % 3);
    const double spread = mode == 0 ? 0.01 : (mode == 1 ? 1.0 : 0.0);
    core::Vec<float, 2> a{}, b{}, c{};
    for (std::size_t i = 0; i < 2; ++i) {
      if (mode == 2) {
        const double m = std::pow(10.0, uniform(g, -3, 4));
        a[i] = static_cast<float>((g() & 1) ? m : -m);
        b[i] = static_cast<float>(uniform(g, -20, 20));
        c[i] = static_cast<float>(uniform(g, -20, 20));
      } else {
        a[i] = static_cast<float>(r.q[i] + uniform(g, -spread, spread));
        b[i] = static_cast<float>(r.qd[i] + uniform(g, -spread, spread));
        c[i] = static_cast<float>(r.qdd[i] + uniform(g, -spread, spread));
      }
    }
    std::uint16_t idx[L];
    std::uint32_t sig[L];
    std::uint64_t s1 = 0, s2 = 0;
    const std::size_t n = rbf.evaluate(a, b, c, idx, sig, s1, s2);
    core::Vec<double, L> exact{};
    pd.network.evaluate(core::RbfNetwork<double, 2, L>::input({a[0], a[1]}, {b[0], b[1]}, {c[0], c[1]}), exact);
    bool on[L] = {};
    std::uint64_t sum = 0, sum_sq = 0;
    for (std::size_t m = 0; m < n; ++m) {
      on[idx[m]] = true;
      sum += sig[m];
      sum_sq += (static_cast<std::uint64_t>(sig[m]) * sig[m] + (1u << 30) - 1) >> 30;
      worst = std::max(worst, std::fabs(std::ldexp(static_cast<double>(sig[m]), -30) - exact[idx[m]]));
    }
    ASSERT_EQ(sum, s1);
    ASSERT_EQ(sum_sq, s2);
    ASSERT_EQ((core::fast::FixedRbf<2, L>::sum2(sig, n)), s2);
    for (std::size_t j = 0; j < L; ++j)
      if (!on[j]) worst_skipped = std::max(worst_skipped, exact[j]);
    evaluated += n;
  }
  EXPECT_LE(worst, core::fast::kSigmaAbsError);
  EXPECT_LE(worst_skipped, 0x1p-31 * 1.01);
  std::printf("L = %zu: max |sigma error| %.3g (bound %.3g), max skipped sigma %.3g, evaluated %.1f of %zu\n", L,
              worst, core::fast::kSigmaAbsError, worst_skipped, static_cast<double>(evaluated) / static_cast<double>(cases), L);
}

TEST(FastRbf, MatchesDoubleWithinBound16) { check_layer<16>(snarc::test::cases(100000)); }
TEST(FastRbf, MatchesDoubleWithinBound32) { check_layer<32>(snarc::test::cases(100000)); }
TEST(FastRbf, MatchesDoubleWithinBound64) { check_layer<64>(snarc::test::cases(50000)); }

// Narrow widths: only the neighbours of the current phase are evaluated, still within bound.
TEST(FastRbf, NarrowWidthsEvaluateFewNeurons) {
  auto p = snarc::test::fast::trajectory_params<64>();
  p.network.set_width(p.network.width[0] / 4.0f);
  core::fast::FixedRbf<2, 64> rbf;
  ASSERT_EQ(rbf.configure(p.network), core::Status::Ok);
  const auto r = snarc::test::fast::ref(1.0);
  std::uint16_t idx[64];
  std::uint32_t sig[64];
  std::uint64_t s1 = 0, s2 = 0;
  const auto f = [](double v) { return static_cast<float>(v); };
  const std::size_t n = rbf.evaluate({f(r.q[0]), f(r.q[1])}, {f(r.qd[0]), f(r.qd[1])}, {f(r.qdd[0]), f(r.qdd[1])}, idx, sig, s1, s2);
  EXPECT_LT(n, 32u);
  std::printf("width/4: %zu of 64 neurons evaluated\n", n);
}
