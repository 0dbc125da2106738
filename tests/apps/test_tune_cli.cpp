// snarc tune as a process: bad bounds and fixes exit 2 with a clear message, a short run writes
// every output (tuned.yaml runs with compare), identical history for any --threads, Ctrl-C
// keeps the best and --resume completes it to the uninterrupted result.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "cli_runner.hpp"

namespace {

using snarc::test::run_cli;
using snarc::test::scratch;
using snarc::test::slurp;
namespace fs = std::filesystem;

// 3 s of the paper scenario with the paper's printed gains: quick and clearly detuned.
const std::string kShort =
    "tune builtin:paper_scara --set timing.duration=3 --set timing.final_window=1 "
    "--set 'controllers[eq29].K1=[0.32,0.15]' --set 'controllers[eq29].Lambda=[46,42]' "
    "--set controllers[eq29].kd=18 --set 'controllers[eq29].Gamma_W=[2,2]' ";
const std::string kOneDraw = "--draws 1 --holdout 1 ";

void expect_refused(const std::string& args, const std::string& needle) {
  const auto d = scratch("tune_bad");
  const auto r = run_cli(kShort + kOneDraw + "--evals 3 -o out " + args, d);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  EXPECT_FALSE(fs::exists(d / "out")) << "nothing written for refused input";
}

TEST(TuneCli, BadBoundsAndFixesExit2) {
  expect_refused("--bound Lambda=100:5", "lower bound above the upper bound");
  expect_refused("--bound K1=nan:5", "finite");
  expect_refused("--bound K1=1:inf", "finite");
  expect_refused("--bound Lambda=5", "NAME=LO:HI");
  expect_refused("--bound share_fb=0.1:1.5", "valid range");
  expect_refused("--fix Lambda=0.3", "(26)");
  expect_refused("--fix kd=2000", "sampled-time rule");
  expect_refused("--fix budget=1.5", "valid range");
  expect_refused("--fix wat=1", "unknown parameter");
  expect_refused("--fix K1[7]=1", "joint index");
  expect_refused("--fix kd=abc", "not a number");
  expect_refused("--controller pd", "not a snarc controller");
  expect_refused("--choices count=16,999", "[1, 256]");
  expect_refused("--tie K1,gamma_alpha", "--tie gamma_alpha: not a per-joint parameter");
  expect_refused("--fix kd[2]=30", "joint index must be 0..1");
  expect_refused("--objective worst", "worst_e_f");
}

TEST(TuneCli, ShortRunWritesEverythingAndTunedScenarioRuns) {
  const auto d = scratch("tune_run");
  const auto r = run_cli(kShort + kOneDraw + "--evals 12 --threads 1 -o out", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "nothing but the summary on a non-terminal";
  EXPECT_NE(r.out.find("Held-out draws"), std::string::npos);
  for (const char* f :
       {"tuned.yaml", "history.csv", "tune.json", "table.md", "scenario.yaml", "indices.json", "report.html"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
  const std::string h = slurp(d / "out" / "history.csv");
  EXPECT_EQ(std::count(h.begin(), h.end(), '\n'), 2 + 12);  // comment, header, 12 evaluations
  const auto c = run_cli("compare out/tuned.yaml", d);
  EXPECT_EQ(c.code, 0) << c.err;
}

TEST(TuneCli, SameHistoryForAnyThreadCount) {
  const auto d = scratch("tune_threads");
  const std::string args = kShort + "--set uncertainty.mass=0.2 --draws 2 --holdout 1 --evals 6 ";
  ASSERT_EQ(run_cli(args + "--threads 1 -o one", d).code, 0);
  ASSERT_EQ(run_cli(args + "--threads 2 -o two", d).code, 0);
  EXPECT_EQ(slurp(d / "one" / "history.csv"), slurp(d / "two" / "history.csv"));
  EXPECT_EQ(slurp(d / "one" / "tuned.yaml"), slurp(d / "two" / "tuned.yaml"));
}

TEST(TuneCli, InterruptKeepsTheBestAndResumeCompletesIt) {
  const auto d = scratch("tune_resume");
  // 10 s runs: long enough for a signal to arrive mid-search.
  std::string args = kShort + kOneDraw + "--set timing.duration=10 --evals 15 --threads 1 ";
  ASSERT_EQ(run_cli(args + "-o full", d).code, 0);
  // SIGINT after a delay: the run stops after its current evaluation and writes its outputs.
  // A signal before the handler is installed kills the process without outputs: wait longer.
  std::string rc;
  for (const char* delay : {"0.5", "1.5", "4"}) {
    fs::remove_all(d / "part");
    const std::string cmd = "cd '" + d.string() + "' && ('" + std::string(SNARC_CLI) + "' " + args +
                            "-o part > part.out 2> part.err & pid=$!; sleep " + delay +
                            "; kill -INT $pid; wait $pid; echo $? > part.rc)";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    rc = slurp(d / "part.rc");
    if (rc.rfind("0", 0) == 0) GTEST_SKIP() << "the run finished before the signal (machine too fast for this test)";
    if (fs::exists(d / "part" / "history.csv")) break;
  }
  EXPECT_EQ(rc, "130\n") << slurp(d / "part.err");
  ASSERT_TRUE(fs::exists(d / "part" / "history.csv")) << slurp(d / "part.err");
  EXPECT_TRUE(fs::exists(d / "part" / "tuned.yaml"));
  EXPECT_NE(slurp(d / "part.err").find("--resume"), std::string::npos);
  const auto r = run_cli("tune --resume part --evals 15 --threads 2 --draws 1 --holdout 1", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(d / "part" / "history.csv"), slurp(d / "full" / "history.csv"));
  EXPECT_EQ(slurp(d / "part" / "tuned.yaml"), slurp(d / "full" / "tuned.yaml"));
  // Other options than the first run's are refused.
  const auto o = run_cli("tune --resume part --evals 16 --draws 1 --holdout 1", d);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("other options"), std::string::npos) << o.err;
}

// The scenario's tune: section drives the run; command-line options override it; a bad bound
// in it exits 2 naming file, line and field, before anything runs.
TEST(TuneCli, TuneSectionAndCommandLineOverrides) {
  const auto d = scratch("tune_section");
  const auto shown = run_cli("show builtin:paper_scara --set timing.duration=2 --set timing.final_window=1", d);
  ASSERT_EQ(shown.code, 0) << shown.err;
  auto write = [&](const std::string& name, const std::string& tune) {
    std::ofstream(d / name) << shown.out << tune;
  };
  write("s.yaml", "tune:\n  controller: eq29\n  evals: 4\n  draws: 1\n  holdout: 1\n  fix: {kd: 25}\n");
  const auto a = run_cli("tune s.yaml --threads 1 -o a", d);
  ASSERT_EQ(a.code, 0) << a.err;
  const std::string ha = slurp(d / "a" / "history.csv");
  EXPECT_EQ(std::count(ha.begin(), ha.end(), '\n'), 2 + 4);
  EXPECT_NE(ha.find("draws=1;"), std::string::npos);
  // --evals and --bound kd (replacing the section's fix of kd) from the command line.
  const auto b = run_cli("tune s.yaml --threads 1 --evals 3 --bound kd=10:100 -o b", d);
  ASSERT_EQ(b.code, 0) << b.err;
  const std::string hb = slurp(d / "b" / "history.csv");
  EXPECT_EQ(std::count(hb.begin(), hb.end(), '\n'), 2 + 3);
  EXPECT_NE(hb.find("bounds=kd=10:100,;fixes=;"), std::string::npos) << hb.substr(0, hb.find('\n'));
  // A bad bound in the file: exit 2, file:line: field, nothing written.
  const std::size_t lines = static_cast<std::size_t>(std::count(shown.out.begin(), shown.out.end(), '\n'));
  write("bad.yaml", "tune:\n  bounds:\n    Lambda: [100, 5]\n");
  const auto e = run_cli("tune bad.yaml -o c", d);
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("bad.yaml:" + std::to_string(lines + 3) + ": tune.bounds.Lambda: lower bound above the upper bound"),
            std::string::npos)
      << e.err;
  EXPECT_FALSE(fs::exists(d / "c"));
}

}  // namespace
