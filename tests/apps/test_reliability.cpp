// The reliability promises of docs/reliability.md, each tested on the real binary: output
// folders never lose a file snarc did not write, a kill at any step leaves the old or the new
// output complete, a full disk fails loudly with the old output intact, writes to standard
// output are checked, signals stop cleanly, and bad inputs are refused with a bounded cost.
#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using snarc::test::CliResult;
using snarc::test::scratch;
using snarc::test::slurp;

const std::string kPaper = std::string(SNARC_CLI_SOURCE_DIR) + "/scenarios/paper_scara.yaml";
const std::string kShort = " --set timing.duration=0.3 --set timing.final_window=0.1";

// `env <env> snarc <args>` in cwd, stdout and stderr captured.
CliResult run_env(const std::string& env, const std::string& args, const fs::path& cwd) {
  const auto root = fs::temp_directory_path() / ("snarc_cli_" + std::to_string(::getpid()));
  fs::create_directories(root);
  const auto o = root / ".rel_stdout", e = root / ".rel_stderr";
  const std::string cmd = "cd '" + cwd.string() + "' && env " + env + " '" + std::string(SNARC_CLI) + "' " + args +
                          " > '" + o.string() + "' 2> '" + e.string() + "' < /dev/null";
  const int st = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : (WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1);
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

// The binary's path in single quotes (built by appending: GCC 12 warns on "'" + string).
std::string cli_quoted() {
  std::string q(1, '\'');
  q.append(SNARC_CLI);
  q.push_back('\'');
  return q;
}

// Every file under dir (relative path -> bytes), subfolders included.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> m;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); ++it)
    if (it->is_regular_file()) m[fs::relative(it->path(), dir).string()] = slurp(it->path());
  return m;
}

// The snarc part of a folder: every file but the user's ones.
std::map<std::string, std::string> output_part(const fs::path& dir, const std::set<std::string>& user) {
  std::map<std::string, std::string> m = tree(dir);
  for (const auto& u : user) m.erase(u);
  return m;
}

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// The user's files the tests plant inside output folders.
const std::map<std::string, std::string> kUser{{"notes.txt", "my notes\n"}, {"analysis/fit.py", "print(1)\n"}};
std::set<std::string> user_names() {
  std::set<std::string> s;
  for (const auto& [k, v] : kUser) s.insert(k);
  return s;
}

// Notes and a subfolder inside an earlier output survive a new output (and its removals).
TEST(Reliability, UserFilesInsideAnOutputSurvive) {
  const auto dir = scratch("rel_user");
  ASSERT_EQ(run_env("PATH=/nonexistent", "compare " + kPaper + kShort + " -o out", dir).code, 0);
  for (const auto& [k, v] : kUser) put(dir / "out" / k, v);
  const auto r = run_env("PATH=/nonexistent", "run " + kPaper + kShort + " --controller eq29 -o out", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& [k, v] : kUser) EXPECT_EQ(slurp(dir / "out" / k), v) << k;
  EXPECT_TRUE(fs::exists(dir / "out" / "series_eq29.csv.gz"));
  EXPECT_FALSE(fs::exists(dir / "out" / "series_pd.csv.gz")) << "the earlier output's own file goes";
  EXPECT_FALSE(fs::exists(dir / "out" / ".snarc-staging"));
  // A montecarlo output over it: the run files go, the user files stay.
  const auto m = run_env("PATH=/nonexistent", "montecarlo " + kPaper + kShort + " --runs 2 -o out", dir);
  ASSERT_EQ(m.code, 0) << m.err;
  for (const auto& [k, v] : kUser) EXPECT_EQ(slurp(dir / "out" / k), v) << k;
  EXPECT_TRUE(fs::exists(dir / "out" / "montecarlo.json"));
}

// A project folder holding files with output names but no manifest is refused before the
// run, untouched.
TEST(Reliability, ProjectFolderWithOutputNamesIsRefused) {
  const auto dir = scratch("rel_project");
  put(dir / "proj" / "scenario.yaml", "mine\n");
  put(dir / "proj" / "montecarlo.json", "{}\n");
  put(dir / "proj" / "README.md", "readme\n");
  put(dir / "proj" / "src" / "main.c", "int main;\n");
  const auto before = tree(dir / "proj");
  for (const std::string verb : {"run", "montecarlo"}) {
    const auto r = run_env("PATH=/nonexistent", verb + " " + kPaper + kShort + (verb == "montecarlo" ? " --runs 1" : "") +
                           " -o proj", dir);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("cannot prove it wrote"), std::string::npos) << r.err;
    EXPECT_EQ(tree(dir / "proj"), before);
  }
}

// The reference file follows the series' rules: snarc's own goes with an output that has no
// series; a foreign file of that name (not in the manifest) makes a run that needs the name
// stop untouched, and is left alone by one that does not (--series none).
TEST(Reliability, ForeignReferenceFileIsNeverReplaced) {
  const auto dir = scratch("rel_reference");
  const std::string run = "run " + kPaper + kShort + " --controller pd";
  ASSERT_EQ(run_env("PATH=/nonexistent", run + " -o out", dir).code, 0);
  ASSERT_TRUE(fs::exists(dir / "out" / "reference.csv.gz"));
  const auto none = run_env("PATH=/nonexistent", run + " --series none -o out", dir);
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "reference.csv.gz")) << "snarc's own earlier reference goes";
  put(dir / "out" / "reference.csv.gz", "my reference\n");
  const auto before = tree(dir / "out");
  const auto r = run_env("PATH=/nonexistent", run + " -o out", dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("reference.csv.gz"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot prove it wrote"), std::string::npos) << r.err;
  EXPECT_EQ(tree(dir / "out"), before);
  const auto n = run_env("PATH=/nonexistent", run + " --series none -o out", dir);
  ASSERT_EQ(n.code, 0) << n.err;
  EXPECT_EQ(slurp(dir / "out" / "reference.csv.gz"), "my reference\n");
  EXPECT_EQ(slurp(dir / "out" / ".snarc-manifest").find("reference"), std::string::npos);
}

// A file of an earlier output that the user edited is never replaced.
TEST(Reliability, EditedOutputFileIsKept) {
  const auto dir = scratch("rel_edit");
  ASSERT_EQ(run_env("PATH=/nonexistent", "run " + kPaper + kShort + " --controller pd -o out", dir).code, 0);
  put(dir / "out" / "table.md", "my edited table\n");
  const auto before = tree(dir / "out");
  const auto r = run_env("PATH=/nonexistent", "run " + kPaper + kShort + " --controller pd -o out", dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("table.md was changed after snarc wrote it"), std::string::npos) << r.err;
  EXPECT_EQ(tree(dir / "out"), before);
}

// Empty existing folders, missing parents, the umask; -o "" and control characters refused.
TEST(Reliability, FolderNamesAndModes) {
  const auto dir = scratch("rel_names");
  fs::create_directories(dir / "empty");
  EXPECT_EQ(run_env("PATH=/nonexistent", "run " + kPaper + kShort + " --controller pd -o empty", dir).code, 0);
  EXPECT_TRUE(fs::exists(dir / "empty" / "indices.json"));
  const auto p = run_env("PATH=/nonexistent", "run " + kPaper + kShort + " --controller pd -o a/b/c", dir);
  EXPECT_EQ(p.code, 0) << p.err;
  EXPECT_TRUE(fs::exists(dir / "a" / "b" / "c" / "indices.json"));
  // The folder honours the umask (022 here: rwxr-xr-x), not 0700.
  const mode_t old = ::umask(022);
  const auto u = run_env("PATH=/nonexistent", "run " + kPaper + kShort + " --controller pd -o moded", dir);
  ::umask(old);
  ASSERT_EQ(u.code, 0) << u.err;
  struct stat st {};
  ASSERT_EQ(::stat((dir / "moded").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0755u);
  const auto e = run_env("", "run " + kPaper + kShort + " -o ''", dir);
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("folder name is empty"), std::string::npos) << e.err;
  const auto n = run_env("", "run " + kPaper + kShort + " -o \"$(printf 'x\\ny')\"", dir);
  EXPECT_EQ(n.code, 2);
  EXPECT_NE(n.err.find("control character"), std::string::npos) << n.err;
  EXPECT_FALSE(fs::exists(dir / "x\ny"));
}

// Crash consistency: snarc kills itself (SIGKILL) at every step of writing a new output over
// an old one; after `snarc recover` the folder holds exactly the old output or exactly the
// new one, and the user's files are byte-identical.
TEST(Reliability, KillAtEveryStepLeavesOldOrNewOutput) {
  const auto dir = scratch("rel_kill");
  // Reference outputs A (pd + eq29, 0.3 s) and B (eq29 only, 0.2 s), without figures (fast).
  const std::string run_a = "run " + kPaper + kShort + " --controller pd";
  const std::string run_b = "run " + kPaper + " --set timing.duration=0.2 --set timing.final_window=0.1 --controller eq29";
  ASSERT_EQ(run_env("PATH=/nonexistent", run_a + " -o refA", dir).code, 0);
  ASSERT_EQ(run_env("PATH=/nonexistent", run_b + " -o refB", dir).code, 0);
  const auto ref_a = tree(dir / "refA"), ref_b = tree(dir / "refB");
  ASSERT_NE(ref_a, ref_b);
  int kills = 0, saw_old = 0, saw_new = 0;
  for (int k = 1; k < 200; ++k) {
    const fs::path out = dir / "out";
    fs::remove_all(out);
    fs::copy(dir / "refA", out, fs::copy_options::recursive);
    for (const auto& [n, v] : kUser) put(out / n, v);
    const auto r = run_env("PATH=/nonexistent SNARC_TEST_KILL_AT=" + std::to_string(k), run_b + " -o out", dir);
    if (r.code == 0) break;  // k is past the last step: the run finished
    ASSERT_EQ(r.code, 128 + SIGKILL) << "step " << k << ": " << r.err;
    ++kills;
    const auto rec = run_env("", "recover out", dir);
    ASSERT_EQ(rec.code, 0) << rec.err;
    const auto got = output_part(out, user_names());
    const bool is_old = got == ref_a, is_new = got == ref_b;
    EXPECT_TRUE(is_old || is_new) << "step " << k << ": the folder holds a mix (" << got.size() << " files)";
    saw_old += is_old ? 1 : 0;
    saw_new += is_new ? 1 : 0;
    if (is_old) {
      EXPECT_NE(rec.err.find("output before it"), std::string::npos) << rec.err;
    }
    for (const auto& [n, v] : kUser) EXPECT_EQ(slurp(out / n), v) << "step " << k << ": " << n;
    EXPECT_FALSE(fs::exists(out / ".snarc-staging")) << "step " << k;
  }
  // Every step was reached: kills before the commit point keep A, after it give B.
  EXPECT_GE(kills, 15);  // 4 + 1 files (2 steps each), the commit point, renames, removal, manifest
  EXPECT_GT(saw_old, 0);
  EXPECT_GT(saw_new, 0);
  std::cout << "[ figures  ] kill points: " << kills << ", old output kept: " << saw_old
            << ", new output completed: " << saw_new << ", user files lost: 0\n";
}

// Full disk (a 3 MB tmpfs): a new output that does not fit fails with exit 1 naming the
// file, the old output and the user's files stay intact, nothing is left behind.
TEST(Reliability, FullDiskKeepsTheOldOutput) {
  if (::geteuid() != 0) GTEST_SKIP() << "SKIPPED: mounting a tmpfs needs root (CI runs as root)";
  const auto dir = scratch("rel_full");
  const fs::path mnt = dir / "mnt";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=3m") != 0) GTEST_SKIP() << "SKIPPED: cannot mount a tmpfs here";
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  ASSERT_EQ(run_env("PATH=/nonexistent", "run " + kPaper + kShort + " --controller pd -o " + (mnt / "out").string(), dir).code, 0);
  for (const auto& [n, v] : kUser) put(mnt / "out" / n, v);
  const auto before = tree(mnt / "out");
  // The estimate says it does not fit: refused before the run.
  const std::string big = "run " + kPaper + " --set timing.duration=20 -o " + (mnt / "out").string();
  const auto r = run_env("PATH=/nonexistent", big, dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("free"), std::string::npos) << r.err;
  EXPECT_EQ(tree(mnt / "out"), before);
  // Fill the disk so that the estimate passes but the writes cannot: every write is checked.
  {
    std::ofstream fill(mnt / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (fill.write(block.data(), static_cast<std::streamsize>(block.size())) && fill.flush()) {
    }
  }
  fs::resize_file(mnt / "filler", fs::file_size(mnt / "filler") - 200 * 1024);
  const auto f = run_env("PATH=/nonexistent SNARC_TEST_SKIP_FREE_CHECK=1", "compare " + kPaper + kShort + " -o " + (mnt / "out").string(), dir);
  EXPECT_EQ(f.code, 1) << f.err;
  EXPECT_NE(f.err.find("No space left"), std::string::npos) << f.err;
  EXPECT_EQ(tree(mnt / "out"), before) << "the old output and the user files are intact";
  // Standard output to a full disk (filled to the last byte now).
  {
    std::ofstream fill(mnt / "filler2", std::ios::binary);
    const std::string block(512, 'x');
    while (fill.write(block.data(), static_cast<std::streamsize>(block.size())) && fill.flush()) {
    }
  }
  const int st = std::system((cli_quoted() + " show > '" + (mnt / "show.yaml").string() + "' 2>/dev/null").c_str());
  EXPECT_NE(WEXITSTATUS(st), 0) << "show on a full disk must fail";
}

// Standard output: /dev/full and a closed pipe make the command fail; with a closed pipe the
// -o files are still written.
TEST(Reliability, StandardOutputIsChecked) {
  const auto dir = scratch("rel_stdout");
  const int full = std::system((cli_quoted() + " show > /dev/full 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(full), 1);
  const std::string cmd = "cd '" + dir.string() + "' && PATH=/nonexistent '" + std::string(SNARC_CLI) + "' run " + kPaper +
                          kShort + " --controller pd -o piped 2>/dev/null | true; exit \\${PIPESTATUS[0]}";
  const int st = std::system(("bash -c \"" + cmd + "\"").c_str());
  EXPECT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 1);
  EXPECT_TRUE(fs::exists(dir / "piped" / "series_pd.csv.gz"));
}

// SIGTERM and SIGINT stop the run at a sample boundary: exit 143 / 130, one line saying
// what was kept, the earlier output unchanged, no staging left.
TEST(Reliability, SignalsStopCleanly) {
  const auto dir = scratch("rel_signal");
  ASSERT_EQ(run_env("PATH=/nonexistent", "run " + kPaper + kShort + " --controller pd -o out", dir).code, 0);
  const auto before = tree(dir / "out");
  for (const int sig : {SIGTERM, SIGINT}) {
    const auto err = dir / "err.txt";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 2);
      const int nul = ::open("/dev/null", O_WRONLY);
      ::dup2(nul, 1);
      if (::chdir(dir.c_str()) != 0) ::_exit(99);
      ::execl(SNARC_CLI, SNARC_CLI, "run", kPaper.c_str(), "--set", "timing.duration=100", "-o", "out", nullptr);
      ::_exit(98);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    ::kill(pid, sig);
    int st = 0;
    ::waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFEXITED(st)) << "killed instead of stopping";
    EXPECT_EQ(WEXITSTATUS(st), 128 + sig);
    const std::string e = slurp(err);
    EXPECT_NE(e.find("interrupted by"), std::string::npos) << e;
    EXPECT_NE(e.find("is unchanged"), std::string::npos) << e;
    EXPECT_EQ(tree(dir / "out"), before);
  }
}

// Inputs that would block or never end are refused at once (exit 2).
TEST(Reliability, NonRegularInputsAreRefused) {
  const auto dir = scratch("rel_inputs");
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);
  for (const std::string in : {"fifo.yaml", "/dev/zero", "/dev/urandom"}) {
    const auto r = run_env("", "show " + in, dir);
    EXPECT_EQ(r.code, 2) << in << ": " << r.err;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  }
  // The size limit, lowered to 100 bytes.
  const auto big = run_env("SNARC_MAX_INPUT_BYTES=100", "show " + kPaper, dir);
  EXPECT_EQ(big.code, 2);
  EXPECT_NE(big.err.find("SNARC_MAX_INPUT_BYTES"), std::string::npos) << big.err;
  // A seed beyond 2^64 - 1, an unknown verb.
  const auto seed = run_env("", "montecarlo --runs 1 --seed 18446744073709551616", dir);
  EXPECT_EQ(seed.code, 2);
  EXPECT_NE(seed.err.find("18446744073709551615"), std::string::npos) << seed.err;
  const auto verb = run_env("", "frobnicate", dir);
  EXPECT_EQ(verb.code, 2);
  EXPECT_NE(verb.err.find("run, compare, show, montecarlo"), std::string::npos) << verb.err;
}

// A plant that fails to integrate (1e308 disturbance) fails the run (exit 3), never a frozen
// arm reported as completed; Monte Carlo counts such draws as diverged.
TEST(Reliability, PlantFailureIsNotSuccess) {
  const auto dir = scratch("rel_plant");
  const auto r = run_env("", "run " + kPaper + kShort + " --controller eq29 --set plant.joint_defaults.disturbance.step_value=1e308", dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("the plant could not integrate"), std::string::npos) << r.err;
  const auto m = run_env("", "montecarlo " + kPaper + kShort + " --runs 2 --set plant.joint_defaults.disturbance.step_value=1e308", dir);
  EXPECT_EQ(m.code, 3) << m.err;  // failed draws fail the study unless --allow-divergence
  EXPECT_NE(m.err.find("2 of 2 runs diverged"), std::string::npos) << m.err;
}

}  // namespace
