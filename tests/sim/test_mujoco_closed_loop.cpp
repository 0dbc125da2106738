// Cross-check of the two plant backends in closed loop: the paper's controller on the 2-link
// SCARA simulated by the analytic model and by MuJoCo (models/scara2.xml, the same
// parameters), same controller, same inputs. Both integrate RK4 at 0.1 ms with the drive
// forces re-evaluated at every stage, so the trajectories agree to round-off; the documented
// tolerance (docs/mujoco.md) is 1e-6 rad on q over 10 s.
#include <gtest/gtest.h>

#include <cmath>

#include "paper_like.hpp"
#include "snarc/sim/simulator.hpp"

TEST(MujocoClosedLoop, SameControllerSameTrajectoryAsTheAnalyticPlant) {
  auto analytic = snarc::test::paper_like(10.0);
  analytic.final_window = 2.0;
  auto mj = analytic;
  mj.plant.kind = snarc::sim::PlantKind::Mujoco;
  mj.plant.model = std::string(SNARC_MODELS_DIR) + "/scara2.xml";
  mj.plant.joints[0].mujoco_joint = "joint1";
  mj.plant.joints[1].mujoco_joint = "joint2";
  ASSERT_EQ(snarc::sim::check_scenario(mj), "");
  const auto a = snarc::sim::simulate(analytic, 0);
  const auto b = snarc::sim::simulate(mj, 0);
  ASSERT_TRUE(a.completed && b.completed);
  ASSERT_EQ(a.series.q.size(), b.series.q.size());
  double dq = 0, du = 0;
  for (std::size_t k = 0; k < a.series.q.size(); ++k) {
    dq = std::fmax(dq, std::fabs(a.series.q[k] - b.series.q[k]));
    du = std::fmax(du, std::fabs(a.series.u_cmd[k] - b.series.u_cmd[k]));
  }
  std::printf("max |q_analytic - q_mujoco| = %.3g rad, max |u difference| = %.3g V over 10 s\n", dq, du);
  EXPECT_LT(dq, 1e-6);
  for (std::size_t j = 0; j < 2; ++j) EXPECT_NEAR(a.joints[j].e_f, b.joints[j].e_f, 1e-6);
}
