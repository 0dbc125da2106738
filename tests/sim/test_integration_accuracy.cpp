// Integration accuracy of the shipped plant step (issue 17): the paper-like closed loop with
// timing.plant_step = 1e-4 s (the default) against the same loop at 1e-5 s (the reference),
// over a short run. The bounds are those of docs/performance.md ("Integration accuracy").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "paper_like.hpp"
#include "snarc/sim/simulator.hpp"

namespace {

struct Gap {
  double q = 0;     // max |q - q_ref| over the run, rad
  double rms = 0;   // |task rms - reference| / reference
};

Gap gap_to_reference(double h, double duration) {
  auto s = snarc::test::paper_like(duration);
  s.final_window = duration / 2;
  s.pwm_bits = 0;  // no PWM quantisation: a rounding-size difference must not flip a PWM step
  auto ref = s;
  s.plant.h_int = h;
  ref.plant.h_int = 1e-5;
  const auto a = snarc::sim::simulate(s, 0);
  const auto b = snarc::sim::simulate(ref, 0);
  EXPECT_TRUE(a.completed);
  EXPECT_TRUE(b.completed);
  Gap g;
  for (std::size_t k = 0; k < a.series.q.size() && k < b.series.q.size(); ++k)
    g.q = std::fmax(g.q, std::fabs(a.series.q[k] - b.series.q[k]));
  g.rms = std::fabs(a.task_rms_mm - b.task_rms_mm) / b.task_rms_mm;
  return g;
}

TEST(IntegrationAccuracy, ShippedPlantStepAgainstFineReference) {
  const double h = snarc::sim::PlantSpec{}.h_int;
  ASSERT_EQ(h, 1e-4) << "the shipped default changed: re-measure the bounds";
  const Gap g = gap_to_reference(h, 1.0);
  std::printf("plant_step %g vs 1e-5, 1 s: max |dq| %.3g rad, task rms relative %.3g\n", h, g.q, g.rms);
  // RK4's error falls as h^4: measured 8.4e-10 rad and 1.8e-10 (docs/performance.md).
  EXPECT_LE(g.q, 5e-9);
  EXPECT_LE(g.rms, 1e-8);
  // The test can tell steps apart: ten times coarser is visibly worse.
  const Gap coarse = gap_to_reference(1e-3, 1.0);
  std::printf("plant_step 1e-3 vs 1e-5, 1 s: max |dq| %.3g rad, task rms relative %.3g\n", coarse.q, coarse.rms);
  EXPECT_GT(coarse.q, 100 * g.q);
}

}  // namespace
