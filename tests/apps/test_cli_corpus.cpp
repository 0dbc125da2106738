// The bad-scenario corpus (tests/io/bad_scenarios/cases.txt): every case exits with 2, says
// the expected fragment on stderr, and `run -o DIR` leaves no DIR (nor a temporary one).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

struct Case {
  std::string args;      ///< file and extra arguments
  std::string fragment;  ///< expected in stderr
  std::string id;        ///< test name
};

// cases.txt: "<file> [args] | <fragment>", '#' comments.
std::vector<Case> load_cases() {
  std::vector<Case> all;
  std::ifstream in(std::string(SNARC_BAD_SCENARIOS) + "/cases.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar = line.find(" | ");
    if (bar == std::string::npos) continue;
    Case c{line.substr(0, bar), line.substr(bar + 3), ""};
    for (char ch : c.args) c.id += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    c.id += '_';
    c.id += std::to_string(all.size());
    all.push_back(c);
  }
  return all;
}

// Readable parameter names in test output.
void PrintTo(const Case& c, std::ostream* os) { *os << c.args; }

class BadScenario : public ::testing::TestWithParam<Case> {};

// `snarc show FILE`: exit 2 and the message.
TEST_P(BadScenario, ShowFailsWithMessage) {
  const Case& c = GetParam();
  const auto r = snarc::test::run_cli("show " + c.args, SNARC_BAD_SCENARIOS);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(c.fragment), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(r.out, "");
}

// `snarc run FILE -o DIR`: exit 2, nothing written.
TEST_P(BadScenario, RunWritesNothing) {
  const Case& c = GetParam();
  const auto dir = snarc::test::scratch("bad_" + c.id);
  const auto r = snarc::test::run_cli("run " + c.args + " -o '" + (dir / "out").string() + "'", SNARC_BAD_SCENARIOS);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(c.fragment), std::string::npos) << "stderr: " << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "something was written into " << dir;
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScenario, ::testing::ValuesIn(load_cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.id; });

// The corpus is as large as promised: at least 40 files, each used by a case.
TEST(BadScenarioCorpus, Size) {
  namespace fs = std::filesystem;
  const auto cases = load_cases();
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(SNARC_BAD_SCENARIOS)) {
    if (e.path().extension() != ".yaml" || e.path().filename() == "ok.yaml") continue;
    ++files;
    bool used = false;
    for (const auto& c : cases) used = used || c.args.rfind(e.path().filename().string(), 0) == 0;
    EXPECT_TRUE(used) << e.path() << " has no case in cases.txt";
  }
  EXPECT_GE(files, 40u);
}

}  // namespace
