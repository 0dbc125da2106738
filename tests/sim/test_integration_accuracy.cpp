// Integration accuracy of the shipped integration (issue 17): the paper-like closed loop with
// the scenario files' default (dopri5, tolerance 1e-10, steps up to one sample) and with RK4 at
// 1e-4 s against RK4 at 1e-5 s (the reference), over a short run. The bounds are those of
// docs/performance.md ("Integration accuracy").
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

using snarc::plant::Integrator;

Gap gap_to_reference(Integrator integrator, double h, double tolerance, double duration) {
  auto s = snarc::test::paper_like(duration);
  s.final_window = duration / 2;
  s.pwm_bits = 0;  // no PWM quantisation: a rounding-size difference must not flip a PWM step
  auto ref = s;
  s.plant.integrator = integrator;
  s.plant.h_int = h;
  s.plant.tolerance = tolerance;
  ref.plant.integrator = Integrator::Rk4;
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

// The scenario files' default (tests/io/test_loader.cpp checks that the loader gives these).
TEST(IntegrationAccuracy, ShippedIntegratorAgainstFineReference) {
  const Gap g = gap_to_reference(Integrator::Dopri5, 1e-3, 1e-10, 1.0);
  std::printf("dopri5 1e-10 vs rk4 1e-5, 1 s: max |dq| %.3g rad, task rms relative %.3g\n", g.q, g.rms);
  // Measured 1.2e-12 rad and 4.6e-12 (docs/performance.md).
  EXPECT_LE(g.q, 1e-10);
  EXPECT_LE(g.rms, 1e-10);
  // The test can tell settings apart: a loose tolerance is visibly worse.
  const Gap loose = gap_to_reference(Integrator::Dopri5, 1e-3, 1e-5, 1.0);
  std::printf("dopri5 1e-5 vs rk4 1e-5, 1 s: max |dq| %.3g rad\n", loose.q);
  EXPECT_GT(loose.q, 100 * g.q);
}

// RK4 at the C++ default step (1e-4 s, also the scenario default for integrator: rk4).
TEST(IntegrationAccuracy, Rk4DefaultStepAgainstFineReference) {
  const double h = snarc::sim::PlantSpec{}.h_int;
  ASSERT_EQ(h, 1e-4) << "the C++ default changed: re-measure the bounds";
  const Gap g = gap_to_reference(Integrator::Rk4, h, 1e-10, 1.0);
  std::printf("rk4 %g vs 1e-5, 1 s: max |dq| %.3g rad, task rms relative %.3g\n", h, g.q, g.rms);
  // RK4's error falls as h^4: measured 8.4e-10 rad and 1.8e-10 (docs/performance.md).
  EXPECT_LE(g.q, 5e-9);
  EXPECT_LE(g.rms, 1e-8);
  const Gap coarse = gap_to_reference(Integrator::Rk4, 1e-3, 1e-10, 1.0);
  std::printf("rk4 1e-3 vs 1e-5, 1 s: max |dq| %.3g rad, task rms relative %.3g\n", coarse.q, coarse.rms);
  EXPECT_GT(coarse.q, 100 * g.q);
}

}  // namespace
