// The plant-stiffness check of sim::check_limits (issue 15, 5): a friction (or damping,
// back-EMF) slope too steep for the RK4 plant step is refused before the run, naming the part
// and the plant_step that would work; the shipped settings pass at 1e-4 s and at 1e-3 s.
#include <gtest/gtest.h>

#include <string>

#include "paper_like.hpp"
#include "snarc/sim/limits.hpp"

namespace {

using snarc::sim::check_limits;

TEST(Limits, ShippedFrictionPassesAtBothPlantSteps) {
  auto s = snarc::test::paper_like(2.0);
  EXPECT_EQ(check_limits(s), "");
  s.plant.h_int = 1e-3;
  EXPECT_EQ(check_limits(s), "");
}

TEST(Limits, SteepSmoothFrictionIsRefusedNamingTheStepThatWorks) {
  auto s = snarc::test::paper_like(2.0);
  s.plant.h_int = 1e-4;
  s.plant.joints[1].friction.v_eps = 1e-6;  // slope Fc / v_eps = 5e5 N m s/rad
  const std::string e = check_limits(s);
  EXPECT_NE(e.find("plant.joints[1].friction.v_eps"), std::string::npos) << e;
  EXPECT_NE(e.find("RK4 needs plant_step <="), std::string::npos) << e;
  // With dopri5 the same limit applies to its largest step, and the message says so.
  auto d = s;
  d.plant.integrator = snarc::plant::Integrator::Dopri5;
  EXPECT_NE(check_limits(d).find("dopri5 needs a largest step plant_step <="), std::string::npos) << check_limits(d);
  // The stated step passes (and the check scales with the step: 10x wider v_eps, 10x coarser step).
  const double h = std::stod(e.substr(e.find("plant_step <= ") + 14));
  ASSERT_GT(h, 0);
  s.plant.h_int = h * 0.99;
  EXPECT_EQ(check_limits(s), "");
  s.plant.h_int = h * 1.01;
  EXPECT_NE(check_limits(s), "");
  s.plant.joints[1].friction.v_eps = 1e-5;
  s.plant.h_int = h * 9.9;
  EXPECT_EQ(check_limits(s), "");
}

TEST(Limits, FastStictionRelaxationIsRefused) {
  auto s = snarc::test::paper_like(2.0);
  s.plant.joints[0].friction.model = snarc::plant::FrictionModel::Stiction;
  s.plant.joints[0].friction.stick_relax_time = 1e-5;  // 1e5 1/s against 1e-4 s
  const std::string e = check_limits(s);
  EXPECT_NE(e.find("plant.joints[0].friction.stick_relax_time"), std::string::npos) << e;
}

}  // namespace
