// Voltage the default plant needs to follow the default infinity path (inverse dynamics
// along one period): printed for the docs and checked against the 24 V supply.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <cstdio>

#include "snarc/plant/analytic_plant2.hpp"
#include "snarc/sim/trajectory.hpp"

using namespace snarc::plant;
using snarc::sim::InfinityPath;
using snarc::sim::Reference;

// Peak and rms of u_i over one period at 1 ms spacing.
TEST(PlantVoltageBudget, DefaultPlantOnDefaultPath) {
  const AnalyticPlant2 plant{AnalyticPlant2Params{}};
  ASSERT_EQ(plant.status(), PlantStatus::Ok);
  const InfinityPath path{};
  ASSERT_TRUE(path.check().ok);
  const double T = 2.0 * std::numbers::pi;
  const int n = 6284;
  double peak[2]{0, 0}, sq[2]{0, 0}, tpk[2]{0, 0}, taupk[2]{0, 0};
  for (int k = 0; k < n; ++k) {
    const double t = T * k / n;
    Reference<2> r;
    ASSERT_TRUE(path.joint(t, r));
    Vec<2> u{};
    ASSERT_TRUE(plant.inverse_dynamics_voltage(r.q, r.qd, r.qdd, u));
    for (std::size_t j = 0; j < 2; ++j) {
      const DcMotorParams& m = plant.params().motor[j];
      const double tau = (u[j] - back_emf(m, r.qd[j])) / m.R * m.eta * m.n * m.Kt;
      taupk[j] = std::fmax(taupk[j], std::fabs(tau));
      if (std::fabs(u[j]) > peak[j]) {
        peak[j] = std::fabs(u[j]);
        tpk[j] = t;
      }
      sq[j] += u[j] * u[j];
    }
  }
  for (std::size_t j = 0; j < 2; ++j) {
    const double rms = std::sqrt(sq[j] / n);
    std::printf("joint %zu: peak |u| = %.3f V at t = %.3f s, rms u = %.3f V, peak |tau| = %.3f N m\n",
                j + 1, peak[j], tpk[j], rms, taupk[j]);
    EXPECT_LT(peak[j], 0.9 * 24.0);
    EXPECT_GT(rms, 2.0);
    EXPECT_LT(rms, 15.0);
  }
}
