// snarc montecarlo as a real process: files identical for any thread count, the output
// folder, command-line errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using snarc::test::run_cli;
using snarc::test::scratch;
using snarc::test::slurp;

// A short study of the built-in paper scenario with a spread in the masses.
const std::string kSets = " --set timing.duration=2 --set timing.final_window=1 --set uncertainty.mass=0.2";
const std::string kStudy = "montecarlo --runs 4 --seed 7" + kSets;

// Lines of a text.
std::size_t lines(const std::string& t) {
  std::size_t n = 0;
  for (char c : t) n += c == '\n' ? 1 : 0;
  return n;
}

// One thread and two threads write byte-identical files and print the same table.
TEST(CliMonteCarlo, IdenticalForAnyThreadCount) {
  const auto dir = scratch("mc_threads");
  const auto one = run_cli(kStudy + " --threads 1 -o one", dir);
  ASSERT_EQ(one.code, 0) << one.err;
  const auto two = run_cli(kStudy + " --threads 2 -o two", dir);
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  // No progress on a non-terminal stderr: only the one summary line.
  EXPECT_EQ(one.err.rfind("montecarlo: 4 of 4 runs in ", 0), 0u) << one.err;
  EXPECT_EQ(lines(one.err), 1u) << one.err;
  for (const char* f : {"montecarlo.json", "montecarlo.csv", "montecarlo.md", "scenario.yaml", "report.html"}) {
    ASSERT_TRUE(fs::exists(dir / "one" / f)) << f;
    EXPECT_EQ(slurp(dir / "one" / f), slurp(dir / "two" / f)) << f;
  }
  // The summary names the runs and seed; the CSV has a header plus runs x controllers x joints.
  const std::string json = slurp(dir / "one" / "montecarlo.json");
  EXPECT_NE(json.find("\"runs\": 4"), std::string::npos);
  EXPECT_NE(json.find("\"seed\": 7"), std::string::npos);
  EXPECT_NE(json.find("\"p95\""), std::string::npos);
  EXPECT_NE(json.find("\"runs_at_limit\""), std::string::npos);
  const std::string csv = slurp(dir / "one" / "montecarlo.csv");
  EXPECT_EQ(csv.rfind("run,controller,joint,rms_e[rad]", 0), 0u);
  std::size_t controllers = 0;
  for (std::size_t at = json.find("\"diverged\""); at != std::string::npos; at = json.find("\"diverged\"", at + 1))
    ++controllers;
  EXPECT_GT(controllers, 0u);
  EXPECT_EQ(lines(csv), 1 + 4 * controllers * 2);
  EXPECT_NE(one.out.find("| controller | joint | index | mean | std | median | p95 | worst |"), std::string::npos);
  // The written scenario loads back; a second study replaces the first.
  EXPECT_EQ(run_cli("show one/scenario.yaml", dir).code, 0);
  const auto again = run_cli("montecarlo --runs 2 --seed 7" + kSets + " -o one", dir);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(slurp(dir / "one" / "montecarlo.json").find("\"runs\": 2"), std::string::npos);
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.path().filename() == "one" || e.path().filename() == "two" ? 0 : 1;
  EXPECT_EQ(entries, 0u) << "temporary folders left beside the outputs";
}

// A different seed draws different plants.
TEST(CliMonteCarlo, SeedChangesTheDraws) {
  const auto dir = scratch("mc_seed");
  const auto a = run_cli("montecarlo --runs 2 --seed 1" + kSets, dir);
  const auto b = run_cli("montecarlo --runs 2 --seed 2" + kSets, dir);
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_NE(a.out, b.out);
}

// Bad arguments exit 2 with a message naming the option, and create nothing.
TEST(CliMonteCarlo, CommandLineErrors) {
  const auto dir = scratch("mc_args");
  const std::string sets = " --set timing.duration=0.5 --set timing.final_window=0.2";
  const struct {
    std::string args, fragment;
  } cases[] = {
      {" --runs 0 -o out", "--runs"},
      {" --runs -2 -o out", "--runs"},
      {" -o out", "--runs is required"},
      {" --runs 2 --threads -1 -o out", "--threads"},
      {" --runs 2 --seed -1 -o out", "--seed"},
      {" --runs 2 --bogus -o out", "--bogus"},
      {" --runs 2 --set uncertainty.mass=-0.5 -o out", "uncertainty.mass"},
      {"builtin:nope --runs 2 -o out", "no such built-in scenario"},
  };
  for (const auto& c : cases) {
    // The scenario comes first: a positional after --set would be read as another --set.
    const auto r = run_cli("montecarlo " + c.args + sets, dir);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.args;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_EQ(run_cli("montecarlo --help", dir).code, 0);
}

}  // namespace
