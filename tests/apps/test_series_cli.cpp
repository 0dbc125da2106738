// The series of `snarc run` / `snarc compare` (apps/snarc/series_output.cpp): streamed to disk
// so that peak memory stays flat in the run's duration; csv.gz holds the same rows as csv;
// the default precision keeps each column within its stated resolution; --series none and
// every=K change the series only (indices.json identical); the reference is one file per
// output, the one every controller followed; bad option values exit 2.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using snarc::test::run_cli;
using snarc::test::scratch;
using snarc::test::slurp;

const std::string kPaper = std::string(SNARC_CLI_SOURCE_DIR) + "/scenarios/paper_scara.yaml";
const std::string kShort = " --set timing.duration=0.4 --set timing.final_window=0.1";
// Figures are not what these tests are about (and gnuplot's memory is not snarc's).
const std::string kNoPlot = "PATH=/nonexistent ";

// This process's scratch folders go when the suite ends.
class Series : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(fs::temp_directory_path() / ("snarc_cli_" + std::to_string(::getpid())), ec);
  }
};

// `env snarc args` in cwd; exit code and the child's peak resident set (KiB, wait4).
int run_measured(const std::string& env, const std::string& args, const fs::path& cwd, long& max_rss_kib) {
  const std::string cmd = "cd '" + cwd.string() + "' && exec env " + env + " '" + std::string(SNARC_CLI) + "' " + args +
                          " > /dev/null 2> '" + (cwd / "stderr.txt").string() + "' < /dev/null";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int st = 0;
  struct rusage ru {};
  ::wait4(pid, &st, 0, &ru);
  max_rss_kib = ru.ru_maxrss;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string gunzip(const fs::path& p) {
  gzFile g = ::gzopen(p.c_str(), "rb");
  if (g == nullptr) return "<cannot open " + p.string() + ">";
  std::string out;
  char buf[1 << 16];
  int n = 0;
  while ((n = ::gzread(g, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  const bool bad = n < 0;
  ::gzclose(g);
  return bad ? "<corrupt " + p.string() + ">" : out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> v;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) v.push_back(cur);
  if (!s.empty() && s.back() == sep && sep == ',') v.emplace_back();
  return v;
}

std::vector<std::string> series_files(const fs::path& d) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().filename().string().rfind("series_", 0) == 0) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

// Peak memory of one controller's run does not grow with the duration: 20 s and 200 s (x10)
// differ by less than 6 MB. With the series held in memory (before streaming) the 200 s run
// kept 200,000 rows x 23 doubles = 37 MB more than the 20 s one.
TEST_F(Series, PeakMemoryIsFlatInDuration) {
  const auto dir = scratch("series_rss");
  const std::string base = "run " + kPaper + " --controller pd --set timing.plant_step=0.001 --set timing.final_window=1";
  std::string env = kNoPlot;
#if defined(__SANITIZE_ADDRESS__)
  env += "ASAN_OPTIONS=quarantine_size_mb=1:detect_leaks=0 ";  // freed blocks would count as resident
#endif
  long short_kib = 0, long_kib = 0;
  ASSERT_EQ(run_measured(env, base + " --set timing.duration=20 -o short", dir, short_kib), 0) << slurp(dir / "stderr.txt");
  ASSERT_EQ(run_measured(env, base + " --set timing.duration=200 -o long", dir, long_kib), 0) << slurp(dir / "stderr.txt");
  ASSERT_GT(fs::file_size(dir / "long" / "series_pd.csv.gz"), 5 * fs::file_size(dir / "short" / "series_pd.csv.gz"));
  const double grow_mb = static_cast<double>(long_kib - short_kib) / 1024.0;
  std::cout << "[ figures  ] peak RSS 20 s: " << static_cast<double>(short_kib) / 1024.0
            << " MB, 200 s: " << static_cast<double>(long_kib) / 1024.0
            << " MB, growth " << grow_mb << " MB (limit 6)\n";
  EXPECT_LT(grow_mb, 6.0);
}

// Rows of a series file: its lines split at commas (gzip files decompressed).
std::vector<std::vector<std::string>> rows(const fs::path& p) {
  const std::string text = p.extension() == ".gz" ? gunzip(p) : slurp(p);
  std::vector<std::vector<std::string>> out;
  for (const std::string& line : split(text, '\n')) out.push_back(split(line, ','));
  return out;
}

// snarc compare of the short paper scenario with `opts` into dir/out, figures skipped.
void compare(const fs::path& dir, const std::string& opts, const std::string& out) {
  long kib = 0;
  ASSERT_EQ(run_measured(kNoPlot, "compare " + kPaper + kShort + " " + opts + " -o " + out, dir, kib), 0)
      << opts << ": " << slurp(dir / "stderr.txt");
}

// csv.gz decompresses to the very bytes of csv; --series none / every=K / other precisions
// change the series only: indices.json is byte-identical.
TEST_F(Series, FormatsHoldTheSameRowsAndIndices) {
  const auto dir = scratch("series_formats");
  compare(dir, "--series-format csv", "csv");
  compare(dir, "", "gz");
  compare(dir, "--series none", "none");
  compare(dir, "--series every=7 --series-precision exact --series-format csv", "every");
  compare(dir, "--series-precision 5", "digits");
  const std::string indices = slurp(dir / "csv" / "indices.json");
  ASSERT_FALSE(indices.empty());
  for (const char* d : {"gz", "none", "every", "digits"}) EXPECT_EQ(slurp(dir / d / "indices.json"), indices) << d;
  // Same files, csv and csv.gz; the gzip bytes are the csv bytes.
  const std::vector<std::string> csv = series_files(dir / "csv"), gz = series_files(dir / "gz");
  ASSERT_EQ(csv.size(), 7u);
  ASSERT_EQ(gz.size(), csv.size());
  for (std::size_t i = 0; i < csv.size(); ++i) {
    EXPECT_EQ(gz[i], csv[i] + ".gz");
    const std::string plain = slurp(dir / "csv" / csv[i]);
    EXPECT_EQ(gunzip(dir / "gz" / gz[i]), plain) << gz[i];
    EXPECT_EQ(split(plain, '\n').size(), 401u) << "header + 400 samples";
  }
  const std::string ref = slurp(dir / "csv" / "reference.csv");
  EXPECT_EQ(gunzip(dir / "gz" / "reference.csv.gz"), ref);
  EXPECT_EQ(split(ref, '\n').size(), 401u) << "header + 400 samples";
  // none: no series file and no reference, not even in the manifest.
  EXPECT_TRUE(series_files(dir / "none").empty());
  EXPECT_FALSE(fs::exists(dir / "none" / "reference.csv.gz"));
  EXPECT_EQ(slurp(dir / "none" / ".snarc-manifest").find("series_"), std::string::npos);
  EXPECT_EQ(slurp(dir / "none" / ".snarc-manifest").find("reference"), std::string::npos);
  // every=7: samples 0, 7, 14, ... (58 of 400), each the exact value; the reference alike.
  const auto e = rows(dir / "every" / "series_eq29.csv");
  ASSERT_EQ(e.size(), 1u + 58u);
  for (std::size_t r = 1; r < e.size(); ++r) EXPECT_NEAR(std::stod(e[r][0]), 0.007 * static_cast<double>(r - 1), 1e-12);
  const auto er = rows(dir / "every" / "reference.csv");
  ASSERT_EQ(er.size(), e.size());
  for (std::size_t r = 1; r < e.size(); ++r) EXPECT_EQ(er[r][0], e[r][0]);
  // 5 significant digits.
  const auto g = rows(dir / "digits" / "series_eq29.csv.gz");
  ASSERT_EQ(g.size(), 401u);
  EXPECT_LE(g[200][1].size(), 8u) << g[200][1];  // e.g. -0.12345
  // 2 significant digits: the values are rounded, t (the row key) stays on its 1 ms grid.
  compare(dir, "--series-precision 2", "digits2");
  const auto g2 = rows(dir / "digits2" / "series_eq29.csv.gz");
  ASSERT_EQ(g2.size(), 401u);
  for (std::size_t r = 1; r < g2.size(); ++r) EXPECT_NEAR(std::stod(g2[r][0]), 0.001 * static_cast<double>(r - 1), 1e-12);
  EXPECT_LE(g2[200][1].size(), 5u) << g2[200][1];  // e.g. -0.12
}

// The default precision keeps each column within its stated resolution (docs/outputs.md):
// each value differs from the exact one by at most half its last decimal; encoder angles are
// still whole counts and applied commands whole PWM steps.
TEST_F(Series, DefaultPrecisionKeepsTheResolution) {
  const auto dir = scratch("series_precision");
  compare(dir, "--series-format csv --series-precision exact", "exact");
  compare(dir, "--series-format csv", "res");
  constexpr double kTwoPi = 6.283185307179586;
  const double count = kTwoPi / 200000, pwm = 24.0 / 4095;
  std::size_t checked = 0;
  std::vector<std::string> files = series_files(dir / "exact");
  files.push_back("reference.csv");
  for (const std::string& name : files) {
    const auto x = rows(dir / "exact" / name), r = rows(dir / "res" / name);
    ASSERT_EQ(x.size(), r.size()) << name;
    ASSERT_EQ(x[0], r[0]) << "same header";
    const std::vector<std::string>& head = x[0];
    for (std::size_t k = 1; k < x.size(); ++k) {
      ASSERT_EQ(x[k].size(), r[k].size()) << name << " row " << k;
      for (std::size_t c = 0; c < head.size(); ++c) {
        const std::string& h = head[c];
        if (x[k][c].empty() || r[k][c].empty()) {
          EXPECT_EQ(x[k][c].empty(), r[k][c].empty()) << name << " " << h << " row " << k;
          continue;
        }
        const double a = std::stod(x[k][c]), b = std::stod(r[k][c]);
        double tol = 5e-10 + 1e-15 * std::fabs(a);  // angles (rad) and positions (m): 9 decimals
        if (h == "t[s]") tol = 1e-12;
        else if (h.rfind("q_meas", 0) == 0) tol = 5e-7;
        else if (h.rfind("q_hat_dot", 0) == 0) tol = 5e-7;
        else if (h.rfind("u_", 0) == 0) tol = 5e-5;
        else if (h.rfind("w_norm", 0) == 0 || h == "alpha[1]") tol = 5e-7 * std::fabs(a) + 1e-300;
        EXPECT_LE(std::fabs(a - b), tol) << name << " " << h << " row " << k << ": " << x[k][c] << " vs " << r[k][c];
        if (h.rfind("q_meas", 0) == 0) {
          EXPECT_EQ(std::llround(a / count), std::llround(b / count));
        }
        if (h.rfind("u_applied", 0) == 0) {
          EXPECT_EQ(std::llround(a / pwm), std::llround(b / pwm));
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 7u * 400u * 18u + 400u * 4u);
  // And the default files are smaller.
  EXPECT_LT(fs::file_size(dir / "res" / "series_eq29.csv"), fs::file_size(dir / "exact" / "series_eq29.csv"));
}

// Column c of rows (header skipped) as numbers; NaN for an empty field.
std::vector<double> column(const std::vector<std::vector<std::string>>& r, std::size_t c) {
  std::vector<double> v;
  for (std::size_t k = 1; k < r.size(); ++k) v.push_back(c < r[k].size() && !r[k][c].empty() ? std::stod(r[k][c]) : std::nan(""));
  return v;
}

std::size_t index_of(const std::vector<std::string>& head, const std::string& name) {
  return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
}

// One reference file per output: the q_d (and x_d, y_d) every controller followed, at its
// resolution: q_d_j = q_j - e_j of each controller's exact series within 5e-10 rad. The
// controllers' files carry no reference column; the manifest lists the file with its size.
TEST_F(Series, ReferenceIsWrittenOnceAndIsEveryControllersReference) {
  const auto dir = scratch("series_reference");
  compare(dir, "--series-format csv --series-precision exact", "exact");
  compare(dir, "", "res");
  std::size_t refs = 0;
  for (const auto& f : fs::directory_iterator(dir / "res")) refs += f.path().filename().string().rfind("reference", 0) == 0;
  EXPECT_EQ(refs, 1u);
  const auto ref = rows(dir / "res" / "reference.csv.gz");
  ASSERT_EQ(ref.size(), 401u);
  EXPECT_EQ(ref[0], (std::vector<std::string>{"t[s]", "q_d_1[rad]", "q_d_2[rad]", "x_d[m]", "y_d[m]"}));
  const std::vector<std::string> names = series_files(dir / "exact");
  ASSERT_EQ(names.size(), 7u);
  for (const std::string& name : names) {
    const auto x = rows(dir / "exact" / name);
    ASSERT_EQ(x.size(), ref.size()) << name;
    for (const std::string& h : x[0]) {
      EXPECT_EQ(h.find("q_d"), std::string::npos) << name << ": " << h;
      EXPECT_EQ(h.find("_d["), std::string::npos) << name << ": " << h;
    }
    for (std::size_t j = 0; j < 2; ++j) {
      const std::string n = std::to_string(j + 1);
      const std::vector<double> q = column(x, index_of(x[0], "q_" + n + "[rad]")), e = column(x, index_of(x[0], "e_" + n + "[rad]"));
      const std::vector<double> qd = column(ref, 1 + j);
      ASSERT_EQ(q.size(), qd.size());
      for (std::size_t k = 0; k < q.size(); ++k)
        ASSERT_LE(std::fabs((q[k] - e[k]) - qd[k]), 5e-10 + 1e-15) << name << " joint " << n << " row " << k + 1;
    }
    for (std::size_t k = 1; k < x.size(); ++k) ASSERT_NEAR(std::stod(x[k][0]), std::stod(ref[k][0]), 1e-12) << name << " t row " << k;
  }
  // The task reference is the one of the exact output, within 1e-9 m / 2.
  const auto ref_exact = rows(dir / "exact" / "reference.csv");
  for (std::size_t c : {3u, 4u}) {
    const std::vector<double> a = column(ref_exact, c), b = column(ref, c);
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_LE(std::fabs(a[k] - b[k]), 5e-10 + 1e-15) << ref[0][c] << " row " << k;
  }
  // Listed in the manifest: "<hash> <size> reference.csv.gz".
  const std::string manifest = slurp(dir / "res" / ".snarc-manifest");
  const std::string line = " " + std::to_string(fs::file_size(dir / "res" / "reference.csv.gz")) + " reference.csv.gz\n";
  EXPECT_NE(manifest.find(line), std::string::npos) << manifest;
}

// Runs that stop early (a divergence limit reached at different times) leave the rest of the
// reference to the runs that go on: it has as many rows as the longest run, and each
// controller's times are its first rows.
TEST_F(Series, ReferenceCoversTheLongestRun) {
  const auto dir = scratch("series_reference_stop");
  long kib = 0;
  const int code = run_measured(kNoPlot, "compare " + kPaper + kShort + " --set timing.divergence_velocity=0.6 -o out", dir, kib);
  ASSERT_EQ(code, 3) << slurp(dir / "stderr.txt");
  const auto ref = rows(dir / "out" / "reference.csv.gz");
  std::size_t longest = 0, shortest = ref.size();
  for (const std::string& name : series_files(dir / "out")) {
    const auto x = rows(dir / "out" / name);
    ASSERT_LE(x.size(), ref.size()) << name;
    for (std::size_t k = 1; k < x.size(); ++k) ASSERT_EQ(x[k][0], ref[k][0]) << name << " row " << k;
    longest = std::max(longest, x.size());
    shortest = std::min(shortest, x.size());
  }
  std::cout << "[ figures  ] rows (with header): shortest run " << shortest << ", longest " << longest
            << ", reference " << ref.size() << "\n";
  EXPECT_EQ(ref.size(), longest);
  // eq29 runs first: when it stops before the longest run, the reference's end came from a later one.
  EXPECT_LT(rows(dir / "out" / "series_eq29.csv.gz").size(), longest) << "the runs must stop at different times";
}

// Bad option values: exit 2, the option and the allowed values named, no folder made.
TEST_F(Series, BadOptionValuesExit2) {
  const auto dir = scratch("series_bad");
  for (const std::string opt : {"--series every=0", "--series every=x", "--series some", "--series every=-3",
                                 "--series-format zip", "--series-format CSV", "--series-precision 0",
                                 "--series-precision 18", "--series-precision high"}) {
    long kib = 0;
    const int code = run_measured(kNoPlot, "run " + kPaper + kShort + " --controller pd " + opt + " -o out", dir, kib);
    const std::string err = slurp(dir / "stderr.txt");
    EXPECT_EQ(code, 2) << opt << ": " << err;
    const std::string name = opt.substr(0, opt.find(' '));
    EXPECT_NE(err.find(name + ": found"), std::string::npos) << opt << ": " << err;
    EXPECT_NE(err.find("allowed"), std::string::npos) << opt << ": " << err;
    EXPECT_FALSE(fs::exists(dir / "out")) << opt;
  }
}

}  // namespace
