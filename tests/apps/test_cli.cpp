// The snarc CLI on good input: show / compare --list / run -o, exit codes, the atomic and
// non-destructive output folder, command-line errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using snarc::test::run_cli;
using snarc::test::scratch;

const std::string kPaper = std::string(SNARC_CLI_SOURCE_DIR) + "/scenarios/paper_scara.yaml";
// A short run of the paper scenario.
const std::string kShort = " --set timing.duration=0.5 --set timing.final_window=0.2";

// Remove this process's scratch folders at the end.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(fs::temp_directory_path() / ("snarc_cli_" + std::to_string(::getpid())), ec);
  }
};
[[maybe_unused]] ::testing::Environment* const kCleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

// show prints YAML that show accepts again and prints identically.
TEST(Cli, ShowRoundTrip) {
  const auto dir = scratch("show");
  const auto a = run_cli("show " + kPaper, dir);
  ASSERT_EQ(a.code, 0) << a.err;
  std::ofstream(dir / "resolved.yaml") << a.out;
  const auto b = run_cli("show resolved.yaml", dir);
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  // The embedded scenario is the same file.
  const auto c = run_cli("show", dir);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_EQ(c.out, a.out);
}

// compare --list names the embedded scenario.
TEST(Cli, CompareList) {
  const auto r = run_cli("compare --list", scratch("list"));
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("builtin:paper_scara"), std::string::npos);
}

// run -o writes every file, replaces an earlier output, and keeps no temporary folder.
TEST(Cli, RunWritesOutputs) {
  const auto dir = scratch("run");
  const auto r = run_cli("run " + kPaper + kShort + " --controller eq29 -o out", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("eq29"), std::string::npos);
  for (const char* f : {"indices.json", "table.md", "scenario.yaml", "series_eq29.csv.gz", "reference.csv.gz"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "out" / "series_pd.csv.gz"));
  // Again, with all controllers: the earlier output is replaced.
  const auto r2 = run_cli("compare " + kPaper + kShort + " -o out", dir);
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "series_pd.csv.gz"));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.path().filename() == "out" ? 0 : 1;
  EXPECT_EQ(entries, 0u) << "temporary folders left beside out";
  // The written scenario loads back.
  const auto s = run_cli("show out/scenario.yaml", dir);
  EXPECT_EQ(s.code, 0) << s.err;
}

// A diverged run exits with 3 and still writes its results.
TEST(Cli, DivergedRunKeepsResults) {
  const auto dir = scratch("diverged");
  const auto r = run_cli("run " + kPaper + kShort + " --controller pd --set timing.divergence_velocity=0.5 -o out", dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("error: controller pd"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "indices.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "series_pd.csv.gz"));
}

// A folder that is not an earlier output is never replaced: the output goes beside the
// user's files, and a file whose name the output needs, and that snarc did not write,
// stops the run (exit 1, untouched).
TEST(Cli, RefusesForeignFolder) {
  const auto dir = scratch("foreign");
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "thesis.tex") << "keep me";
  const auto r = run_cli("run " + kPaper + kShort + " --controller pd -o mine", dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(snarc::test::slurp(dir / "mine" / "thesis.tex"), "keep me");
  EXPECT_TRUE(fs::exists(dir / "mine" / "indices.json"));
  fs::create_directories(dir / "proj");
  std::ofstream(dir / "proj" / "scenario.yaml") << "mine";
  const auto p = run_cli("run " + kPaper + kShort + " -o proj", dir);
  EXPECT_EQ(p.code, 1) << p.err;
  EXPECT_NE(p.err.find("snarc cannot prove it wrote it"), std::string::npos) << p.err;
  EXPECT_EQ(snarc::test::slurp(dir / "proj" / "scenario.yaml"), "mine");
  EXPECT_FALSE(fs::exists(dir / "proj" / "indices.json"));
}

// Command-line errors exit with 2; help exits with 0.
TEST(Cli, CommandLineErrors) {
  const auto dir = scratch("args");
  EXPECT_EQ(run_cli("", dir).code, 2);
  EXPECT_EQ(run_cli("frobnicate", dir).code, 2);
  EXPECT_EQ(run_cli("run", dir).code, 2);
  EXPECT_EQ(run_cli("run " + kPaper + " --bogus", dir).code, 2);
  const auto c = run_cli("run " + kPaper + kShort + " --controller nope -o out", dir);
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("allowed one of eq29"), std::string::npos) << c.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(run_cli("--help", dir).code, 0);
  EXPECT_EQ(run_cli("compare builtin:nope", dir).code, 2);
}

}  // namespace
