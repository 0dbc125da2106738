// AnalyticPlant2: energy conservation / dissipation, inverse dynamics, determinism, step
// handling, stiction sanity, inductance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "snarc/plant/analytic_plant2.hpp"
#include "snarc/sim/trajectory.hpp"

using namespace snarc::plant;

namespace {
// Arm only: no motor, no damping, no friction.
AnalyticPlant2Params conservative(ArmKind kind) {
  AnalyticPlant2Params p;
  p.arm = kind;
  p.D = {0.0, 0.0};
  p.motors_enabled = false;
  for (auto& f : p.friction) f.model = FrictionModel::None;
  return p;
}
}  // namespace

// Unforced, undamped, frictionless: energy constant to RK4 accuracy over 5 s, both arms.
TEST(AnalyticPlant2, EnergyConserved) {
  for (ArmKind kind : {ArmKind::Scara2, ArmKind::Vertical2}) {
    AnalyticPlant2 plant(conservative(kind));
    ASSERT_EQ(plant.status(), PlantStatus::Ok);
    plant.reset({0.3, -0.5}, {2.0, -3.0});
    const double e0 = plant.energy();
    double worst = 0;
    for (int k = 0; k < 5000; ++k) {
      plant.advance(1e-3 * k, 1e-3, {0.0, 0.0});
      ASSERT_EQ(plant.last_status(), PlantStatus::Ok);
      worst = std::fmax(worst, std::fabs(plant.energy() - e0));
    }
    EXPECT_LT(worst, 1e-9 * std::fmax(1.0, std::fabs(e0))) << "kind " << static_cast<int>(kind);
  }
}

// Same with motors present but Kb = 0 and no rotor damping (u = 0 gives no torque): the
// reflected rotor inertia is part of the conserved energy.
TEST(AnalyticPlant2, EnergyConservedWithPassiveRotors) {
  AnalyticPlant2Params p = conservative(ArmKind::Vertical2);
  p.motors_enabled = true;
  for (auto& m : p.motor) {
    m.Kb = 0.0;
    m.bm = 0.0;
  }
  AnalyticPlant2 plant(p);
  plant.reset({-1.0, 0.5}, {0.0, 0.0});
  const double e0 = plant.energy();
  for (int k = 0; k < 3000; ++k) plant.advance(1e-3 * k, 1e-3, {0.0, 0.0});
  EXPECT_NEAR(plant.energy(), e0, 1e-9 * std::fabs(e0));
  EXPECT_GT(std::fabs(plant.q()[0] + 1.0), 0.1);  // it did move
}

// With motors (back-EMF, shorted at u = 0), damping and friction: energy never increases.
TEST(AnalyticPlant2, EnergyDecreasesWithDissipation) {
  for (FrictionModel fm : {FrictionModel::Smooth, FrictionModel::Stiction}) {
    AnalyticPlant2Params p;
    p.arm = ArmKind::Vertical2;
    for (auto& f : p.friction) f.model = fm;
    AnalyticPlant2 plant(p);
    plant.reset({0.0, 0.0}, {1.0, -1.0});
    double e = plant.energy();
    const double e0 = e;
    for (int k = 0; k < 3000; ++k) {
      plant.advance(1e-3 * k, 1e-3, {0.0, 0.0});
      ASSERT_EQ(plant.last_status(), PlantStatus::Ok);
      EXPECT_LE(plant.energy(), e + 1e-9);
      e = plant.energy();
    }
    EXPECT_LT(e, e0 - 1.0);
  }
}

// inverse_dynamics_voltage is the exact inverse: reset onto the path, advance a tiny step
// with that voltage, the mean acceleration is the reference acceleration (to O(h)).
TEST(AnalyticPlant2, InverseDynamicsVoltageIsExactInverse) {
  for (ArmKind kind : {ArmKind::Scara2, ArmKind::Vertical2}) {
    AnalyticPlant2Params p;  // smooth friction, quasi-static motors, no disturbance
    p.arm = kind;
    p.h_int = 1e-7;
    for (auto& m : p.motor) m.u_max = 1e3;  // no clamping in this check
    AnalyticPlant2 plant(p);
    const snarc::sim::InfinityPath path{};
    for (int k = 0; k < 63; ++k) {
      snarc::sim::Reference<2> r;
      ASSERT_TRUE(path.joint(0.1 * k, r));
      Vec<2> u{};
      ASSERT_TRUE(plant.inverse_dynamics_voltage(r.q, r.qd, r.qdd, u));
      plant.reset(r.q, r.qd);
      plant.advance(0.0, 1e-7, u);
      for (std::size_t j = 0; j < 2; ++j)
        EXPECT_NEAR((plant.qd()[j] - r.qd[j]) / 1e-7, r.qdd[j], 1e-4 * (1 + std::fabs(r.qdd[j])));
    }
  }
}

// Open loop with u from inverse_dynamics_voltage at the plant's own state: the plant
// follows the path (the drift comes only from holding u over each 0.1 ms step).
TEST(AnalyticPlant2, InverseDynamicsVoltageFollowsReference) {
  AnalyticPlant2Params p;
  for (auto& m : p.motor) m.u_max = 1e3;
  AnalyticPlant2 plant(p);
  const snarc::sim::InfinityPath path{};
  snarc::sim::Reference<2> r;
  ASSERT_TRUE(path.joint(0.0, r));
  plant.reset(r.q, r.qd);
  const double h = 1e-4;
  double worst_q = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t = h * k;
    ASSERT_TRUE(path.joint(t, r));
    Vec<2> u{};
    ASSERT_TRUE(plant.inverse_dynamics_voltage(plant.q(), plant.qd(), r.qdd, u));
    plant.advance(t, h, u);
    ASSERT_TRUE(path.joint(t + h, r));
    for (std::size_t j = 0; j < 2; ++j)
      worst_q = std::fmax(worst_q, std::fabs(plant.q()[j] - r.q[j]));
  }
  EXPECT_LT(worst_q, 1e-2);  // rad after 2 s open loop
}

// Two plants fed the same inputs are bit-identical (with random disturbance and stiction).
TEST(AnalyticPlant2, AdvanceIsDeterministic) {
  AnalyticPlant2Params p;
  p.arm = ArmKind::Vertical2;
  p.friction[0].model = FrictionModel::Stiction;
  p.motor[1].Lm = 1e-3;
  p.disturbance[0].rand_std = 0.5;
  p.disturbance[1].sin_amp = 0.3;
  AnalyticPlant2 a(p), b(p);
  a.reset({0.1, 0.2}, {0.0, 0.0});
  b.reset({0.1, 0.2}, {0.0, 0.0});
  for (int k = 0; k < 2000; ++k) {
    const Vec<2> u{6.0 * std::sin(1e-3 * k), -4.0 * std::cos(2e-3 * k)};
    a.advance(1e-3 * k, 1e-3, u);
    b.advance(1e-3 * k, 1e-3, u);
  }
  EXPECT_EQ(std::memcmp(a.q().data(), b.q().data(), sizeof(double) * 2), 0);
  EXPECT_EQ(std::memcmp(a.qd().data(), b.qd().data(), sizeof(double) * 2), 0);
  EXPECT_EQ(std::memcmp(a.current().data(), b.current().data(), sizeof(double) * 2), 0);
}

// A step h that h_int does not divide, h <= 0, or NaN input is rejected without change.
TEST(AnalyticPlant2, RejectsBadSteps) {
  AnalyticPlant2 plant{AnalyticPlant2Params{}};
  plant.reset({0.1, 0.2}, {0.3, 0.4});
  plant.advance(0.0, 1.5e-4, {1.0, 1.0});
  EXPECT_EQ(plant.last_status(), PlantStatus::StepNotMultiple);
  EXPECT_EQ(plant.q()[0], 0.1);
  plant.advance(0.0, 0.0, {1.0, 1.0});
  EXPECT_EQ(plant.last_status(), PlantStatus::InvalidStep);
  plant.advance(0.0, 1e-3, {std::nan(""), 1.0});
  EXPECT_EQ(plant.last_status(), PlantStatus::NonFiniteInput);
  EXPECT_EQ(plant.qd()[1], 0.4);
  plant.advance(0.0, 1e-3, {1.0, 1.0});  // 10 substeps
  EXPECT_EQ(plant.last_status(), PlantStatus::Ok);
  AnalyticPlant2Params bad;
  bad.motor[1].R = 0.0;
  const AnalyticPlant2 b(bad);
  EXPECT_EQ(b.status(), PlantStatus::InvalidParams);
  EXPECT_STREQ(b.validation().part, "motor");
  EXPECT_EQ(b.validation().index, 1);
  EXPECT_STREQ(b.validation().field, "R");
  Vec<2> u{};
  EXPECT_FALSE(b.inverse_dynamics_voltage({0, 0}, {0, 0}, {0, 0}, u));
}

// Stiction: a small voltage holds the joint at rest, a large one breaks it free; a joint
// coasting to rest stops and stays stopped (no chatter blow-up under RK4).
TEST(AnalyticPlant2, StictionSane) {
  AnalyticPlant2Params p;
  for (auto& f : p.friction) {
    f.model = FrictionModel::Stiction;
    f.Fc = 0.5;
    f.Fs = 0.8;
  }
  AnalyticPlant2 plant(p);
  const DcMotorParams& m = p.motor[0];
  const double u_hold = 0.5 * p.friction[0].Fs * m.R / (m.eta * m.n * m.Kt);
  plant.reset({0.0, 1.0}, {0.0, 0.0});
  for (int k = 0; k < 1000; ++k) plant.advance(1e-3 * k, 1e-3, {u_hold, 0.0});
  EXPECT_LT(std::fabs(plant.q()[0]), 1e-5);
  EXPECT_LT(std::fabs(plant.applied_torque()[0] - 0.4), 1e-9);
  for (int k = 0; k < 500; ++k) plant.advance(1.0 + 1e-3 * k, 1e-3, {10 * u_hold, 0.0});
  EXPECT_GT(plant.q()[0], 0.01);
  for (int k = 0; k < 3000; ++k) plant.advance(1.5 + 1e-3 * k, 1e-3, {0.0, 0.0});
  const double q_stop = plant.q()[0];
  EXPECT_LT(std::fabs(plant.qd()[0]), p.friction[0].v_band);
  for (int k = 0; k < 1000; ++k) plant.advance(4.5 + 1e-3 * k, 1e-3, {0.0, 0.0});
  EXPECT_LT(std::fabs(plant.q()[0] - q_stop), 1e-5);
}

// With inductance the current settles to the quasi-static value (tau_e = Lm/R = 0.5 ms).
TEST(AnalyticPlant2, InductanceSettlesToQuasiStatic) {
  AnalyticPlant2Params p;
  p.motor[0].Lm = 1e-3;
  p.motor[1].Lm = 1e-3;
  AnalyticPlant2 plant(p);
  plant.reset({0.0, 1.0}, {0.0, 0.0});
  EXPECT_EQ(plant.current()[0], 0.0);
  for (int k = 0; k < 20; ++k) plant.advance(1e-3 * k, 1e-3, {5.0, -5.0});
  const DcMotorParams& m = p.motor[0];
  // Remaining gap is the lag (Lm/R) di/dt of a still-accelerating joint: about 1 %.
  EXPECT_NEAR(plant.current()[0], current_quasi_static(m, 5.0, plant.qd()[0]), 0.02);
  EXPECT_GT(plant.current()[0], 0.5);
  // And the motion is close to the quasi-static plant (20 ms run, 0.5 ms current rise).
  AnalyticPlant2 qs{AnalyticPlant2Params{}};
  qs.reset({0.0, 1.0}, {0.0, 0.0});
  for (int k = 0; k < 20; ++k) qs.advance(1e-3 * k, 1e-3, {5.0, -5.0});
  EXPECT_NEAR(plant.q()[0], qs.q()[0], 0.05 * std::fabs(qs.q()[0]));
}
