// Monte Carlo: draws stay within the declared ranges, statistics are right on hand-computed
// data, and results are identical for any thread count with the same seed.
#include "snarc/sim/montecarlo.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "paper_like.hpp"

using snarc::sim::monte_carlo;
using snarc::sim::MonteCarloOptions;

TEST(MonteCarlo, SummaryStatistics) {
  const auto s = snarc::sim::summarize({4, 1, 3, 2, 5});
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.p95, 4.8);  // type-7 quantile: 4 + 0.8 (5 - 4)
  EXPECT_DOUBLE_EQ(s.worst, 5.0);
}

TEST(MonteCarlo, DrawsStayWithinTheirRanges) {
  auto s = snarc::test::paper_like(2.0);
  s.uncertainty.mass = 0.2;
  s.uncertainty.motor = 0.1;
  s.uncertainty.initial_q = 0.05;
  bool varied = false;
  for (std::size_t k = 0; k < 200; ++k) {
    const auto d = snarc::sim::draw_scenario(s, 7, k);
    EXPECT_GE(d.plant.arm.m1, 0.8 * s.plant.arm.m1);
    EXPECT_LE(d.plant.arm.m1, 1.2 * s.plant.arm.m1);
    EXPECT_GE(d.plant.joints[1].motor.Kt, 0.9 * s.plant.joints[1].motor.Kt);
    EXPECT_LE(d.plant.joints[1].motor.Kt, 1.1 * s.plant.joints[1].motor.Kt);
    EXPECT_LE(std::fabs(d.q0[0] - s.q0[0]), 0.05);
    varied = varied || d.plant.arm.m1 != s.plant.arm.m1;
    // The same (seed, k) gives the same draw.
    EXPECT_EQ(snarc::sim::draw_scenario(s, 7, k).plant.arm.m2, d.plant.arm.m2);
  }
  EXPECT_TRUE(varied);
}

TEST(MonteCarlo, IdenticalForAnyThreadCount) {
  auto s = snarc::test::paper_like(2.0);
  s.final_window = 1.0;
  s.uncertainty.mass = 0.2;
  s.uncertainty.friction = 0.3;
  s.uncertainty.initial_q = 0.05;
  MonteCarloOptions o;
  o.runs = 6;
  o.seed = 42;
  o.threads = 1;
  const auto one = monte_carlo(s, o);
  o.threads = 2;
  const auto two = monte_carlo(s, o);
  ASSERT_EQ(one.controllers.size(), two.controllers.size());
  for (std::size_t k = 0; k < o.runs; ++k)
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_EQ(one.runs[k][0].joints[j].rms_e, two.runs[k][0].joints[j].rms_e);
      EXPECT_EQ(one.runs[k][0].joints[j].e_f, two.runs[k][0].joints[j].e_f);
    }
  EXPECT_EQ(one.controllers[0].joints[0].e_f.p95, two.controllers[0].joints[0].e_f.p95);
  EXPECT_GT(one.controllers[0].joints[0].rms_e.std, 0.0);  // the draws did differ
}
