// Model import: the rewrite that lets MuJoCo 2.2.2 load current robot files and leaves snarc's
// torque the only one, on small models written here in the style of real ones
// (tests/model/data), and the limits read from them.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "snarc/model/inspect.hpp"
#include "snarc/model/model_import.hpp"
#include "snarc/model/scenario_from_model.hpp"

namespace fs = std::filesystem;
using snarc::model::import_model;

namespace {

std::string data(const char* f) { return std::string(SNARC_MODEL_TEST_DATA) + "/" + f; }

bool has(const std::vector<std::string>& v, const std::string& part) {
  for (const auto& s : v)
    if (s.find(part) != std::string::npos) return true;
  return false;
}

std::string error_of(const std::string& path) {
  try {
    (void)import_model(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ModelImport, ServoArmLoadsWithoutItsActuators) {
  // MuJoCo 2.2.2 alone refuses the file (implicitfast, kv, inheritrange, include-relative parts).
  std::array<char, 512> err{};
  mjModel* raw = mj_loadXML(data("servo_arm7.xml").c_str(), nullptr, err.data(), 512);
  EXPECT_EQ(raw, nullptr);
  if (raw) mj_deleteModel(raw);

  const auto im = import_model(data("servo_arm7.xml"));
  EXPECT_TRUE(has(im.rewrites, "inlined <include"));
  EXPECT_TRUE(has(im.rewrites, "implicitfast"));
  EXPECT_TRUE(has(im.rewrites, "position kv"));
  EXPECT_TRUE(has(im.rewrites, "position inheritrange"));
  EXPECT_TRUE(has(im.rewrites, "removed 7 model actuator"));
  EXPECT_TRUE(has(im.rewrites, "keyframe"));
  EXPECT_TRUE(has(im.rewrites, "actuator sensor"));
  EXPECT_TRUE(has(im.notes, "skipped 3 asset file(s)")) << (im.notes.empty() ? "" : im.notes[0]);
  EXPECT_TRUE(has(im.notes, "1 ROS package://"));

  std::string warning;
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(snarc::model::compile(im, warning), mj_deleteModel);
  EXPECT_EQ(m->nu, 0);
  EXPECT_EQ(m->nmesh, 1);  // tet.obj exists in meshdir: kept
  EXPECT_EQ(m->na, 0);
  EXPECT_EQ(m->nkey, 1);
  EXPECT_EQ(m->njnt, 7);
  // Keyframe kept: home pose.
  ASSERT_EQ(im.joints.size(), 7u);
  EXPECT_NEAR(im.joints[3].home, -1.57, 1e-12);
  EXPECT_NEAR(im.joints[6].home, 0.785, 1e-12);

  // With no snarc torque, the arm at rest at home falls under gravity: no servo holds it.
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  mj_resetDataKeyframe(m.get(), d.get(), 0);
  const double q2 = d->qpos[1];
  for (int k = 0; k < 300; ++k) mj_step(m.get(), d.get());
  EXPECT_GT(std::fabs(d->qpos[1] - q2), 0.05) << "joint2 held: an actuator is still acting";
}

TEST(ModelImport, LimitsFromTheServoArm) {
  const auto im = import_model(data("servo_arm7.xml"));
  const auto& j1 = im.joints[im.joint_index("joint1")];
  EXPECT_TRUE(j1.limited);
  EXPECT_NEAR(j1.range_min, -2.9, 1e-12);
  EXPECT_NEAR(j1.range_max, 2.9, 1e-12);
  EXPECT_NEAR(j1.torque_limit, 87.0, 1e-12);
  EXPECT_NE(j1.torque_source.find("forcerange"), std::string::npos);
  EXPECT_NEAR(j1.damping, 1.0, 1e-12);
  EXPECT_NEAR(j1.armature, 0.1, 1e-12);
  ASSERT_EQ(j1.actuators.size(), 1u);
  EXPECT_EQ(j1.actuators[0], "actuator1");
  // Class "small" (nested in the included defaults): forcerange and armature from the class.
  const auto& j6 = im.joints[im.joint_index("joint6")];
  EXPECT_NEAR(j6.torque_limit, 12.0, 1e-12);
  EXPECT_NEAR(j6.armature, 0.05, 1e-12);
  EXPECT_NEAR(j6.range_min, -0.017, 1e-12);
  EXPECT_NEAR(j6.range_max, 3.75, 1e-12);
  ASSERT_EQ(im.actuators.size(), 7u);
  EXPECT_NE(im.actuators[0].kind.find("position servo (kp 4500)"), std::string::npos) << im.actuators[0].kind;
}

TEST(ModelImport, MotorsGiveCtrlrangeTimesGearAndJointRangesAddAutolimits) {
  const auto im = import_model(data("torque_arm6.xml"));
  EXPECT_TRUE(has(im.rewrites, "autolimits"));
  EXPECT_TRUE(has(im.rewrites, "joint actuatorfrcrange"));
  EXPECT_TRUE(has(im.rewrites, "body gravcomp"));
  ASSERT_EQ(im.joints.size(), 6u);
  EXPECT_NEAR(im.joints[0].torque_limit, 150.0, 1e-12);  // ctrlrange 1 x gear 150
  EXPECT_NEAR(im.joints[3].torque_limit, 28.0, 1e-12);   // ctrlrange 28 x gear 1
  EXPECT_NEAR(im.joints[4].torque_limit, 28.0, 1e-12);   // joint actuatorfrcrange
  EXPECT_EQ(im.joints[4].torque_source, "joint actuatorfrcrange");
  EXPECT_TRUE(std::isnan(im.joints[5].torque_limit));    // wrist_3: none in the model
  EXPECT_TRUE(im.joints[0].limited);
  EXPECT_FALSE(im.joints[5].limited);
  EXPECT_NEAR(im.joints[2].range_max, 3.14, 1e-12);
  EXPECT_NEAR(im.joints[0].damping, 0.5, 1e-12);
}

TEST(ModelImport, UrdfWithPackageMeshesAndLimits) {
  const auto im = import_model(data("panda_like.urdf"));
  EXPECT_TRUE(im.urdf);
  EXPECT_TRUE(has(im.notes, "skipped 3 mesh file(s)")) << (im.notes.empty() ? "" : im.notes[0]);
  ASSERT_EQ(im.joints.size(), 3u);
  EXPECT_EQ(im.joints[0].name, "joint1");
  EXPECT_NEAR(im.joints[0].torque_limit, 87.0, 1e-12);
  EXPECT_EQ(im.joints[0].torque_source, "URDF <limit effort>");
  EXPECT_NEAR(im.joints[2].torque_limit, 12.0, 1e-12);
  EXPECT_NEAR(im.joints[0].velocity_max, 2.175, 1e-12);
  EXPECT_NEAR(im.joints[1].range_min, -1.7628, 1e-9);
  EXPECT_NEAR(im.joints[1].range_max, 1.7628, 1e-9);
  EXPECT_NEAR(im.joints[0].damping, 0.5, 1e-12);
}

namespace {

// The import error of data file `name` with `insert` written after the first `after` in it
// (a temporary copy; "" if it loads). Fails the test when `after` is not in the file.
std::string error_of_variant(const std::string& name, const std::string& after, const std::string& insert) {
  std::ifstream in(data(name.c_str()));
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = xml.find(after);
  EXPECT_NE(at, std::string::npos) << after;
  if (at == std::string::npos) return "";
  xml.insert(at + after.size(), insert);
  const fs::path copy = fs::temp_directory_path() / ("snarc_variant_" + name);
  { std::ofstream(copy) << xml; }
  const std::string e = error_of(copy.string());
  fs::remove(copy);
  return e;
}

}  // namespace

TEST(ModelImport, MissingMeshesWithoutMovingMass) {
  const auto im = import_model(data("static_mesh_base.xml"));
  ASSERT_EQ(im.joints.size(), 2u);
  EXPECT_TRUE(has(im.notes, "skipped 3 asset file(s)")) << (im.notes.empty() ? "" : im.notes[0]);
  EXPECT_TRUE(has(im.notes, "1 of them in bodies welded to the world")) << (im.notes.empty() ? "" : im.notes[0]);
  // The same base, but given a joint: its mesh mass now moves, and the import refuses.
  const std::string e = error_of_variant("static_mesh_base.xml", "<body name=\"base\" childclass=\"arm\">",
                                         "<joint name=\"j0\" axis=\"0 0 1\"/>");
  EXPECT_NE(e.find("body 'base' takes its inertia from mesh 'base'"), std::string::npos) << e;
}

TEST(ModelImport, NewerDrawingOnlyMjcfIsDropped) {
  const auto im = import_model(data("newer_drawing.xml"));
  ASSERT_EQ(im.joints.size(), 1u);
  EXPECT_TRUE(has(im.rewrites, "dropped texture colorspace (1x")) << im.xml;
  EXPECT_TRUE(has(im.rewrites, "dropped <layer> (1x")) << im.xml;
  EXPECT_TRUE(has(im.rewrites, "dropped light intensity (1x")) << im.xml;
  // The same unknown attribute on a joint may change the dynamics: still an error.
  const std::string e = error_of_variant("newer_drawing.xml", "<joint name=\"j\" axis=\"0 0 1\"", " colorspace=\"sRGB\"");
  EXPECT_NE(e.find("unrecognized attribute: 'colorspace'"), std::string::npos) << e;
}

TEST(ModelImport, ClearErrors) {
  // Wrong joint name: the valid names are listed.
  const auto im = import_model(data("torque_arm6.xml"));
  try {
    (void)im.joint_index("shoulder_pan_joint");
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3"), std::string::npos)
        << e.what();
  }
  // A xacro source, not its expanded URDF.
  EXPECT_NE(error_of(data("arm.urdf.xacro")).find("line 4: <xacro:property> is a xacro macro, not URDF"), std::string::npos)
      << error_of(data("arm.urdf.xacro"));
  // A moving URDF link without mass: MuJoCo's message and what to do.
  const fs::path massless = fs::temp_directory_path() / "snarc_massless.urdf";
  {
    std::ofstream(massless) << "<robot name='m'><link name='base'/><link name='l1'/>"
                               "<joint name='j1' type='continuous'><parent link='base'/><child link='l1'/>"
                               "<axis xyz='0 0 1'/></joint></robot>";
  }
  EXPECT_NE(error_of(massless.string()).find("that link moves and has no mass: give it an <inertial>"), std::string::npos)
      << error_of(massless.string());
  fs::remove(massless);
  // A body whose inertia came from a missing mesh.
  const std::string e = error_of(data("mesh_inertia.xml"));
  EXPECT_NE(e.find("body 'link' takes its inertia from mesh 'm'"), std::string::npos) << e;
  // Not a regular file.
  const fs::path fifo = fs::temp_directory_path() / "snarc_model_fifo.xml";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(error_of(fifo.string()).find("not a regular file"), std::string::npos);
  fs::remove(fifo);
  // An include that is a FIFO, and a cycle.
  const fs::path dir = fs::temp_directory_path() / "snarc_model_inc";
  fs::create_directories(dir);
  { std::ofstream(dir / "a.xml") << "<mujoco><include file='b.xml'/></mujoco>"; }
  { std::ofstream(dir / "b.xml") << "<mujoco><include file='a.xml'/></mujoco>"; }
  EXPECT_NE(error_of((dir / "a.xml").string()).find("include cycle"), std::string::npos) << error_of((dir / "a.xml").string());
  fs::remove(dir / "f.xml");
  ASSERT_EQ(mkfifo((dir / "f.xml").c_str(), 0600), 0);
  { std::ofstream(dir / "c.xml") << "<mujoco><include file='f.xml'/></mujoco>"; }
  EXPECT_NE(error_of((dir / "c.xml").string()).find("not a regular file"), std::string::npos);
  fs::remove_all(dir);
  // Not a model.
  { std::ofstream(fs::temp_directory_path() / "snarc_model_html.xml") << "<html/>"; }
  EXPECT_NE(error_of((fs::temp_directory_path() / "snarc_model_html.xml").string()).find("expected <mujoco>"), std::string::npos);
}

TEST(ModelImport, InspectSamplesTheInertiaAndPrintsTheRules) {
  const auto in = snarc::model::inspect(data("servo_arm7.xml"), 64);
  EXPECT_NEAR(in.total_mass, 4 + 4 + 3 + 2.5 + 2.5 + 1.2 + 1.5 + 0.7, 1e-9);
  EXPECT_NEAR(in.gravity[2], -9.81, 1e-12);
  EXPECT_GT(in.eig_min, 0.0);
  EXPECT_GT(in.eig_max, in.eig_min);
  ASSERT_EQ(in.diag_min.size(), 7u);
  // Armature is part of M: M_77 >= 0.05 everywhere.
  EXPECT_GE(in.diag_min[6], 0.05);
  const std::string t = snarc::model::inspect_text(in);
  EXPECT_NE(t.find("joint4"), std::string::npos);
  EXPECT_NE(t.find("actuator1 on joint1: position servo (kp 4500) -> removed from the dynamics"), std::string::npos) << t;
  EXPECT_NE(t.find("import rules"), std::string::npos);
  const std::string j = snarc::model::inspect_json(in);
  EXPECT_NE(j.find("\"name\": \"joint7\""), std::string::npos);
  EXPECT_NE(j.find("\"torque_limit\": 87"), std::string::npos);
}

// The sizing rule of --model (docs/mujoco.md "Scenario from a model"): the Panda's home
// (qpos0, q2 = 0) lines up the axes of joints 1 and 3, where M^-1 diag(M_ii) spans 1:117 and
// K1 = 30 M_ii gave a 1950 1/s velocity-loop mode (it diverged). The centre leaves such a pose
// and the fastest mode is capped at rho_max; a well-conditioned home (servo_arm7) is kept.
TEST(ScenarioFromModel, CentreLeavesASingularHomeAndTheFastestModeIsCapped) {
  using snarc::model::plan_from_model;
  const auto p = plan_from_model(std::string(SNARC_MODELS_DIR_TEST) + "/panda7.xml");
  ASSERT_EQ(p.joints.size(), 7u);
  EXPECT_GT(p.kappa_home, 20.0);
  EXPECT_LE(p.kappa, 20.0);
  EXPECT_FALSE(p.centre_note.empty());
  EXPECT_LE(p.rho, snarc::model::rho_max() * (1 + 1e-6));
  EXPECT_NEAR(snarc::model::rho_max(), 300.0, 1e-9);  // 0.5 x 30 / ((30 + 20) x 1 ms)
  const auto im = import_model(std::string(SNARC_MODELS_DIR_TEST) + "/panda7.xml");
  for (std::size_t i = 0; i < p.joints.size(); ++i) {
    const auto& j = im.joints[im.joint_index(p.joints[i].name)];
    EXPECT_GE(p.joints[i].centre - p.joints[i].amp, j.range_min) << p.joints[i].name;
    EXPECT_LE(p.joints[i].centre + p.joints[i].amp, j.range_max) << p.joints[i].name;
    EXPECT_GT(p.joints[i].k1, 0.0);
  }
  // The cap itself: the gains before it exceed rho_max on a model whose home is kept.
  const auto s = plan_from_model(data("servo_arm7.xml"));
  EXPECT_TRUE(s.centre_note.empty()) << s.centre_note;
  EXPECT_GT(s.rho_initial, snarc::model::rho_max());
  EXPECT_LE(s.rho, snarc::model::rho_max() * (1 + 1e-6));
  EXPECT_NEAR(snarc::model::fastest_mode(s, [&] {
                std::vector<double> k;
                for (const auto& j : s.joints) k.push_back(j.k1);
                return k;
              }(), nullptr), s.rho, 1e-9 * s.rho);
}

// Includes and meshes get the scenario files' input rules: regular files only, at most
// SNARC_MAX_INPUT_BYTES (16 MiB by default); the message names the file and its role.
TEST(ModelImport, IncludesAndMeshesAreRegularFilesWithinTheInputLimit) {
  const fs::path dir = fs::temp_directory_path() / "snarc_model_limits";
  fs::remove_all(dir);
  fs::create_directories(dir / "assets");
  const std::string body =
      "<worldbody><body><inertial mass='1' diaginertia='1 1 1'/><joint name='j' axis='0 0 1'/>"
      "<geom type='mesh' mesh='m'/></body></worldbody>";
  { std::ofstream(dir / "arm.xml") << "<mujoco><compiler meshdir='assets'/><include file='big.xml'/>" << body << "</mujoco>"; }
  { std::ofstream(dir / "big.xml") << "<mujoco><asset><mesh name='m' file='m.stl'/></asset><!--" << std::string(3000, 'x') << "--></mujoco>"; }
  ASSERT_EQ(mkfifo((dir / "assets" / "m.stl").c_str(), 0600), 0);
  // A FIFO mesh: refused, not skipped as missing (reading it would block).
  std::string e = error_of((dir / "arm.xml").string());
  EXPECT_NE(e.find("<mesh> file '" + (dir / "assets" / "m.stl").string() + "' is not a regular file"), std::string::npos) << e;
  fs::remove(dir / "assets" / "m.stl");
  { std::ofstream(dir / "assets" / "m.stl") << std::string(5000, ' '); }
  ASSERT_EQ(setenv("SNARC_MAX_INPUT_BYTES", "4000", 1), 0);
  e = error_of((dir / "arm.xml").string());
  EXPECT_NE(e.find("<mesh> file '" + (dir / "assets" / "m.stl").string() + "' is 5000 bytes, above the input limit of 4000 bytes; set SNARC_MAX_INPUT_BYTES"),
            std::string::npos) << e;
  ASSERT_EQ(setenv("SNARC_MAX_INPUT_BYTES", "2000", 1), 0);
  e = error_of((dir / "arm.xml").string());
  EXPECT_NE(e.find("included file '" + (dir / "big.xml").string() + "' is "), std::string::npos) << e;
  EXPECT_NE(e.find("above the input limit of 2000 bytes"), std::string::npos) << e;
  // URDF meshes too.
  ASSERT_EQ(setenv("SNARC_MAX_INPUT_BYTES", "4000", 1), 0);
  { std::ofstream(dir / "assets" / "l.stl") << std::string(5000, ' '); }
  { std::ofstream(dir / "r.urdf") << "<robot name='r'><mujoco><compiler meshdir='assets'/></mujoco><link name='a'>"
                                     "<inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/>"
                                     "</inertial><visual><geometry><mesh filename='package://x/l.stl'/></geometry></visual></link></robot>"; }
  e = error_of((dir / "r.urdf").string());
  EXPECT_NE(e.find("mesh file '" + (dir / "assets" / "l.stl").string() + "' is 5000 bytes"), std::string::npos) << e;
  ASSERT_EQ(unsetenv("SNARC_MAX_INPUT_BYTES"), 0);
  EXPECT_EQ(snarc::model::input_limit_bytes(), std::uintmax_t{16} << 20);
  fs::remove_all(dir);
}
