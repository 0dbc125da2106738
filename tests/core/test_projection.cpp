// Projection (2): the estimate never leaves its set; Proj(zeta) = zeta inside; on the
// boundary the outward component is removed.
#include "snarc/core/projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_config.hpp"

using snarc::core::Interval;
using snarc::core::Mat;
using snarc::core::WeightSet;
using snarc::core::WeightSetKind;
using snarc::test::uniform;

namespace {
constexpr std::size_t kN = 3, kL = 8;
using WS = WeightSet<double, kN, kL>;
using W = Mat<double, kN, kL>;

W random_matrix(std::mt19937_64& g, double scale) {
  W w{};
  for (auto& r : w)
    for (auto& v : r) v = uniform(g, -scale, scale);
  return w;
}

WS make_set(WeightSetKind kind) {
  WS ws;
  ws.kind = kind;
  ws.bound = {0.7, 1.5, 3.0};
  return ws;
}
}  // namespace

class ProjectionKinds : public ::testing::TestWithParam<WeightSetKind> {};

TEST_P(ProjectionKinds, EstimateNeverLeavesTheSetOverRandomUpdates) {
  std::mt19937_64 g(snarc::test::config().seed);
  const WS ws = make_set(GetParam());
  W w{};
  const std::uint64_t n = snarc::test::cases(100000);
  for (std::uint64_t k = 0; k < n; ++k) {
    const W d = random_matrix(g, k % 7 == 0 ? 50.0 : 0.5);  // some huge updates
    for (std::size_t i = 0; i < kN; ++i)
      for (std::size_t j = 0; j < kL; ++j) w[i][j] += d[i][j];
    ws.project(w, kL);
    ASSERT_TRUE(ws.contains(w, kL)) << "update " << k;
  }
}

TEST_P(ProjectionKinds, SampledProjectionIsIdentityInsideAndNearestOutside) {
  std::mt19937_64 g(snarc::test::config().seed + 1);
  const WS ws = make_set(GetParam());
  for (int k = 0; k < 2000; ++k) {
    W w = random_matrix(g, 0.05);  // well inside every set
    const W w0 = w;
    ws.project(w, kL);
    EXPECT_EQ(w, w0);
    // Outside: the projection is no farther from any point of the set than the original is
    // (non-expansiveness towards a random inside point), and it lands inside.
    W x = random_matrix(g, 5.0);
    W px = x;
    ws.project(px, kL);
    EXPECT_TRUE(ws.contains(px, kL));
    double d_orig = 0, d_proj = 0;
    for (std::size_t i = 0; i < kN; ++i)
      for (std::size_t j = 0; j < kL; ++j) {
        d_orig += (x[i][j] - w0[i][j]) * (x[i][j] - w0[i][j]);
        d_proj += (px[i][j] - w0[i][j]) * (px[i][j] - w0[i][j]);
      }
    EXPECT_LE(d_proj, d_orig + 1e-12);
  }
}

TEST_P(ProjectionKinds, OperatorPassesZetaInsideAndRemovesOutwardPartOnBoundary) {
  std::mt19937_64 g(snarc::test::config().seed + 2);
  const WS ws = make_set(GetParam());
  for (int k = 0; k < 2000; ++k) {
    const W zeta = random_matrix(g, 1.0);
    // Inside: unchanged.
    const W inside = random_matrix(g, 0.05);
    EXPECT_EQ(ws.rate(inside, zeta, kL), zeta);
    // On the boundary: project a far point onto the set, then the rate has no outward part.
    W b = random_matrix(g, 10.0);
    ws.project(b, kL);
    // Put it exactly on the boundary for the ball kinds (projection rounds slightly inside).
    if (GetParam() == WeightSetKind::RowBall)
      for (std::size_t i = 0; i < kN; ++i) {
        const double n = WS::row_norm(b, i, kL);
        for (auto& v : b[i]) v *= ws.bound[i] / n;
      }
    if (GetParam() == WeightSetKind::Frobenius) {
      const double n = WS::frobenius(b, kL);
      for (auto& r : b)
        for (auto& v : r) v *= ws.bound[0] / n;
    }
    const W r = ws.rate(b, zeta, kL);
    if (GetParam() == WeightSetKind::RowBall) {
      for (std::size_t i = 0; i < kN; ++i) {
        double bz = 0, br = 0;
        for (std::size_t j = 0; j < kL; ++j) {
          bz += b[i][j] * zeta[i][j];
          br += b[i][j] * r[i][j];
        }
        if (bz > 0) EXPECT_NEAR(br, 0.0, 1e-12);  // outward normal component removed
        else EXPECT_EQ(r[i], zeta[i]);          // pointing inwards: unchanged
      }
    } else if (GetParam() == WeightSetKind::Frobenius) {
      double bz = 0, br = 0;
      for (std::size_t i = 0; i < kN; ++i)
        for (std::size_t j = 0; j < kL; ++j) {
          bz += b[i][j] * zeta[i][j];
          br += b[i][j] * r[i][j];
        }
      if (bz > 0) EXPECT_NEAR(br, 0.0, 1e-12);
      else EXPECT_EQ(r, zeta);
    } else {
      for (std::size_t i = 0; i < kN; ++i)
        for (std::size_t j = 0; j < kL; ++j) {
          const bool at_hi = b[i][j] >= ws.bound[i], at_lo = b[i][j] <= -ws.bound[i];
          if ((at_hi && zeta[i][j] > 0) || (at_lo && zeta[i][j] < 0)) EXPECT_EQ(r[i][j], 0.0);
          else EXPECT_EQ(r[i][j], zeta[i][j]);
        }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllSets, ProjectionKinds,
                         ::testing::Values(WeightSetKind::RowBall, WeightSetKind::Box, WeightSetKind::Frobenius));

TEST(Projection, IntervalProjectionAndOperator) {
  const Interval<double> in{0.0, 2.0};
  EXPECT_EQ(in.project(-1.0), 0.0);
  EXPECT_EQ(in.project(3.0), 2.0);
  EXPECT_EQ(in.project(1.2), 1.2);
  EXPECT_EQ(in.project(NAN), 0.0);
  EXPECT_EQ(in.rate(1.0, 5.0), 5.0);
  EXPECT_EQ(in.rate(2.0, 5.0), 0.0);
  EXPECT_EQ(in.rate(2.0, -5.0), -5.0);
  EXPECT_EQ(in.rate(0.0, -5.0), 0.0);
  std::mt19937_64 g(snarc::test::config().seed + 3);
  double a = 0;
  for (std::uint64_t k = 0; k < snarc::test::cases(100000); ++k) {
    a = in.project(a + uniform(g, -1, 1.2));
    ASSERT_TRUE(in.contains(a));
  }
}

TEST(Projection, NonFiniteEntriesAreRemoved) {
  WS ws = make_set(WeightSetKind::RowBall);
  W w{};
  w[0][0] = INFINITY;
  w[1][2] = NAN;
  ws.project(w, kL);
  EXPECT_TRUE(ws.contains(w, kL));
  for (auto& r : w)
    for (double v : r) EXPECT_TRUE(std::isfinite(v));
}
