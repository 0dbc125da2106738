// The tune: section: read, dumped back, and refused with file, line, field and the allowed
// range for unknown keys, bad bounds (lower > upper, non-finite), fixed values outside their
// validity, (26) and the sampled-time rule.
#include <gtest/gtest.h>

#include <string>

#include "snarc/io/scenario_io.hpp"

namespace {

using snarc::io::dump_scenario;
using snarc::io::load_scenario_text;
using snarc::io::ScenarioError;

// One snarc controller of two joints (the default plant) and a pd, then the tune section.
const std::string kHead =
    "timing: {duration: 3, final_window: 1}\ncontrollers:\n  - name: eq29\n  - {name: pd, type: pd, Kp: [1, 1], Kd: [1, 1]}\n"
    "# five lines: the tune section starts on line 6\n";

ScenarioError error_of(const std::string& tune) {
  try {
    (void)load_scenario_text(kHead + tune, "t.yaml");
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << tune;
  return ScenarioError("", 0, 0, "", "", "");
}

TEST(TuneSection, ReadAndDumpedBack) {
  const std::string tune =
      "tune:\n  controller: eq29\n  draws: 3\n  holdout: 2\n  evals: 50\n  time: 60\n  seed: 7\n  robust: worst\n"
      "  objective: rms_u\n  global: none\n  margin: 0.4\n  fix: {kd: 30, 'K1[1]': 2}\n"
      "  bounds:\n    Lambda: [5, 100]\n  choices: {count: [16, 32]}\n";
  const auto s = load_scenario_text(kHead + tune, "t.yaml");
  const auto& t = s.tune;
  EXPECT_TRUE(t.present);
  EXPECT_EQ(t.controller, "eq29");
  EXPECT_EQ(t.draws, 3u);
  EXPECT_EQ(t.holdout, 2u);
  EXPECT_EQ(t.evals, 50u);
  EXPECT_EQ(t.time, 60.0);
  EXPECT_EQ(t.seed, 7u);
  EXPECT_EQ(t.robust, "worst");
  EXPECT_EQ(t.objective, "rms_u");
  EXPECT_EQ(t.global, "none");
  EXPECT_EQ(t.margin, 0.4);
  ASSERT_EQ(t.fixes.size(), 2u);
  EXPECT_EQ(t.fixes[1].name, "K1[1]");
  EXPECT_EQ(t.fixes[1].value, 2.0);
  ASSERT_EQ(t.bounds.size(), 1u);
  EXPECT_EQ(t.bounds[0].lo, 5.0);
  EXPECT_EQ(t.bounds[0].hi, 100.0);
  EXPECT_NE(t.bounds[0].where.find("t.yaml:19: tune.bounds.Lambda"), std::string::npos) << t.bounds[0].where;
  EXPECT_EQ(t.count_choices.size(), 2u);
  // dump -> load -> dump is stable, and a scenario without the section dumps none.
  const std::string d = dump_scenario(s);
  EXPECT_EQ(dump_scenario(load_scenario_text(d, "d.yaml")), d);
  EXPECT_EQ(dump_scenario(load_scenario_text(kHead, "d.yaml")).find("tune:"), std::string::npos);
}

struct Bad {
  const char* tune;
  int line;
  const char* field;
  const char* needle;
};

TEST(TuneSection, BadInputNamesFileLineFieldAndRange) {
  const Bad cases[] = {
      {"tune:\n  drawz: 3\n", 7, "tune.drawz", "one of the keys"},
      {"tune:\n  bounds: {Lambda: [100, 5]}\n", 7, "tune.bounds.Lambda", "lower bound above the upper bound"},
      {"tune:\n  bounds:\n    K1: [.nan, 5]\n", 8, "tune.bounds.K1[0]", "a finite number"},
      {"tune:\n  bounds:\n    K1: [1, .inf]\n", 8, "tune.bounds.K1[1]", "a finite number"},
      {"tune:\n  bounds: {Lambda: 5}\n", 7, "tune.bounds.Lambda", "[lower, upper]"},
      {"tune:\n  bounds: {share_fb: [0.1, 1.5]}\n", 7, "tune.bounds.share_fb", "valid range (0, 1)"},
      {"tune:\n  bounds: {kd: [600, 900]}\n", 7, "tune.bounds.kd", "sampled-time rule"},
      {"tune:\n  fix: {Lambda: 0.3}\n", 7, "tune.fix.Lambda", "(26)"},
      {"tune:\n  fix:\n    kd: 2000\n", 8, "tune.fix.kd", "sampled-time rule"},
      {"tune:\n  fix: {budget: 1.2}\n", 7, "tune.fix.budget", "valid range (0, 0.999]"},
      {"tune:\n  fix: {wat: 1}\n", 7, "tune.fix.wat", "unknown parameter"},
      {"tune:\n  fix: {'K1[5]': 1}\n", 7, "tune.fix.K1[5]", "joint index must be 0..1"},
      {"tune:\n  fix: {kd: 30}\n  bounds: {kd: [5, 50]}\n", 7, "tune.fix.kd", "either fixed or searched"},
      {"tune:\n  controller: pd\n", 7, "tune.controller", "a snarc controller"},
      {"tune:\n  controller: nope\n", 7, "tune.controller", "eq29, pd"},
      {"tune:\n  draws: 0\n", 7, "tune.draws", "an integer in 1..100000"},
      {"tune:\n  margin: 2\n", 7, "tune.margin", "(0, 2)"},
      {"tune:\n  choices: {count: [16, 999]}\n", 7, "tune.choices.count[1]", "1..256"},
      {"tune:\n  objective: worst\n", 7, "tune.objective", "worst_e_f"},
  };
  for (const Bad& b : cases) {
    const ScenarioError e = error_of(b.tune);
    EXPECT_EQ(e.file(), "t.yaml") << b.tune;
    EXPECT_EQ(e.line(), b.line) << b.tune << e.what();
    EXPECT_EQ(e.field(), b.field) << b.tune << e.what();
    EXPECT_NE(std::string(e.what()).find(b.needle), std::string::npos) << b.tune << e.what();
  }
}

}  // namespace
