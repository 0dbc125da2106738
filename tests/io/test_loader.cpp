// Loader: dump -> load -> dump is the identity, missing keys take the struct defaults,
// joint_defaults and base: overlay, errors carry file, line and field path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>
#include <string>

#include "snarc/io/scenario_io.hpp"
#include "snarc/sim/simulator.hpp"
#include "test_config.hpp"

namespace {

using snarc::io::dump_scenario;
using snarc::io::load_scenario;
using snarc::io::load_scenario_text;
using snarc::io::ScenarioError;
namespace sim = snarc::sim;

const std::string kPaper = std::string(SNARC_IO_SOURCE_DIR) + "/scenarios/paper_scara.yaml";

// The ScenarioError a text raises (fails the test when it raises none).
ScenarioError error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    (void)load_scenario_text(text, "t.yaml", sets);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ScenarioError("", 0, 0, "", "", "");
}

// The paper scenario survives dump -> load -> dump unchanged.
TEST(Loader, PaperScenarioRoundTrip) {
  const sim::Scenario a = load_scenario(kPaper);
  EXPECT_EQ(a.name, "paper_scara");
  EXPECT_EQ(a.source, kPaper);
  ASSERT_EQ(a.controllers.size(), 7u);
  const std::string d1 = dump_scenario(a);
  const sim::Scenario b = load_scenario_text(d1, "dump.yaml");
  const std::string d2 = dump_scenario(b);
  EXPECT_EQ(d1, d2);
  EXPECT_EQ(b.plant.integrator, a.plant.integrator);
  EXPECT_EQ(b.plant.tolerance, a.plant.tolerance);
}

// The shipped integration of the paper scenario is the one tests/sim/test_integration_accuracy.cpp
// bounds; a plant_step without an integrator, or rk4 without a step, gives RK4 (1e-4 s by default);
// a mujoco plant keeps MuJoCo's stepping.
TEST(Loader, IntegrationDefaults) {
  const sim::Scenario a = load_scenario(kPaper);
  EXPECT_EQ(a.plant.integrator, snarc::plant::Integrator::Dopri5);
  EXPECT_EQ(a.plant.tolerance, 1e-10);
  EXPECT_EQ(a.plant.h_int, 1e-3);
  // A file that names a plant_step but no integrator was written for RK4 and keeps it.
  const sim::Scenario old =
      load_scenario_text("timing: {plant_step: 0.0001}\ncontrollers:\n  - name: c\n", "old.yaml");
  EXPECT_EQ(old.plant.integrator, snarc::plant::Integrator::Rk4);
  EXPECT_EQ(old.plant.h_int, 1e-4);
  const sim::Scenario r = load_scenario_text("timing: {integrator: rk4}\ncontrollers:\n  - name: c\n", "rk4.yaml");
  EXPECT_EQ(r.plant.integrator, snarc::plant::Integrator::Rk4);
  EXPECT_EQ(r.plant.h_int, 1e-4);
  const std::string d = dump_scenario(r);
  EXPECT_NE(d.find("integrator: rk4"), std::string::npos);
  EXPECT_EQ(d.find("tolerance:"), std::string::npos);
  const sim::Scenario u = load_scenario(std::string(SNARC_IO_SOURCE_DIR) + "/scenarios/ur5e6.yaml");
  EXPECT_EQ(u.plant.integrator, snarc::plant::Integrator::Rk4);
  EXPECT_EQ(dump_scenario(u).find("integrator:"), std::string::npos);
}

// Randomly perturbed scenarios (through --set) round-trip exactly, numbers included.
TEST(Loader, RandomOverridesRoundTrip) {
  std::mt19937_64 g(snarc::test::config().seed);
  const std::uint64_t n = snarc::test::cases(20);
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto u = [&](double a, double b) { return snarc::test::uniform(g, a, b); };
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.17g", u(5, 50));
    // kd as one number or, every other case, one per joint.
    std::vector<std::string> sets{"controllers[0].kd=" + std::string(buf)};
    if (k % 2) std::snprintf(buf, sizeof buf, "controllers[0].kd=[%.17g,%.17g]", u(5, 50), u(5, 50));
    if (k % 2) sets[0] = buf;
    std::snprintf(buf, sizeof buf, "controllers[eq29].Lambda=[%.17g,%.17g]", u(1, 80), u(1, 80));
    sets.emplace_back(buf);
    std::snprintf(buf, sizeof buf, "plant.joints[1].damping=%.17g", u(0, 3));
    sets.emplace_back(buf);
    std::snprintf(buf, sizeof buf, "initial.q=[%.17g,%.17g]", u(-0.1, 0.1), u(-0.1, 0.1));
    sets.emplace_back(buf);
    sets.push_back("controllers[pd].derivative_cutoff=" + std::to_string(static_cast<int>(u(10, 500))));
    const sim::Scenario a = load_scenario(kPaper, sets);
    const std::string d1 = dump_scenario(a);
    const std::string d2 = dump_scenario(load_scenario_text(d1, "dump.yaml"));
    ASSERT_EQ(d1, d2) << "case " << k;
  }
}

// A scenario with one controller and nothing else takes every default.
TEST(Loader, DefaultsFilled) {
  const sim::Scenario s = load_scenario_text("controllers:\n  - name: c\n", "min.yaml");
  const sim::Scenario def{};
  EXPECT_EQ(s.name, def.name);
  EXPECT_EQ(s.seed, def.seed);
  EXPECT_EQ(s.sample_period, def.sample_period);
  EXPECT_EQ(s.duration, def.duration);
  EXPECT_EQ(s.final_window, def.final_window);
  EXPECT_EQ(s.pwm_bits, def.pwm_bits);
  // The analytic arm's integration default: dopri5 with steps up to one sample.
  EXPECT_EQ(s.plant.integrator, snarc::plant::Integrator::Dopri5);
  EXPECT_EQ(s.plant.tolerance, def.plant.tolerance);
  EXPECT_EQ(s.plant.h_int, s.sample_period);
  ASSERT_EQ(s.joints(), 2u);
  const sim::JointSpec j{};
  EXPECT_TRUE(std::isnan(s.plant.joints[1].damping) && std::isnan(j.damping));  // not given
  EXPECT_EQ(s.plant.joints[1].motor.u_max, j.motor.u_max);
  EXPECT_EQ(s.plant.joints[0].encoder.counts_per_rev, j.encoder.counts_per_rev);
  EXPECT_EQ(s.q0, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(s.qd0, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(s.trajectory.infinity.l1, s.plant.arm.l1);
  const sim::ControllerSpec& c = s.controllers[0];
  EXPECT_EQ(c.type, sim::ControllerType::Snarc);
  EXPECT_EQ(c.snarc.K1, (std::vector<double>{1, 0, 0, 1}));
  EXPECT_EQ(c.snarc.Lambda, (std::vector<double>{40, 40}));
  EXPECT_EQ(c.snarc.kd, (std::vector<double>{18, 18}));
  EXPECT_EQ(c.snarc.network.count, sim::NetworkSpec{}.count);
  EXPECT_EQ(c.snarc.network.placement, sim::NetworkSpec{}.placement);
  EXPECT_EQ(s.uncertainty.mass, sim::UncertaintySpec{}.mass);
  EXPECT_EQ(s.uncertainty.reseed_disturbance, sim::UncertaintySpec{}.reseed_disturbance);
  ASSERT_EQ(c.snarc.error_sat.size(), 2u);
  EXPECT_EQ(c.snarc.error_sat[0].M, 0.5);
  EXPECT_EQ(c.snarc.control_sat[1].M, 12.0);
  EXPECT_EQ(c.snarc.w_bar, (std::vector<double>{1, 1}));
}

// joint_defaults apply to every joint, per-joint keys override them.
TEST(Loader, JointDefaultsAndOverrides) {
  const sim::Scenario s = load_scenario_text(
      "plant:\n  joint_defaults: {damping: 2, motor: {R: 3}}\n  joints:\n    - {}\n    - {damping: 0.5, motor: {Kt: 0.2}}\n"
      "controllers: [{name: c}]\n",
      "j.yaml");
  EXPECT_EQ(s.plant.joints[0].damping, 2.0);
  EXPECT_EQ(s.plant.joints[1].damping, 0.5);
  EXPECT_EQ(s.plant.joints[1].motor.R, 3.0);
  EXPECT_EQ(s.plant.joints[1].motor.Kt, 0.2);
  EXPECT_EQ(s.plant.joints[0].motor.Kt, snarc::plant::DcMotorParams{}.Kt);
}

// base: copies an earlier controller; only the given fields change (M, L kept with the kind).
TEST(Loader, BaseInheritance) {
  const sim::Scenario s = load_scenario(kPaper);
  const auto& eq29 = s.controllers[0].snarc;
  const auto& tanh = s.controllers[1].snarc;
  EXPECT_EQ(s.controllers[1].name, "tanh");
  EXPECT_EQ(tanh.error_sat[0].kind, snarc::core::SaturationKind::Tanh);
  EXPECT_EQ(tanh.error_sat[0].M, eq29.error_sat[0].M);
  EXPECT_EQ(tanh.control_sat[1].M, eq29.control_sat[1].M);
  EXPECT_EQ(tanh.K1, eq29.K1);
  EXPECT_EQ(tanh.Lambda, eq29.Lambda);
  EXPECT_EQ(tanh.w_bar, eq29.w_bar);
  EXPECT_TRUE(s.controllers[2].snarc.allow_uncertified);
  EXPECT_EQ(eq29.K1, (std::vector<double>{5, 0, 0, 5}));  // a diagonal list expands to a matrix
}

// Scalars broadcast, K1 as a full matrix, gamma_d as a schedule; dumped back as written.
TEST(Loader, AlternativeForms) {
  const sim::Scenario s = load_scenario_text(
      "controllers:\n  - name: c\n    Lambda: 30\n    K1: [[1, 0.2], [0.2, 0.5]]\n"
      "    gamma_d: {gamma0: 10, gamma_inf: 150, tau: 5}\n    projection: {kind: frobenius, w_bar: 2, sigma_sup: 1.5}\n",
      "f.yaml");
  const auto& c = s.controllers[0].snarc;
  EXPECT_EQ(c.Lambda, (std::vector<double>{30, 30}));
  EXPECT_EQ(c.K1, (std::vector<double>{1, 0.2, 0.2, 0.5}));
  EXPECT_EQ(c.gamma_d.tau, 5.0);
  EXPECT_EQ(c.weight_set, snarc::core::WeightSetKind::Frobenius);
  EXPECT_EQ(c.sigma_sup, sim::SigmaSupMode::Value);
  EXPECT_EQ(c.sigma_sup_value, 1.5);
  const std::string d = dump_scenario(s);
  EXPECT_NE(d.find("K1: [[1, 0.2], [0.2, 0.5]]"), std::string::npos) << d;
  EXPECT_EQ(dump_scenario(load_scenario_text(d, "d.yaml")), d);
}

// observer_start: the default, the paper's start, and a bad name with the allowed ones.
TEST(Loader, ObserverStart) {
  EXPECT_EQ(load_scenario(kPaper).controllers[0].snarc.observer_start, snarc::core::ObserverStart::IntegralZero);
  const sim::Scenario s = load_scenario(kPaper, {"controllers[eq29].observer_start=at_rest"});
  EXPECT_EQ(s.controllers[0].snarc.observer_start, snarc::core::ObserverStart::EstimateAtRest);
  EXPECT_EQ(s.controllers[1].snarc.observer_start, snarc::core::ObserverStart::EstimateAtRest);  // base: eq29
  EXPECT_NE(dump_scenario(s).find("observer_start: at_rest"), std::string::npos);
  const ScenarioError e = error_of("controllers:\n  - name: c\n    observer_start: rest\n");
  EXPECT_EQ(e.field(), "controllers[0].observer_start");
  EXPECT_NE(e.allowed().find("at_rest"), std::string::npos) << e.allowed();
}

// kd: one number for every joint or one per joint; dumped as a number when all are equal,
// else as a list, and reloaded identically (also through --set).
TEST(Loader, KdPerJoint) {
  const sim::Scenario s = load_scenario_text("controllers:\n  - name: c\n    kd: [30, 40.5]\n", "k.yaml");
  EXPECT_EQ(s.controllers[0].snarc.kd, (std::vector<double>{30, 40.5}));
  const std::string d = dump_scenario(s);
  EXPECT_NE(d.find("kd: [30, 40.5]\n"), std::string::npos) << d;
  const sim::Scenario r = load_scenario_text(d, "d.yaml");
  EXPECT_EQ(r.controllers[0].snarc.kd, s.controllers[0].snarc.kd);
  EXPECT_EQ(dump_scenario(r), d);
  const sim::Scenario one = load_scenario(kPaper, {"controllers[eq29].kd=[25, 25]"});
  EXPECT_EQ(one.controllers[0].snarc.kd, (std::vector<double>{25, 25}));
  EXPECT_NE(dump_scenario(one).find("kd: 25\n"), std::string::npos);
  const sim::Scenario two = load_scenario(kPaper, {"controllers[eq29].kd=[25, 35]"});
  EXPECT_EQ(two.controllers[0].snarc.kd, (std::vector<double>{25, 35}));
  EXPECT_EQ(two.controllers[1].snarc.kd, (std::vector<double>{25, 35}));  // base: eq29
  const ScenarioError e = error_of("controllers:\n  - name: c\n    kd: [30, 40, 50]\n");
  EXPECT_EQ(e.field(), "controllers[0].kd");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.allowed().find("a number or a sequence of 2"), std::string::npos) << e.allowed();
}

// timing.settle_time: default 1 s, given, and outside [0, duration).
TEST(Loader, SettleTime) {
  EXPECT_DOUBLE_EQ(load_scenario(kPaper).settle_time, 1.0);
  EXPECT_DOUBLE_EQ(load_scenario(kPaper, {"timing.settle_time=2.5"}).settle_time, 2.5);
  const ScenarioError e = error_of("timing: {duration: 3, settle_time: 3}\ncontrollers: [{name: c}]\n");
  EXPECT_EQ(e.field(), "timing.settle_time");
  const ScenarioError n = error_of("timing: {settle_time: -1}\ncontrollers: [{name: c}]\n");
  EXPECT_EQ(n.field(), "timing.settle_time");
}

// Errors name the file, the line of the offending value and its field path.
TEST(Loader, ErrorLocation) {
  const ScenarioError e = error_of("name: x\ncontrollers:\n  - name: c\n    error_sat:\n      - {kind: tanh, M: 1}\n      - {kind: linear_tanh, M: 0.5, L: 0.7}\n");
  EXPECT_EQ(e.file(), "t.yaml");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.field(), "controllers[0].error_sat[1].L");
  EXPECT_NE(std::string(e.what()).find("t.yaml:6: controllers[0].error_sat[1].L: found L = 0.7"), std::string::npos) << e.what();
  const ScenarioError u = error_of("timing:\n  duration: 3\n  sampleperiod: 0.001\ncontrollers: [{name: c}]\n");
  EXPECT_EQ(u.line(), 3);
  EXPECT_EQ(u.field(), "timing.sampleperiod");
  EXPECT_NE(u.allowed().find("sample_period"), std::string::npos);
}

// A missing file is a ScenarioError naming it.
TEST(Loader, MissingFile) {
  try {
    (void)load_scenario("/nonexistent/dir/s.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/s.yaml");
  }
}

#ifdef SNARC_IO_HAVE_MUJOCO
// Relative MuJoCo model paths resolve against the scenario file's folder.
TEST(Loader, MujocoModelRelativeToScenario) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("snarc_io_test_" + std::to_string(::getpid()));
  fs::create_directories(dir / "scen");
  fs::create_directories(dir / "models");
  fs::copy_file(std::string(SNARC_IO_SOURCE_DIR) + "/models/scara2.xml", dir / "models" / "scara2.xml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "scen" / "s.yaml")
      << "plant:\n  kind: mujoco\n  model: ../models/scara2.xml\n"
         "  joints: [{mujoco_joint: joint1}, {mujoco_joint: joint2}]\ncontrollers: [{name: c}]\n";
  const sim::Scenario s = load_scenario((dir / "scen" / "s.yaml").string());
  EXPECT_EQ(fs::path(s.plant.model), (dir / "models" / "scara2.xml").lexically_normal());
  EXPECT_EQ(s.plant.joints[1].mujoco_joint, "joint2");
  const std::string d = dump_scenario(s);
  EXPECT_EQ(dump_scenario(load_scenario_text(d, "d.yaml")), d);
  fs::remove_all(dir);
}

// A mujoco joint without damping keeps the model's (NaN, omitted by dump); the uncertainty a
// mujoco plant cannot apply is an error naming the field, not a silent no-op.
TEST(Loader, MujocoDampingNotGivenAndUncertainty) {
  const std::string base = "plant:\n  kind: mujoco\n  model: " + std::string(SNARC_IO_SOURCE_DIR) +
                           "/models/scara2.xml\n  joints: [{mujoco_joint: joint1}, {mujoco_joint: joint2, damping: 0.5}]\n"
                           "controllers: [{name: c}]\n";
  const sim::Scenario s = load_scenario_text(base, "m.yaml");
  EXPECT_TRUE(std::isnan(s.plant.joints[0].damping));
  EXPECT_EQ(s.plant.joints[1].damping, 0.5);
  const std::string d = dump_scenario(s);
  EXPECT_EQ(dump_scenario(load_scenario_text(d, "d.yaml")), d);
  EXPECT_TRUE(std::isnan(load_scenario_text(d, "d.yaml").plant.joints[0].damping));
  const ScenarioError ed = error_of(base + "uncertainty: {damping: 0.1}\n");
  EXPECT_NE(std::string(ed.what()).find("uncertainty.damping: plant.joints[0].damping is not given"), std::string::npos)
      << ed.what();
  EXPECT_GT(ed.line(), 0);
  const ScenarioError em = error_of(base + "uncertainty: {mass: 0.1}\n");
  EXPECT_NE(std::string(em.what()).find("uncertainty.mass: applies to the analytic arms only"), std::string::npos)
      << em.what();
  // With every damping given, the damping spread is accepted.
  EXPECT_NO_THROW((void)load_scenario_text(base + "uncertainty: {damping: 0.1}\n", "m.yaml",
                                           {"plant.joints[0].damping=0.2"}));
}
#endif

// An analytic joint without damping: NaN in the scenario, no link damping in the plant, the
// same run as an explicit 0 (bit for bit).
TEST(Loader, AnalyticDampingNotGivenIsZero) {
  const std::string text =
      "timing: {duration: 0.5, final_window: 0.2}\nplant:\n  joints: [{}, {damping: 0}]\ncontrollers: [{name: c}]\n";
  const sim::Scenario a = load_scenario_text(text, "a.yaml");
  EXPECT_TRUE(std::isnan(a.plant.joints[0].damping));
  EXPECT_EQ(dump_scenario(load_scenario_text(dump_scenario(a), "d.yaml")), dump_scenario(a));
  const sim::Scenario b = load_scenario_text(text, "b.yaml", {"plant.joints[0].damping=0"});
  const auto ra = sim::simulate(a, 0), rb = sim::simulate(b, 0);
  ASSERT_TRUE(ra.completed);
  ASSERT_EQ(ra.joints.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(ra.joints[i].rms_e, rb.joints[i].rms_e);
    EXPECT_EQ(ra.joints[i].e_f, rb.joints[i].e_f);
  }
}

}  // namespace
