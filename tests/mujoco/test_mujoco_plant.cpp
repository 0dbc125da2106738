// Cross-checks of the MuJoCo backend against the analytic models, plus loading, URDF,
// independence of instances and error reporting.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "snarc/mujoco/mujoco_plant.hpp"
#include "snarc/plant/analytic_plant2.hpp"
#include "snarc/plant/arm2.hpp"
#include "snarc/plant/rng.hpp"

#include "alloc_counter.hpp"

namespace sm = snarc::mujoco;
namespace sp = snarc::plant;

namespace {

const std::string kModels = SNARC_MODELS_DIR;
const std::string kData = SNARC_MUJOCO_TEST_DATA;

// Drives mirroring AnalyticPlant2Params: motor, D, friction, disturbance of each joint.
sm::MujocoPlantParams scara_params(const sp::AnalyticPlant2Params& a, const std::string& file,
                                   sm::Stepping stepping = sm::Stepping::Rk4Stages) {
  sm::MujocoPlantParams p;
  p.model_path = file;
  p.stepping = stepping;
  for (std::size_t k = 0; k < 2; ++k) {
    sm::JointDrive j;
    j.joint = k == 0 ? "joint1" : "joint2";
    j.motor_enabled = a.motors_enabled;
    j.motor = a.motor[k];
    j.damping = a.D[k];
    j.friction = a.friction[k];
    j.disturbance = a.disturbance[k];
    p.joints.push_back(j);
  }
  return p;
}

// Bare rigid arm: no motor, no damping, no friction.
sm::MujocoPlantParams bare_params(const std::string& file, std::size_t n) {
  sm::MujocoPlantParams p;
  p.model_path = file;
  for (std::size_t k = 0; k < n; ++k) {
    sm::JointDrive j;
    j.joint = "joint" + std::to_string(k + 1);
    j.motor_enabled = false;
    j.friction.model = sp::FrictionModel::None;
    p.joints.push_back(j);
  }
  return p;
}

// Open-loop test voltage: two sinusoids, zero-order hold at 1 kHz.
sp::Vec<2> test_voltage(double t) {
  return {30.0 * std::sin(2.0 * M_PI * 0.7 * t), 8.0 * std::sin(2.0 * M_PI * 1.3 * t + 0.4)};
}

struct Diff {
  double q = 0.0, qd = 0.0, tau = 0.0;
  double excursion = 0.0;  // largest |q - q0| of plant b, rad
};

// Run both plants with the same input; return the largest differences.
Diff run_open_loop(sp::Plant<2>& a, sp::Plant<2>& b, double seconds, double h = 1e-3) {
  Diff d;
  a.reset({0.1, -0.2}, {0.0, 0.0});
  b.reset({0.1, -0.2}, {0.0, 0.0});
  const long steps = std::lround(seconds / h);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * h;
    const auto u = test_voltage(t);
    a.advance(t, h, u);
    b.advance(t, h, u);
    for (std::size_t i = 0; i < 2; ++i) {
      d.q = std::max(d.q, std::abs(a.q()[i] - b.q()[i]));
      d.qd = std::max(d.qd, std::abs(a.qd()[i] - b.qd()[i]));
      d.tau = std::max(d.tau, std::abs(a.applied_torque()[i] - b.applied_torque()[i]));
      d.excursion = std::max(d.excursion, std::abs(b.q()[i] - (i == 0 ? 0.1 : -0.2)));
    }
  }
  return d;
}

}  // namespace

// (a) M(q) and C(q, qd) qd of scara2.xml against the closed-form Scara2, random states.
TEST(MujocoScara2, InertiaAndBiasMatchAnalytic) {
  sm::MujocoPlant<2> mj(bare_params(kModels + "/scara2.xml", 2));
  const sp::Scara2 arm;
  sp::Rng rng(11);
  double worst_m = 0.0, worst_c = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const sp::Vec<2> q{rng.uniform() * 2 * M_PI - M_PI, rng.uniform() * 2 * M_PI - M_PI};
    const sp::Vec<2> qd{rng.uniform() * 6 - 3, rng.uniform() * 6 - 3};
    const auto m_mj = mj.mass_matrix(q);
    const auto m_an = arm.M(q);
    const auto c_mj = mj.bias_forces(q, qd);
    const auto cm = arm.C(q, qd);
    const sp::Vec<2> c_an{cm[0][0] * qd[0] + cm[0][1] * qd[1], cm[1][0] * qd[0] + cm[1][1] * qd[1]};
    const double m_scale = std::abs(m_an[0][0]);
    const double c_scale = std::max(1.0, std::abs(c_an[0]) + std::abs(c_an[1]));
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t j = 0; j < 2; ++j)
        worst_m = std::max(worst_m, std::abs(m_mj[i][j] - m_an[i][j]) / m_scale);
      worst_c = std::max(worst_c, std::abs(c_mj[i] - c_an[i]) / c_scale);
    }
  }
  RecordProperty("max_rel_err_M", std::to_string(worst_m));
  RecordProperty("max_rel_err_Cqd", std::to_string(worst_c));
  std::printf("scara2: max rel err M %.3e, C qd %.3e\n", worst_m, worst_c);
  EXPECT_LT(worst_m, 1e-12);
  EXPECT_LT(worst_c, 1e-12);
}

// (a') With motors the armature n^2 Jm adds to the diagonal only.
TEST(MujocoScara2, ArmatureIsReflectedRotorInertia) {
  const sp::AnalyticPlant2Params a;
  sm::MujocoPlant<2> mj(scara_params(a, kModels + "/scara2.xml"));
  sp::AnalyticPlant2 an(a);
  const sp::Vec<2> q{0.3, 1.1};
  const auto m_mj = mj.mass_matrix(q);
  const auto m_an = an.total_inertia(q);
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) EXPECT_NEAR(m_mj[i][j], m_an[i][j], 1e-12);
}

// (a'') Vertical2: gravity torque G(q) from the vertical2.xml model.
TEST(MujocoVertical2, GravityMatchesAnalytic) {
  sm::MujocoPlant<2> mj(bare_params(kModels + "/vertical2.xml", 2));
  const sp::Vertical2 arm;
  sp::Rng rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const sp::Vec<2> q{rng.uniform() * 6 - 3, rng.uniform() * 6 - 3};
    const sp::Vec<2> qd{rng.uniform() * 4 - 2, rng.uniform() * 4 - 2};
    const auto c = mj.bias_forces(q, qd);
    const auto cm = arm.C(q, qd);
    const auto g = arm.G(q);
    EXPECT_NEAR(c[0], cm[0][0] * qd[0] + cm[0][1] * qd[1] + g[0], 1e-10);
    EXPECT_NEAR(c[1], cm[1][0] * qd[0] + cm[1][1] * qd[1] + g[1], 1e-10);
  }
}

// (b) Same open-loop voltages into AnalyticPlant2 and MujocoPlant<2>, 3 s, RK4 at 1e-4 s.
TEST(MujocoScara2, OpenLoopMatchesAnalyticPlantStagewise) {
  sp::AnalyticPlant2Params a;  // defaults: motors, D, smooth friction
  a.disturbance[0].sin_amp = 0.5;
  a.disturbance[0].sin_omega = 3.0;
  sp::AnalyticPlant2 an(a);
  sm::MujocoPlant<2> mj(scara_params(a, kModels + "/scara2.xml"));
  const Diff d = run_open_loop(an, mj, 3.0);
  std::printf("open loop Rk4Stages: max |dq| %.3e rad, |dqd| %.3e rad/s, |dtau| %.3e N m\n",
              d.q, d.qd, d.tau);
  EXPECT_EQ(mj.last_status(), sm::PlantStatus::Ok);
  EXPECT_LT(d.q, 1e-9);
  EXPECT_LT(d.qd, 1e-8);
  EXPECT_LT(d.tau, 1e-8);
  // The arm really moved.
  std::printf("open loop excursion %.3f rad\n", d.excursion);
  EXPECT_GT(d.excursion, 0.5);
}

// (b') mj_step holds the drive force per MuJoCo step: first order, still close.
TEST(MujocoScara2, OpenLoopMatchesAnalyticPlantMjStep) {
  const sp::AnalyticPlant2Params a;
  sp::AnalyticPlant2 an(a);
  sm::MujocoPlant<2> mj(scara_params(a, kModels + "/scara2.xml", sm::Stepping::MjStep));
  const Diff d = run_open_loop(an, mj, 3.0);
  std::printf("open loop MjStep:    max |dq| %.3e rad, |dqd| %.3e rad/s, |dtau| %.3e N m\n",
              d.q, d.qd, d.tau);
  EXPECT_LT(d.q, 1e-3);
  EXPECT_LT(d.qd, 1e-2);
}

// Inverse dynamics in voltage agrees with the analytic plant's.
TEST(MujocoScara2, InverseDynamicsVoltageMatchesAnalytic) {
  const sp::AnalyticPlant2Params a;
  sp::AnalyticPlant2 an(a);
  sm::MujocoPlant<2> mj(scara_params(a, kModels + "/scara2.xml"));
  sp::Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const sp::Vec<2> q{rng.uniform() * 6 - 3, rng.uniform() * 6 - 3};
    const sp::Vec<2> qd{rng.uniform() * 4 - 2, rng.uniform() * 4 - 2};
    const sp::Vec<2> qdd{rng.uniform() * 20 - 10, rng.uniform() * 20 - 10};
    sp::Vec<2> u_an{}, u_mj{};
    ASSERT_TRUE(an.inverse_dynamics_voltage(q, qd, qdd, u_an));
    ASSERT_TRUE(mj.inverse_dynamics_voltage(q, qd, qdd, u_mj));
    EXPECT_NEAR(u_mj[0], u_an[0], 1e-9 * (1.0 + std::abs(u_an[0])));
    EXPECT_NEAR(u_mj[1], u_an[1], 1e-9 * (1.0 + std::abs(u_an[1])));
  }
}

// (c) arm6.xml: six joints, symmetric positive definite M, nonzero gravity, simulates.
TEST(MujocoArm6, LoadsWithSpdInertiaAndGravity) {
  sm::MujocoPlantParams p = bare_params(kModels + "/arm6.xml", 6);
  sm::MujocoPlant<6> arm(p);
  EXPECT_EQ(arm.sim().model()->nv, 6);
  EXPECT_EQ(arm.sim().model()->nu, 0);
  sp::Rng rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    sp::Vec<6> q{};
    for (auto& x : q) x = rng.uniform() * 3 - 1.5;
    auto m = arm.mass_matrix(q);
    // Symmetric, then Cholesky succeeds (positive definite).
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(m[i][j], m[j][i], 1e-12);
    for (std::size_t j = 0; j < 6; ++j) {
      double s = m[j][j];
      for (std::size_t k = 0; k < j; ++k) s -= m[j][k] * m[j][k];
      ASSERT_GT(s, 0.0);
      m[j][j] = std::sqrt(s);
      for (std::size_t i = j + 1; i < 6; ++i) {
        double r = m[i][j];
        for (std::size_t k = 0; k < j; ++k) r -= m[i][k] * m[j][k];
        m[i][j] = r / m[j][j];
      }
    }
  }
  // Gravity at the L-shaped zero pose loads the shoulder (joint 2), not the base (joint 1).
  const auto g = arm.bias_forces(sp::Vec<6>{}, sp::Vec<6>{});
  std::printf("arm6 gravity torque at q = 0: %.4f %.4f %.4f %.4f %.4f %.4f N m\n", g[0], g[1],
              g[2], g[3], g[4], g[5]);
  EXPECT_NEAR(g[0], 0.0, 1e-9);
  EXPECT_GT(std::abs(g[1]), 10.0);
  // Unpowered, damped: it sags under gravity and stays finite.
  arm.reset(sp::Vec<6>{}, sp::Vec<6>{});
  for (int k = 0; k < 200; ++k) arm.advance(k * 1e-3, 1e-3, sp::Vec<6>{});
  EXPECT_EQ(arm.last_status(), sm::PlantStatus::Ok);
  EXPECT_GT(std::abs(arm.q()[1]), 1e-3);
}

// (c') arm6 with motors: armature written from the motor params, voltage drives it.
TEST(MujocoArm6, MotorsSetArmature) {
  sm::MujocoPlantParams p = bare_params(kModels + "/arm6.xml", 6);
  for (auto& j : p.joints) {
    j.motor_enabled = true;
    j.friction = sp::FrictionParams{};
  }
  sm::MujocoPlant<6> arm(p);
  const double want = sp::reflected_inertia(sp::DcMotorParams{});
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(arm.sim().model()->dof_armature[k], want);
  arm.reset(sp::Vec<6>{}, sp::Vec<6>{});
  sp::Vec<6> u{};
  u.fill(5.0);
  for (int k = 0; k < 100; ++k) arm.advance(k * 1e-3, 1e-3, u);
  EXPECT_EQ(arm.last_status(), sm::PlantStatus::Ok);
  EXPECT_GT(arm.q()[0], 0.0);
  EXPECT_GT(arm.applied_torque()[0], 0.0);
}

// A drive without damping (NaN) keeps the model file's joint damping; a given one replaces it
// (arm6.xml: damping 5.801822 ... 0.215823 in the file; no motor, so nothing is added).
TEST(MujocoArm6, DampingNotGivenKeepsTheFilesValue) {
  const double file[6] = {5.801822, 9.496869, 3.980426, 0.411645, 0.427283, 0.215823};
  sm::MujocoPlantParams p = bare_params(kModels + "/arm6.xml", 6);
  p.joints[2].damping = 1.25;
  sm::MujocoPlant<6> arm(p);
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(arm.sim().model()->dof_damping[k], k == 2 ? 1.25 : file[k]) << k;
}

// (d) Two instances interleaved give bit-identical results to separate runs.
TEST(MujocoPlant, InstancesAreIndependent) {
  const sp::AnalyticPlant2Params a;
  const auto p = scara_params(a, kModels + "/scara2.xml");
  auto run = [&](sm::MujocoPlant<2>& x, double gain, int steps) {
    for (int k = 0; k < steps; ++k) {
      auto u = test_voltage(k * 1e-3);
      u[0] *= gain;
      u[1] *= gain;
      x.advance(k * 1e-3, 1e-3, u);
    }
  };
  sm::MujocoPlant<2> solo_a(p), solo_b(p);
  solo_a.reset({0.1, 0.2}, {0.0, 0.0});
  solo_b.reset({-0.5, 0.3}, {1.0, 0.0});
  run(solo_a, 1.0, 500);
  run(solo_b, -0.5, 500);

  sm::MujocoPlant<2> x(p), y(p);
  x.reset({0.1, 0.2}, {0.0, 0.0});
  y.reset({-0.5, 0.3}, {1.0, 0.0});
  for (int k = 0; k < 500; ++k) {
    auto u = test_voltage(k * 1e-3);
    x.advance(k * 1e-3, 1e-3, u);
    u[0] *= -0.5;
    u[1] *= -0.5;
    y.advance(k * 1e-3, 1e-3, u);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(x.q()[i], solo_a.q()[i]);
    EXPECT_EQ(x.qd()[i], solo_a.qd()[i]);
    EXPECT_EQ(y.q()[i], solo_b.q()[i]);
    EXPECT_EQ(y.qd()[i], solo_b.qd()[i]);
  }
}

// (e) A URDF loads with nu = 0, is driven through qfrc_applied and matches scara2.xml.
TEST(MujocoUrdf, LoadsWithoutActuatorsAndIsDriven) {
  const sp::AnalyticPlant2Params a;
  auto p = scara_params(a, kData + "/two_link.urdf");
  {
    // A URDF has no <option>: MuJoCo's default 2 ms step does not divide 1 ms.
    sm::MujocoPlant<2> coarse(p);
    EXPECT_DOUBLE_EQ(coarse.sim().timestep(), 2e-3);
    coarse.advance(0.0, 1e-3, {1.0, 1.0});
    EXPECT_EQ(coarse.last_status(), sm::PlantStatus::StepNotMultiple);
  }
  p.timestep = 1e-4;
  sm::MujocoPlant<2> urdf(p);
  EXPECT_EQ(urdf.sim().model()->nu, 0);
  EXPECT_EQ(urdf.sim().model()->nv, 2);
  sm::MujocoPlant<2> mjcf(scara_params(a, kModels + "/scara2.xml"));
  const Diff d = run_open_loop(urdf, mjcf, 1.0);
  std::printf("URDF vs MJCF: max |dq| %.3e rad\n", d.q);
  EXPECT_EQ(urdf.last_status(), sm::PlantStatus::Ok);
  EXPECT_GT(d.excursion, 0.1);
  EXPECT_LT(d.q, 1e-9);
}

// Torque limit clamps the link torque.
TEST(MujocoPlant, TorqueLimitClamps) {
  auto p = bare_params(kModels + "/scara2.xml", 2);
  p.joints[0].torque_limit = 2.0;
  sm::MujocoPlant<2> mj(p);
  mj.reset({0.0, 0.0}, {0.0, 0.0});
  mj.advance(0.0, 1e-3, {50.0, -1.0});
  EXPECT_DOUBLE_EQ(mj.applied_torque()[0], 2.0);
  EXPECT_DOUBLE_EQ(mj.applied_torque()[1], -1.0);
}

// Errors: file, joint names, sample period at construction; bad h at run time.
TEST(MujocoPlant, ReportsErrors) {
  auto p = bare_params(kData + "/does_not_exist.xml", 2);
  try {
    sm::MujocoPlant<2> bad(p);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.xml"), std::string::npos) << e.what();
  }
  p = bare_params(kModels + "/scara2.xml", 2);
  p.joints[1].joint = "elbow";
  EXPECT_THROW(sm::MujocoPlant<2>{p}, std::runtime_error);
  p = bare_params(kModels + "/scara2.xml", 2);
  EXPECT_THROW(sm::MujocoPlant<3>{p}, std::runtime_error);
  p.sample_period = 1.5e-4;
  EXPECT_THROW(sm::MujocoPlant<2>{p}, std::runtime_error);
  p.sample_period = 1e-3;
  sm::MujocoPlant<2> ok(p);
  ok.reset({0.2, 0.3}, {0.0, 0.0});
  ok.advance(0.0, 1.5e-4, {1.0, 1.0});
  EXPECT_EQ(ok.last_status(), sm::PlantStatus::StepNotMultiple);
  EXPECT_EQ(ok.q()[0], 0.2);
  ok.advance(0.0, 1e-3, {NAN, 1.0});
  EXPECT_EQ(ok.last_status(), sm::PlantStatus::NonFiniteInput);
  ok.advance(0.0, 1e-3, {1.0, 1.0});
  EXPECT_EQ(ok.last_status(), sm::PlantStatus::Ok);
}

// A malformed MJCF reports MuJoCo's parser message with the file name.
TEST(MujocoPlant, MalformedModelMessage) {
  const std::string path = ::testing::TempDir() + "snarc_bad_model.xml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("<mujoco><worldbody><body><joint name='j' type='hinge'/></body>", f);
  std::fclose(f);
  auto p = bare_params(path, 1);
  p.joints[0].joint = "j";
  try {
    sm::MujocoPlant<1> bad(p);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    std::printf("malformed model message: %s\n", what.c_str());
    EXPECT_NE(what.find(path), std::string::npos);
    EXPECT_NE(what.find("cannot load"), std::string::npos);
  }
  std::remove(path.c_str());
}

// A joint on a floating base (a free joint above it) is refused; a free object beside the arm is not.
TEST(MujocoPlant, FloatingBaseRefused) {
  const std::string path = ::testing::TempDir() + "snarc_floating_base.xml";
  auto write = [&](const char* xml) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(xml, f);
    std::fclose(f);
  };
  write("<mujoco><option timestep='0.0005'/><worldbody><body name='torso'><freejoint/><geom type='box' size='.1 .1 .1'/>"
        "<body name='leg'><joint name='hip' axis='0 1 0'/><geom type='capsule' size='.02' fromto='0 0 0 0 0 -.3'/>"
        "</body></body></worldbody></mujoco>");
  auto p = bare_params(path, 1);
  p.joints[0].joint = "hip";
  p.joints[0].torque_limit = 10.0;
  try {
    sm::MujocoPlant<1> bad(p);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'hip' sits on a floating base: body 'torso'"), std::string::npos)
        << e.what();
  }
  write("<mujoco><option timestep='0.0005'/><worldbody><body name='cube' pos='1 0 0'><freejoint/><geom type='box' size='.1 .1 .1'/></body>"
        "<body name='leg'><joint name='hip' axis='0 1 0'/><geom type='capsule' size='.02' fromto='0 0 0 0 0 -.3'/>"
        "</body></worldbody></mujoco>");
  EXPECT_NO_THROW(sm::MujocoPlant<1>{p});
  std::remove(path.c_str());
}

// advance() allocates nothing on the C++ heap (MuJoCo itself works in mjData's own stack).
TEST(MujocoPlant, AdvanceDoesNotAllocate) {
  const sp::AnalyticPlant2Params a;
  for (const auto stepping : {sm::Stepping::Rk4Stages, sm::Stepping::MjStep}) {
    sm::MujocoPlant<2> mj(scara_params(a, kModels + "/scara2.xml", stepping));
    mj.reset({0.1, 0.2}, {0.0, 0.0});
    sp::Vec<2> u{};
    const long before = snarc::test::allocation_count().load();
    for (int k = 0; k < 100; ++k) {
      u = test_voltage(k * 1e-3);
      mj.advance(k * 1e-3, 1e-3, u);
    }
    sp::Vec<2> v{};
    mj.inverse_dynamics_voltage(mj.q(), mj.qd(), {1.0, 1.0}, v);
    EXPECT_EQ(snarc::test::allocation_count().load() - before, 0);
  }
}

// MuJoCo's frictionloss constraint holds the arm against a torque below the Coulomb level.
TEST(MujocoPlant, FrictionlossOptionHolds) {
  auto p = bare_params(kModels + "/scara2.xml", 2);
  for (auto& j : p.joints) {
    j.dry = sm::DryFriction::MujocoFrictionloss;
    j.friction.model = sp::FrictionModel::Smooth;
    j.friction.Fc = 5.0;
  }
  sm::MujocoPlant<2> mj(p);
  EXPECT_DOUBLE_EQ(mj.sim().model()->dof_frictionloss[0], 5.0);
  mj.reset({0.0, 0.0}, {0.0, 0.0});
  for (int k = 0; k < 200; ++k) mj.advance(k * 1e-3, 1e-3, {1.0, 0.5});
  EXPECT_EQ(mj.last_status(), sm::PlantStatus::Ok);
  EXPECT_LT(std::abs(mj.q()[0]), 1e-3);  // soft constraint: small creep only
  for (int k = 200; k < 400; ++k) mj.advance(k * 1e-3, 1e-3, {20.0, 0.0});
  EXPECT_GT(mj.q()[0], 0.05);  // above the level it slips
}
