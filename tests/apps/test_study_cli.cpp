// Studies as real processes: sweep outputs and bad grid specs (exit 2, nothing written); a
// montecarlo killed with SIGKILL mid-way and resumed writes the same bytes as an uninterrupted
// run; failed runs exit 3 unless --allow-divergence.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using snarc::test::run_cli;
using snarc::test::scratch;
using snarc::test::slurp;

const std::string kShort = " --set timing.duration=0.3 --set timing.final_window=0.1";
const std::string kGrid = " --grid trajectory.omega=0.5:1.5:3 --grid 'plant.joints[0].motor.u_max=[24,30]'";

void expect_same_tree(const fs::path& a, const fs::path& b) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    ++n;
    const fs::path other = b / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(slurp(e.path()), slurp(other)) << e.path().filename();
  }
  std::size_t m = 0;
  for (const auto& e : fs::directory_iterator(b)) m += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(n, m);
}

// Starts `snarc <study> -o out` in dir in the background, stderr into `err`; its pid.
pid_t start_study(const fs::path& dir, const std::string& study, const std::string& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = "cd '" + dir.string() + "' && exec '" + std::string(SNARC_CLI) + "' " + study +
                            " -o out > /dev/null 2> " + err + " < /dev/null";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

}  // namespace

TEST(CliSweep, RowsPerCellAndControllerIdenticalForAnyThreadCount) {
  const auto dir = scratch("sweep");
  const auto one = run_cli("sweep" + kShort + kGrid + " --threads 1 -o one", dir);
  ASSERT_EQ(one.code, 0) << one.err;
  const auto two = run_cli("sweep" + kShort + kGrid + " --threads 2 -o two", dir);
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  for (const char* f : {"sweep.csv", "sweep.json", "sweep.md", "scenario.yaml", "report.html"}) {
    ASSERT_TRUE(fs::exists(dir / "one" / f)) << f;
    EXPECT_EQ(slurp(dir / "one" / f), slurp(dir / "two" / f)) << f;
  }
  const std::string csv = slurp(dir / "one" / "sweep.csv");
  EXPECT_EQ(csv.rfind("cell,i_0,i_1,trajectory.omega,plant.joints[0].motor.u_max,controller,", 0), 0u) << csv;
  std::size_t lines = 0;
  for (char c : csv) lines += c == '\n' ? 1 : 0;
  const std::string json = slurp(dir / "one" / "sweep.json");
  EXPECT_NE(json.find("\"cells\": 6"), std::string::npos);
  std::size_t controllers = 0;
  for (std::size_t at = one.out.find("| 0.5000 | 24.00 |"); at != std::string::npos; at = one.out.find("| 0.5000 | 24.00 |", at + 1))
    ++controllers;
  ASSERT_GT(controllers, 0u);
  EXPECT_EQ(lines, 1 + 6 * controllers);
  // The cell (omega 1.5, u_max 30) is cell 5: indices 2 and 1.
  EXPECT_NE(csv.find("\n5,2,1,1.5,30,"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "one.partial")) << "the working folder is removed after a finished study";
}

TEST(CliSweep, DrawsPerCellAddSpreadColumns) {
  const auto dir = scratch("sweep_draws");
  const auto r = run_cli("sweep" + kShort + " --set uncertainty.mass=0.2 --grid 'trajectory.omega=[0.5,1]' --draws 3 -o out", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(dir / "out" / "sweep.csv");
  EXPECT_NE(csv.find("e_f_j2_p95[rad],e_f_j2_worst[rad]"), std::string::npos);
  EXPECT_NE(csv.find("\n1,1,1,eq29,snarc,3,"), std::string::npos) << csv;
}

TEST(CliSweep, BadSpecsExit2AndWriteNothing) {
  const auto dir = scratch("sweep_bad");
  const struct {
    std::string args, fragment;
  } cases[] = {
      {" --grid trajectory.omega=2:1:3", "empty range"},
      {" --grid 'trajectory.omega=[]'", "empty list"},
      {" --grid trajectory.omega=1:2:0", "count"},
      {" --grid trajectory.omega=a:2:3", "finite number"},
      {" --grid nosuch.path=1:2:3", "nosuch"},
      {" --grid trajectory.omeg=1:2:3", "omeg"},
      {" --grid trajectory.omega=-1:2:3", "trajectory.omega"},
      {" --grid trajectory.omega=1:2:101 --grid trajectory.a=0.1:0.2:100", "maximum 10000"},
      {" --grid trajectory.omega=1:2:2 --grid trajectory.omega=1:3:2", "twice"},
      {" --grid trajectory.omega=1:2:2 --grid trajectory.a=0.1:0.2:2 --heatmap trajectory.omega,x,e_f_j1", "not a swept axis"},
      {" --grid trajectory.omega=1:2:2 --grid trajectory.a=0.1:0.2:2 --heatmap trajectory.omega,trajectory.a,e_f_j9", "unknown"},
      {" --grid trajectory.omega=1:2:2 --heatmap trajectory.omega,trajectory.a,e_f_j1", "not a swept axis"},
      {"", "--grid is required"},
  };
  for (const auto& c : cases) {
    const auto r = run_cli("sweep" + kShort + c.args + " -o out", dir);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(fs::is_empty(dir)) << c.args;
  }
}

// Killed with SIGKILL after some draws were checkpointed; --resume finishes it.
TEST(CliStudy, KilledAndResumedGivesTheSameBytes) {
  const auto dir = scratch("resume");
  const std::string study = "montecarlo --runs 24 --seed 5 --set timing.duration=0.4 --set timing.final_window=0.2 "
                            "--set uncertainty.mass=0.2 --threads 2";
  const auto ref = run_cli(study + " -o ref", dir);
  ASSERT_EQ(ref.code, 0) << ref.err;

  const pid_t pid = start_study(dir, study, "/dev/null");
  ASSERT_GE(pid, 0);
  // Wait for the header and a few entries, then kill.
  const fs::path ck = dir / "out.partial" / "checkpoint.bin";
  std::uintmax_t header = 0, entry = 0;
  bool killed = false;
  for (int i = 0; i < 4000 && !killed; ++i) {
    std::error_code ec;
    const auto size = fs::file_size(ck, ec);
    if (!ec && size > 0 && header == 0) {
      // The header is written whole: its size, and the record size (u64 at offset 8) give an
      // entry's size: item, record, checksum.
      header = size;
      std::uint64_t record = 0;
      std::ifstream in(ck, std::ios::binary);
      in.seekg(8);
      in.read(reinterpret_cast<char*>(&record), 8);
      entry = 8 * (record + 2);
    }
    if (!ec && header > 0 && size >= header + 3 * entry) {
      kill(pid, SIGKILL);
      killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(killed) << "the study never checkpointed three draws";
  ASSERT_TRUE(WIFSIGNALED(st)) << "it finished before the kill";
  ASSERT_FALSE(fs::exists(dir / "out"));
  ASSERT_GT(entry, 16u);
  ASSERT_LT(fs::file_size(ck), header + 24 * entry) << "killed after the last draw";

  // Starting over the unfinished study is refused; resuming finishes it.
  const auto again = run_cli(study + " -o out", dir);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  const auto other = run_cli("montecarlo --runs 24 --seed 6 --set timing.duration=0.4 --set timing.final_window=0.2 "
                             "--set uncertainty.mass=0.2 --resume out",
                             dir);
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("different study"), std::string::npos) << other.err;
  const auto res = run_cli(study + " --resume out", dir);
  ASSERT_EQ(res.code, 0) << res.err;
  EXPECT_NE(res.err.find("from the checkpoint"), std::string::npos) << res.err;
  EXPECT_EQ(res.out, ref.out);
  expect_same_tree(dir / "ref", dir / "out");
  EXPECT_FALSE(fs::exists(dir / "out.partial"));
  EXPECT_EQ(run_cli(study + " --resume out", dir).code, 2) << "nothing left to resume";
}

TEST(CliStudy, FailedRunsExit3UnlessAllowed) {
  const auto dir = scratch("diverge");
  // A divergence threshold below the trajectory's own speed: every closed loop "diverges".
  const std::string study = "montecarlo --runs 2" + kShort + " --set timing.divergence_velocity=0.01";
  const auto r = run_cli(study + " -o out", dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("2 of 2 draws had a failed run"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "montecarlo.json")) << "the results are kept";
  const auto ok = run_cli(study + " --allow-divergence -o out", dir);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.err.find("note: controller"), std::string::npos) << ok.err;
  const auto sw = run_cli("sweep" + kShort + " --set timing.divergence_velocity=0.01 --grid 'trajectory.omega=[1]'", dir);
  EXPECT_EQ(sw.code, 3) << sw.err;
}

namespace {

// Starts `study -o out` in dir (stderr into dir/err.txt), waits until its checkpoint holds a
// few draws, sends `signals`, and returns the exit status.
int signal_study(const fs::path& dir, const std::string& study, const std::vector<int>& signals) {
  const pid_t pid = start_study(dir, study, "err.txt");
  const fs::path ck = dir / "out.partial" / "checkpoint.bin";
  std::uintmax_t first = 0;
  for (int i = 0; i < 4000; ++i) {
    std::error_code ec;
    const auto size = fs::file_size(ck, ec);
    if (!ec && size > 0 && first == 0) first = size;
    if (!ec && first > 0 && size > first) break;  // the header and at least one draw
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (int s : signals) kill(pid, s);
  int st = 0;
  waitpid(pid, &st, 0);
  return st;
}

}  // namespace

// The tool's one signal mechanism (guard.hpp) in a study: SIGTERM stops it at a draw boundary
// with exit 143 and the resume line; two SIGINTs (the second exits at once if the first has
// not finished the stop) give 130 and name the checkpoint either way.
TEST(CliStudy, SignalsStopAtADrawAndNameTheCheckpoint) {
  const std::string study = "montecarlo --runs 400 --seed 5 --set timing.duration=0.4 --set timing.final_window=0.2 "
                            "--threads 1";
  const auto dir = scratch("signals");
  const int st = signal_study(dir, study, {SIGTERM});
  ASSERT_TRUE(WIFEXITED(st)) << "killed instead of stopping";
  EXPECT_EQ(WEXITSTATUS(st), 143);
  const std::string err = slurp(dir / "err.txt");
  EXPECT_NE(err.find("montecarlo: interrupted after"), std::string::npos) << err;
  EXPECT_NE(err.find("--resume out"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_TRUE(fs::exists(dir / "out.partial" / "checkpoint.bin"));

  const auto dir2 = scratch("signals_twice");
  const int st2 = signal_study(dir2, study, {SIGINT, SIGINT});
  ASSERT_TRUE(WIFEXITED(st2)) << "killed instead of stopping";
  EXPECT_EQ(WEXITSTATUS(st2), 130);
  const std::string err2 = slurp(dir2 / "err.txt");
  EXPECT_NE(err2.find("out.partial/checkpoint.bin"), std::string::npos) << err2;
  EXPECT_FALSE(fs::exists(dir2 / "out"));
}

// A completed run whose result is not trustworthy (sim::run_verdict; here every sample is
// rejected by a 1e-9 rad input limit) is counted apart from divergence, in montecarlo.json and
// sweep.json / sweep.csv, and fails the study (exit 3) unless --allow-divergence.
TEST(CliStudy, FailingVerdictsAreCountedAndExit3) {
  const auto dir = scratch("verdict");
  const std::string bad = " --set 'controllers[eq29].safety.input_limit=1e-9'";
  const auto r = run_cli("montecarlo --runs 2" + kShort + bad + " -o out", dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("controller eq29: 0 of 2 runs diverged, 0 non-finite, 0 unbuildable, 2 completed with a "
                       "failing verdict"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("controller pd"), std::string::npos) << "pd has no verdict: " << r.err;
  const std::string json = slurp(dir / "out" / "montecarlo.json");
  const auto eq29 = json.find("\"name\": \"eq29\""), pd = json.find("\"name\": \"pd\"");
  ASSERT_NE(eq29, std::string::npos);
  ASSERT_NE(pd, std::string::npos);
  EXPECT_EQ(json.substr(json.find("\"verdict_failed\"", eq29), 21), "\"verdict_failed\": 2,\n");
  EXPECT_EQ(json.substr(json.find("\"verdict_failed\"", pd), 21), "\"verdict_failed\": 0,\n");
  EXPECT_EQ(run_cli("montecarlo --runs 2" + kShort + bad + " --allow-divergence", dir).code, 0);

  const auto sw = run_cli("sweep" + kShort + bad + " --grid 'trajectory.omega=[1]' -o sw", dir);
  EXPECT_EQ(sw.code, 3) << sw.err;
  EXPECT_NE(sw.err.find("controller runs completed with a failing verdict"), std::string::npos) << sw.err;
  const std::string csv = slurp(dir / "sw" / "sweep.csv");
  EXPECT_NE(csv.find(",controller,type,runs,diverged,nonfinite,unbuildable,verdict_failed,at_limit,"), std::string::npos);
  EXPECT_NE(csv.find(",eq29,snarc,1,0,0,0,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",pd,pd,1,0,0,0,0,"), std::string::npos) << csv;
}
