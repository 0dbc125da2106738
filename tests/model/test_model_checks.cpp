// Model checks after MuJoCo 2.2.2 compiled a file: what it lets through and snarc refuses
// (model size, negative or non-finite joint numbers, gravity), the actuator block that could
// not be read named in the no-limit message, and inspect --json valid for non-UTF-8 names.
// Tiny models written here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "model_checks.hpp"  // src/model: kMaxModelDofs
#include "snarc/model/inspect.hpp"
#include "snarc/model/model_import.hpp"
#include "snarc/model/scenario_from_model.hpp"

namespace fs = std::filesystem;

namespace {

// One hinge on one body; `joint` and `option` are spliced into the elements.
std::string arm(const std::string& joint, const std::string& option = "") {
  return "<mujoco><option " + option + "/><worldbody><body name='l1'>"
         "<inertial pos='0 0 0.1' mass='1' diaginertia='0.01 0.01 0.01'/>"
         "<joint name='j1' axis='0 1 0' actuatorfrcrange='-10 10' " + joint + "/></body></worldbody></mujoco>";
}

// Writes `text` to a file in the temp folder and returns import_model's error ("" when none).
std::string error_of(const std::string& text, const char* name = "snarc_check.xml") {
  const fs::path p = fs::temp_directory_path() / name;
  { std::ofstream(p, std::ios::binary) << text; }
  try {
    (void)snarc::model::import_model(p.string());
  } catch (const std::runtime_error& e) {
    fs::remove(p);
    return e.what();
  }
  fs::remove(p);
  return "";
}

// Two 0.1 kg slide fingers f1, f2 tied by <equality><joint joint1 joint2> with f = -f
// (written to the temp folder; the caller removes it).
fs::path fingers(const char* name, const char* joint1, const char* joint2) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << "<mujoco><worldbody>"
                      "<body name='a'><inertial pos='0 0 0' mass='0.1' diaginertia='1e-4 1e-4 1e-4'/>"
                      "<joint name='f1' type='slide' axis='0 1 0' range='0 0.04' actuatorfrcrange='-10 10'/></body>"
                      "<body name='b'><inertial pos='0 0 0' mass='0.1' diaginertia='1e-4 1e-4 1e-4'/>"
                      "<joint name='f2' type='slide' axis='0 1 0' range='-0.04 0' actuatorfrcrange='-10 10'/></body>"
                      "</worldbody><equality><joint joint1='" << joint1 << "' joint2='" << joint2
                   << "' polycoef='0 -1 0 0 0'/></equality></mujoco>";
  return p;
}

}  // namespace

TEST(ModelChecks, NegativeAndNonFiniteJointNumbersAreRefused) {
  EXPECT_EQ(error_of(arm("damping='1' armature='0.1'")), "");
  const std::string arm_neg = error_of(arm("armature='-0.1'"));
  EXPECT_NE(arm_neg.find("joint 1 'j1': armature found -0.1, allowed a finite number >= 0"), std::string::npos) << arm_neg;
  EXPECT_NE(error_of(arm("damping='-2'")).find("'j1': damping found -2"), std::string::npos);
  EXPECT_NE(error_of(arm("frictionloss='-1'")).find("'j1': frictionloss found -1"), std::string::npos);
  const std::string inf = error_of(arm("limited='true' range='-inf inf'"));
  EXPECT_NE(inf.find("'j1': range found [-inf, inf], allowed two finite numbers"), std::string::npos) << inf;
  const std::string g = error_of(arm("", "gravity='0 0 nan'"));
  EXPECT_NE(g.find("<option gravity>: found (0, 0, nan), allowed three finite numbers"), std::string::npos) << g;
}

TEST(ModelChecks, ModelSizeIsBounded) {
  // kMaxModelDofs hinges load; one more is refused before any sampling or stepping.
  const auto flat = [](int n) {
    std::string b;
    for (int i = 0; i < n; ++i)
      b += "<body pos='" + std::to_string(0.01 * i) + " 0 0'><inertial pos='0 0 0' mass='0.1' diaginertia='1e-3 1e-3 1e-3'/>"
           "<joint name='j" + std::to_string(i) + "' axis='0 0 1'/></body>";
    return "<mujoco><worldbody>" + b + "</worldbody></mujoco>";
  };
  EXPECT_EQ(error_of(flat(snarc::model::kMaxModelDofs)), "");
  const std::string e = error_of(flat(snarc::model::kMaxModelDofs + 1));
  EXPECT_NE(e.find("the model has 129 degrees of freedom (129 joints, 130 bodies)"), std::string::npos) << e;
  EXPECT_NE(e.find("accepts at most 128"), std::string::npos) << e;
}

TEST(ModelChecks, AnUnreadableActuatorBlockIsNamedWhereTheLimitIsMissing) {
  // The actuator names a joint the model does not have: MuJoCo refuses the block, the
  // no-limit message says so instead of only "no torque limit".
  const fs::path p = fs::temp_directory_path() / "snarc_check_act.xml";
  {
    std::ofstream(p) << "<mujoco><worldbody><body><inertial pos='0 0 0.1' mass='1' diaginertia='0.01 0.01 0.01'/>"
                        "<joint name='j1' axis='0 1 0'/></body></worldbody>"
                        "<actuator><motor joint='j9' ctrlrange='-5 5'/></actuator></mujoco>";
  }
  std::string e;
  try {
    (void)snarc::model::plan_from_model(p.string());
  } catch (const std::runtime_error& x) {
    e = x.what();
  }
  fs::remove(p);
  EXPECT_NE(e.find("joint 1 'j1' has no torque limit"), std::string::npos) << e;
  EXPECT_NE(e.find("its <actuator> block was not read (MuJoCo 2.2.2: "), std::string::npos) << e;
  EXPECT_NE(e.find("j9"), std::string::npos) << e;
}

TEST(ModelChecks, InspectJsonStaysUtf8ForRawByteNames) {
  // A Latin-1 byte in a joint name (0xE9) becomes U+FFFD; UTF-8 names pass unchanged.
  const fs::path p = fs::temp_directory_path() / "snarc_check_latin1.xml";
  { std::ofstream(p, std::ios::binary) << arm("").replace(arm("").find("'j1'"), 4, "'j\xE9'"); }
  const std::string j = snarc::model::inspect_json(snarc::model::inspect(p.string(), 2));
  fs::remove(p);
  EXPECT_NE(j.find("\"name\": \"j\\ufffd\""), std::string::npos) << j;
  EXPECT_EQ(j.find('\xE9'), std::string::npos);
  const fs::path q = fs::temp_directory_path() / "snarc_check_utf8.xml";
  { std::ofstream(q, std::ios::binary) << arm("").replace(arm("").find("'j1'"), 4, "'j\xC3\xA9'"); }
  const std::string u = snarc::model::inspect_json(snarc::model::inspect(q.string(), 2));
  fs::remove(q);
  EXPECT_NE(u.find("\"name\": \"j\xC3\xA9\""), std::string::npos) << u;
}

TEST(ModelChecks, DrivenJointsTiedByAnEqualityAreRefused) {
  // Two fingers tied by <equality><joint> (as Menagerie's grippers): driving both would make
  // the trajectory fight the constraint; driving one leaves the other to follow.
  const fs::path p = fingers("snarc_check_eq.xml", "f1", "f2");
  const auto im = snarc::model::import_model(p.string());
  EXPECT_EQ(im.joints[0].coupled_to, "f2");
  EXPECT_EQ(im.joints[1].coupled_to, "f1");
  std::string e;
  try {
    (void)snarc::model::plan_from_model(p.string());
  } catch (const std::runtime_error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("joints 1 'f1' and 2 'f2' are tied by an <equality><joint>"), std::string::npos) << e;
  EXPECT_NE(e.find("(--joints f1)"), std::string::npos) << e;
  EXPECT_NO_THROW((void)snarc::model::plan_from_model(p.string(), {"f1"}));
  fs::remove(p);
}

TEST(ModelChecks, APassiveJointTiedToADrivenOneFollowsItInTheInverseDynamics) {
  // f2 = -f1 (two 0.1 kg fingers, gravity across the slides): driving f1 moves 0.2 kg, so
  // the peak force is 0.2 amp omega^2, not a fight against the tie with f2 held at home.
  const fs::path p = fingers("snarc_check_follow.xml", "f2", "f1");
  for (const char* driven : {"f1", "f2"}) {
    const auto plan = snarc::model::plan_from_model(p.string(), {driven});
    const auto& j = plan.joints[0];
    EXPECT_NEAR(j.tau_peak, 0.2 * j.amp * j.omega * j.omega, 0.02 * 0.2 * j.amp * j.omega * j.omega) << driven;
  }
  fs::remove(p);
}

TEST(ModelChecks, AHomeOutsideItsRangeSearchesCentresInsideIt) {
  // A nearly singular pair (home kappa far above the limit: the centre search runs) whose
  // keyframe puts j2 at 5 rad, outside [-1, 1]: the candidates stay in the range.
  const fs::path p = fs::temp_directory_path() / "snarc_check_home.xml";
  {
    std::ofstream(p) << "<mujoco><compiler angle='radian'/><worldbody>"
                        "<body><inertial pos='0 0 0' mass='0.01' diaginertia='1e-5 1e-5 1e-5'/>"
                        "<joint name='j1' axis='0 0 1' range='-2 2' actuatorfrcrange='-50 50'/>"
                        "<body pos='0.02 0 0'><inertial pos='0.3 0 0' mass='1' diaginertia='1e-4 1e-4 1e-4'/>"
                        "<joint name='j2' axis='0 0 1' range='-1 1' actuatorfrcrange='-50 50'/></body></body>"
                        "</worldbody><keyframe><key name='home' qpos='0 5'/></keyframe></mujoco>";
  }
  const auto plan = snarc::model::plan_from_model(p.string());
  fs::remove(p);
  ASSERT_EQ(plan.joints.size(), 2u);
  const double lo[] = {-2, -1}, hi[] = {2, 1};
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(plan.joints[i].amp, 0) << i;
    EXPECT_GE(plan.joints[i].centre - plan.joints[i].amp, lo[i]) << i;
    EXPECT_LE(plan.joints[i].centre + plan.joints[i].amp, hi[i]) << i;
  }
}
