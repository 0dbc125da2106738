// Bring your own arm through the real binary: `snarc inspect`, `--model`, and scenario files on
// models written in the style of downloaded robot files (tests/model/data: position servos with
// kp in the thousands, missing meshes, a package:// URI, kv, implicitfast, an include).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using snarc::test::run_cli;

const fs::path kData = fs::path(SNARC_CLI_SOURCE_DIR) / "tests" / "model" / "data";

// The pivoted indices table: column `col` (0 = e_f, 5 = lim %) of the rows of `controller`,
// in joint order.
std::vector<double> column(const std::string& table, const std::string& controller, std::size_t col) {
  std::vector<double> v;
  std::istringstream in(table);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string c;
    std::vector<std::string> f;
    while (std::getline(cells, c, '|')) f.push_back(c);
    // "", controller, "k name", e_f, e_M, rms(e), rms(u), u_peak, lim %
    if (f.size() < 9 || f[1].find(controller + " ") != 1 || f[2].find("joint") == std::string::npos) continue;
    try {
      v.push_back(std::stod(f[3 + col]));
    } catch (const std::exception&) {
    }
  }
  return v;
}

}  // namespace

TEST(ModelCli, InspectTextAndJson) {
  const auto r = run_cli("inspect servo_arm7.xml", kData);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("7 joint7"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("position servo (kp 4500) -> removed from the dynamics"), std::string::npos);
  EXPECT_NE(r.out.find("import rules"), std::string::npos);
  EXPECT_NE(r.out.find("eigenvalues"), std::string::npos);
  const auto j = run_cli("inspect --json panda_like.urdf", kData);
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_NE(j.out.find("\"format\": \"urdf\""), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"velocity_max\": 2.175"), std::string::npos);
  const auto bad = run_cli("inspect mesh_inertia.xml", kData);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("takes its inertia from mesh"), std::string::npos) << bad.err;
  EXPECT_EQ(run_cli("inspect no_such_model.xml", kData).code, 2);
}

TEST(ModelCli, CompareModelTracksEverySevenJointsCertifiedWithoutClamps) {
  const auto r = run_cli("compare --model servo_arm7.xml", kData);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("model actuators removed from the dynamics"), std::string::npos) << r.err;
  // Certified against the model's limits (0.9 x 87 and 0.9 x 12 N m), no clamp, completed.
  EXPECT_NE(r.out.find("| eq29            | snarc           | yes   | 10.80 of 12.00 (j5) |       0 |        0 | yes"),
            std::string::npos)
      << r.out;
  // e_f of eq29 on each of the 7 joints below 5 mrad (measured 0.04-1.25 mrad), never at the limit.
  const auto ef = column(r.out, "eq29", 0);
  ASSERT_EQ(ef.size(), 7u) << r.out;
  for (std::size_t i = 0; i < 7; ++i) EXPECT_LT(ef[i], 5.0) << "eq29 joint " << i + 1;
  const auto lim = column(r.out, "eq29", 5);
  ASSERT_EQ(lim.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(lim[i], 0.0);
}

TEST(ModelCli, ShowModelPrintsAnEditableScenario) {
  const auto r = run_cli("show --model panda_like.urdf", kData);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("- {mujoco_joint: joint2, torque_limit: 87"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kind: joint_sinusoid"), std::string::npos);
  // The URDF's velocity limits do not bind here (0.3 rad x 1 rad/s < 0.5 x 2.175).
  EXPECT_NE(r.out.find("omega: [1, 1, 1]"), std::string::npos);
  // snarc tune's objective for a model arm: the worst joint's e_f (the goal of issue 12).
  EXPECT_NE(r.out.find("tune:"), std::string::npos);
  EXPECT_NE(r.out.find("objective: worst_e_f"), std::string::npos);
  EXPECT_NE(r.out.find("global: mlsl"), std::string::npos);
}

TEST(ModelCli, RefusalsBeforeTheRun) {
  // Not enough torque: exit 2, the joint, the missing N m, what to change.
  const auto weak = run_cli("compare --model weak_arm2.xml", kData);
  EXPECT_EQ(weak.code, 2);
  EXPECT_NE(weak.err.find("joint 1 (shoulder): the trajectory needs"), std::string::npos) << weak.err;
  EXPECT_NE(weak.err.find("N m missing"), std::string::npos);
  EXPECT_NE(weak.err.find("trajectory.amp"), std::string::npos);
  EXPECT_EQ(weak.out, "");
  // Lowered motion: --set applies before the check; a smaller amplitude still needs the
  // static gravity torque (18 N m > 5.85): still refused.
  EXPECT_EQ(run_cli("compare --model weak_arm2.xml --set trajectory.amp=[0.05,0.05]", kData).code, 2);
  // No torque limit for a joint: the model fields / the scenario field to set.
  const auto nolim = run_cli("compare --model torque_arm6.xml", kData);
  EXPECT_EQ(nolim.code, 2);
  EXPECT_NE(nolim.err.find("joint 6 'wrist_3' has no torque limit"), std::string::npos) << nolim.err;
  EXPECT_NE(nolim.err.find("set plant.joints[5].torque_limit (N m)"), std::string::npos) << nolim.err;
  EXPECT_NE(nolim.err.find("--joints shoulder_pan,"), std::string::npos) << nolim.err;
  EXPECT_EQ(nolim.out, "");
  // show --model prints it anyway: .nan placeholders and the field to set, exit 0.
  const auto shown = run_cli("show --model torque_arm6.xml", kData);
  EXPECT_EQ(shown.code, 0) << shown.err;
  EXPECT_NE(shown.out.find("{mujoco_joint: wrist_3, torque_limit: .nan"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("# SET plant.joints[5].torque_limit (N m)"), std::string::npos) << shown.out;
  EXPECT_NE(shown.err.find("no torque limit in the model for plant.joints[5] (wrist_3)"), std::string::npos) << shown.err;
  // --torque-limits supplies what the model lacks (one per driven joint, or one for all).
  const auto given = run_cli("show --model torque_arm6.xml --torque-limits 150,150,150,28,28,28", kData);
  EXPECT_EQ(given.code, 0) << given.err;
  EXPECT_NE(given.out.find("{mujoco_joint: wrist_3, torque_limit: 28,"), std::string::npos) << given.out;
  EXPECT_NE(given.out.find("# Torque limits from --torque-limits"), std::string::npos) << given.out;
  EXPECT_EQ(given.err.find("no torque limit"), std::string::npos) << given.err;
  const auto one = run_cli("show --model torque_arm6.xml --torque-limits 90", kData);
  EXPECT_EQ(one.code, 0) << one.err;
  EXPECT_NE(one.out.find("{mujoco_joint: shoulder_pan, torque_limit: 90,"), std::string::npos) << one.out;
  for (const char* bad : {"--torque-limits 150,150", "--torque-limits 150,0,150,28,28,28", "--torque-limits 150,nan,1,1,1,1"}) {
    const auto b = run_cli(std::string("compare --model torque_arm6.xml ") + bad, kData);
    EXPECT_EQ(b.code, 2) << bad;
    EXPECT_NE(b.err.find("--torque-limits: "), std::string::npos) << bad << ": " << b.err;
    EXPECT_EQ(b.out, "") << bad;
  }
  EXPECT_EQ(run_cli("compare servo_arm7.yaml --torque-limits 10", kData).code, 2);
  EXPECT_EQ(run_cli("tune servo_arm7.yaml --joints joint1 -o tune_needs_model", kData).code, 2);
  EXPECT_FALSE(fs::exists(kData / "tune_needs_model"));
  const auto file = run_cli("run torque_arm6_nolimit.yaml", kData);
  EXPECT_EQ(file.code, 2);
  EXPECT_NE(file.err.find("set plant.joints[5].torque_limit"), std::string::npos) << file.err;
  // A wrong joint name lists the valid ones.
  const auto name = run_cli("run servo_arm7.yaml --set plant.joints[0].mujoco_joint=shoulder", kData);
  EXPECT_EQ(name.code, 2);
  EXPECT_NE(name.err.find("the model's joints are joint1, joint2, joint3"), std::string::npos) << name.err;
  // Both a file and --model.
  EXPECT_EQ(run_cli("run servo_arm7.yaml --model servo_arm7.xml", kData).code, 2);
}

TEST(ModelCli, ScenarioFileOnTheServoArmTakesTheModelsLimits) {
  const auto r = run_cli("run servo_arm7.yaml", kData);
  ASSERT_EQ(r.code, 0) << r.err;
  // The file gives no damping: the model's applies, and the run says so.
  EXPECT_NE(r.err.find("joint 2 (joint2): the model's damping 1 N m s/rad applies"), std::string::npos) << r.err;
  const auto ef = column(r.out, "computed_torque", 0);
  ASSERT_EQ(ef.size(), 7u) << r.out;
  for (double e : ef) EXPECT_LT(e, 0.1);  // computed torque: the servos are gone (measured ~0.01 mrad)
  const auto shown = run_cli("show servo_arm7.yaml", kData);
  ASSERT_EQ(shown.code, 0);
  EXPECT_NE(shown.out.find("torque_limit: 87"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("torque_limit: 12"), std::string::npos);
}

// #11 "Done when": --model on the bundled 7- and 6-DOF arms completes with eq29 certified
// against the model's own limits and zero clamps. Before the mode cap and the centre rule the
// Panda diverged at t = 0.81 s (joint 2, 50 rad/s), so 2 s of simulation is enough to tell.
TEST(ModelCli, BundledArmsRunFromTheModelAloneCertifiedWithoutClamps) {
  const fs::path models = fs::path(SNARC_CLI_SOURCE_DIR) / "models";
  const std::vector<std::pair<std::string, std::string>> arms = {
      {"panda7.xml", "| eq29       | snarc | yes   | 10.80 of 12.00 (j5) |       0 |        0 | yes"},
      {"ur5e.xml", "| eq29       | snarc | yes   | 25.20 of 28.00 (j4) |       0 |        0 | yes"}};
  for (const auto& [file, row] : arms) {
    const auto r = run_cli("run --model " + file + " --controller eq29 --set timing.duration=2 --set timing.final_window=1",
                           models);
    ASSERT_EQ(r.code, 0) << file << "\n" << r.err << r.out;
    EXPECT_NE(r.out.find(row), std::string::npos) << file << "\n" << r.out;
    const auto lim = column(r.out, "eq29", 5);
    EXPECT_FALSE(lim.empty()) << r.out;
    for (double l : lim) EXPECT_EQ(l, 0.0) << file;
  }
}

// Files in the structure of Menagerie's panda.xml (classes, <general> servos, a tendon gripper
// with an equality, contact exclude, include, missing meshes) and of franka_description's URDF
// (world link, fixed joints, package:// meshes, mimic, transmissions): the partial case.
TEST(ModelCli, RealRobotStructuresLoadAndDriveTheArmWithTheFingersPassive) {
  const std::string arm = "--joints joint1,joint2,joint3,joint4,joint5,joint6,joint7";
  const std::string shortrun = " --controller eq29 --set timing.duration=2 --set timing.final_window=1";
  // All movable joints by default: the fingers have no torque limit (their actuator is on a tendon).
  const auto all = run_cli("compare --model panda_hand9.xml", kData);
  EXPECT_EQ(all.code, 2);
  EXPECT_NE(all.err.find("joint 8 'finger_joint1' has no torque limit"), std::string::npos) << all.err;
  EXPECT_NE(all.err.find("(--joints joint1,...)"), std::string::npos) << all.err;
  const auto r = run_cli("run --model panda_hand9.xml " + arm + shortrun, kData);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("passive (free under gravity, their damping and the coupling): finger_joint1 finger_joint2"),
            std::string::npos) << r.err;
  EXPECT_NE(r.out.find("| eq29       | snarc | yes   | 10.80 of 12.00 (j5) |       0 |        0 | yes"), std::string::npos)
      << r.out;
  // A ball joint in the chain is passive and said so.
  const fs::path ball = fs::temp_directory_path() / "snarc_cli_ball.xml";
  {
    std::ofstream(ball) << "<mujoco><worldbody><body name='l1'><inertial pos='0 0 0.1' mass='1' diaginertia='0.01 0.01 0.01'/>"
                           "<joint name='j1' axis='0 1 0' range='-1 1' actuatorfrcrange='-20 20'/>"
                           "<body name='l2' pos='0 0 0.2'><inertial pos='0 0 0.05' mass='0.1' diaginertia='1e-3 1e-3 1e-3'/>"
                           "<joint name='wrist' type='ball' damping='0.5'/></body></body></worldbody></mujoco>";
  }
  const auto b = run_cli("run --model " + ball.string() + shortrun, kData);
  fs::remove(ball);
  EXPECT_EQ(b.code, 0) << b.err;
  EXPECT_NE(b.err.find("passive (free under gravity, their damping and the coupling): wrist (ball)"), std::string::npos)
      << b.err;
  const auto insp = run_cli("inspect panda_hand9.xml", kData);
  ASSERT_EQ(insp.code, 0) << insp.err;
  EXPECT_NE(insp.out.find("actuator8 on tendon split (no joint torque limit read from it)"), std::string::npos) << insp.out;
  // URDF: 8 joints driven (7 + finger_joint1, limits from <limit effort>), the mimic finger passive.
  const auto u = run_cli("inspect franka_style.urdf", kData);
  ASSERT_EQ(u.code, 0) << u.err;
  EXPECT_NE(u.out.find("22 ROS package:// URIs"), std::string::npos) << u.out;
  EXPECT_NE(u.out.find("finger_joint2 (of finger_joint1) does not follow its leader"), std::string::npos) << u.out;
  EXPECT_NE(u.out.find("7 <transmission> element(s) ignored"), std::string::npos) << u.out;
  const auto ur = run_cli("run --model franka_style.urdf" + shortrun, kData);
  ASSERT_EQ(ur.code, 0) << ur.err;
  EXPECT_NE(ur.out.find("| eq29       | snarc | yes   | 90.00 of 100.0 (j8) |       0 |        0 | yes"), std::string::npos)
      << ur.out;
  // --joints mistakes: an unknown name lists the valid ones; without --model; a joint twice.
  const auto bad = run_cli("show --model panda_hand9.xml --joints joint1,shoulder", kData);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("no joint named 'shoulder'; the model's joints are joint1, joint2"), std::string::npos) << bad.err;
  EXPECT_EQ(run_cli("show servo_arm7.yaml --joints joint1", kData).code, 2);
  const auto twice = run_cli("show --model panda_hand9.xml --joints joint1,joint1", kData);
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("joint 'joint1' named twice"), std::string::npos) << twice.err;
}

// Messages and CSV headers number joints from 1 and give the model's joint name.
TEST(ModelCli, MessagesAndSeriesHeadersNameTheModelJoints) {
  const auto cert = run_cli("run --model servo_arm7.xml --controller eq29 "
                            "--set controllers[0].projection.w_bar=[100,100,100,100,100,100,100]", kData);
  EXPECT_EQ(cert.code, 2);
  EXPECT_NE(cert.err.find("exceeds the actuator limit 87 on joint 1 'joint1' (feedback M"), std::string::npos) << cert.err;
  const fs::path out = fs::temp_directory_path() / "snarc_model_series_names";
  fs::remove_all(out);
  const auto r = run_cli("run --model servo_arm7.xml --controller eq29 --set timing.duration=0.2 "
                         "--set timing.final_window=0.1 --series-format csv -o " + out.string(), kData);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream csv(out / "series_eq29.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t[s],q_1(joint1)[rad],q_2(joint2)[rad],", 0), 0u) << header;
  EXPECT_NE(header.find(",u_cmd_7(joint7)[N m],"), std::string::npos) << header;
  std::ifstream ref(out / "reference.csv");
  std::getline(ref, header);
  EXPECT_EQ(header.rfind("t[s],q_d_1(joint1)[rad],q_d_2(joint2)[rad],", 0), 0u) << header;
  fs::remove_all(out);
}
