// --set overrides: applied to the tree before validation, validated like the file, and a
// bad path or value is reported against the --set text.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "snarc/io/scenario_io.hpp"

namespace {

using snarc::io::load_scenario;
using snarc::io::ScenarioError;

const std::string kPaper = std::string(SNARC_IO_SOURCE_DIR) + "/scenarios/paper_scara.yaml";

// The error of loading the paper scenario with these overrides.
ScenarioError error_with(const std::vector<std::string>& sets) {
  try {
    (void)load_scenario(kPaper, sets);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return ScenarioError("", 0, 0, "", "", "");
}

// Values by index, by controller name, sequences and new keys of known sections.
TEST(Overrides, SetValues) {
  const auto s = load_scenario(kPaper, {"controllers[0].kd=20", "timing.duration=30", "initial.q=[0.1, 0.2]",
                                        "controllers[tanh].Lambda=[10,11]", "plant.joints[1].motor.R=2.5",
                                        "controllers[pd].Kp=50", "trajectory.elbow=up"});
  EXPECT_EQ(s.controllers[0].snarc.kd, (std::vector<double>{20, 20}));
  EXPECT_EQ(s.duration, 30.0);
  EXPECT_EQ(s.q0, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(s.controllers[1].snarc.Lambda, (std::vector<double>{10, 11}));
  EXPECT_EQ(s.plant.joints[1].motor.R, 2.5);
  EXPECT_EQ(s.plant.joints[0].motor.R, 2.0);
  EXPECT_EQ(s.controllers[3].pd.Kp, (std::vector<double>{50, 50}));
  EXPECT_EQ(s.trajectory.infinity.elbow, snarc::plant::Elbow::Up);
}

// Later overrides win; a base-derived controller sees its own override only.
TEST(Overrides, OrderAndInheritance) {
  const auto s = load_scenario(kPaper, {"controllers[1].kd=5", "controllers[1].kd=6"});
  EXPECT_EQ(s.controllers[1].snarc.kd, (std::vector<double>{6, 6}));
  EXPECT_EQ(s.controllers[0].snarc.kd, (std::vector<double>{30, 30}));
  // kd per joint, as Lambda: a sequence of one per joint.
  const auto l = load_scenario(kPaper, {"controllers[1].kd=[5, 7.5]"});
  EXPECT_EQ(l.controllers[1].snarc.kd, (std::vector<double>{5, 7.5}));
}

// Unknown keys, bad values, bad indices: reported against the --set.
TEST(Overrides, Errors) {
  ScenarioError e = error_with({"timing.durration=30"});
  EXPECT_EQ(e.file(), "--set timing.durration=30");
  EXPECT_EQ(e.field(), "timing.durration");
  e = error_with({"controllers[0].kd=-1"});
  EXPECT_EQ(e.field(), "controllers[0].kd");
  EXPECT_EQ(e.found(), "-1");
  e = error_with({"controllers[0].kd=[30, -2]"});
  EXPECT_EQ(e.field(), "controllers[0].kd[1]");
  EXPECT_EQ(e.found(), "-2");
  e = error_with({"controllers[0].kd=[30, 40, 50]"});
  EXPECT_EQ(e.field(), "controllers[0].kd");
  e = error_with({"controllers[9].kd=1"});
  EXPECT_EQ(e.field(), "controllers[9]");
  e = error_with({"controllers[nope].kd=1"});
  EXPECT_NE(e.allowed().find("eq29"), std::string::npos);
  e = error_with({"timing.duration.x=1"});
  EXPECT_EQ(e.field(), "timing.duration");
  e = error_with({"novalue"});
  EXPECT_EQ(e.allowed(), "key.path=value");
  e = error_with({"foo.bar=1"});
  EXPECT_EQ(e.file(), "--set foo.bar=1");
  EXPECT_EQ(e.field(), "foo");
}

// apply_override works on a plain tree too.
TEST(Overrides, PublicApply) {
  YAML::Node root = YAML::Load("a: {b: 1}\nl: [{name: x, v: 1}, {name: y, v: 2}]\n");
  snarc::io::apply_override(root, "a.b=2");
  snarc::io::apply_override(root, "l[y].v=[3, 4]");
  snarc::io::apply_override(root, "c.d=e");
  EXPECT_EQ(root["a"]["b"].as<int>(), 2);
  EXPECT_EQ(root["l"][1]["v"][1].as<int>(), 4);
  EXPECT_EQ(root["c"]["d"].as<std::string>(), "e");
  EXPECT_THROW(snarc::io::apply_override(root, "a.b.c=1"), ScenarioError);
}

}  // namespace
