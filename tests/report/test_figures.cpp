// make_figures: PNG and SVG files when gnuplot is on PATH; a "skipped" result, not an
// exception, when it is not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "snarc/report/report.hpp"
#include "synthetic_run.hpp"

namespace fs = std::filesystem;

namespace {

std::string head_of(const fs::path& p, std::size_t n) {
  std::ifstream in(p, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

bool gnuplot_on_path() {
  const char* path = std::getenv("PATH");
  std::string rest = path == nullptr ? "" : path;
  for (std::size_t a = 0; a <= rest.size();) {
    const std::size_t b = std::min(rest.find(':', a), rest.size());
    if (b > a && fs::exists(fs::path(rest.substr(a, b - a)) / "gnuplot")) return true;
    a = b + 1;
  }
  return false;
}

// Restores PATH when the test ends.
struct PathGuard {
  std::string saved;
  bool had;
  PathGuard() : had(std::getenv("PATH") != nullptr) {
    if (had) saved = std::getenv("PATH");
  }
  ~PathGuard() {
    if (had) setenv("PATH", saved.c_str(), 1);
    else unsetenv("PATH");
  }
};

}  // namespace

// Every controller's figure and the overlay exist as real PNG and SVG files.
TEST(Figures, WritesPngAndSvg) {
  if (!gnuplot_on_path()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path d = snarc::test::fresh_dir("figures");
  // 20001 samples: more than the per-curve limit, so decimation is exercised.
  const std::vector<snarc::sim::RunResult> runs{snarc::test::synthetic_run("snarc eq29", 20001, 20.0, 1.0),
                                               snarc::test::synthetic_run("pd", 20001, 20.0, 2.5)};
  const snarc::report::FigureResult r = snarc::report::make_figures(d.string(), snarc::test::synthetic_scenario(), runs);
  ASSERT_TRUE(r.made) << r.message;
  EXPECT_EQ(r.files.size(), 6u);
  for (const char* name : {"fig_snarc_eq29", "fig_pd", "overlay"}) {
    const fs::path png = d / (std::string(name) + ".png"), svg = d / (std::string(name) + ".svg");
    ASSERT_TRUE(fs::exists(png)) << png;
    ASSERT_TRUE(fs::exists(svg)) << svg;
    EXPECT_GT(fs::file_size(png), 10000u);
    EXPECT_EQ(head_of(png, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_NE(head_of(svg, 400).find("<svg"), std::string::npos);
  }
  // Nothing but the figures is left in the folder (no scripts, logs, temporaries).
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  EXPECT_EQ(n, 6u);
  if (std::getenv("SNARC_KEEP_FIGURES") == nullptr) fs::remove_all(d);
}

// Joint-space figure for a run without task data, and a run without samples is skipped.
TEST(Figures, JointSpaceAndEmptyRun) {
  if (!gnuplot_on_path()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path d = snarc::test::fresh_dir("figures_joint");
  auto a = snarc::test::synthetic_run("joint", 2001, 4.0, 1.0);
  a.series.has_task = false;
  snarc::sim::RunResult empty;
  empty.controller = "empty";
  const auto r = snarc::report::make_figures(d.string(), snarc::test::synthetic_scenario(), {a, empty});
  EXPECT_TRUE(r.made) << r.message;
  EXPECT_NE(r.message.find("empty"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "fig_joint.png"));
  EXPECT_FALSE(fs::exists(d / "fig_empty.png"));
  EXPECT_TRUE(fs::exists(d / "overlay.svg"));
  if (std::getenv("SNARC_KEEP_FIGURES") == nullptr) fs::remove_all(d);
}

// No gnuplot on PATH: skipped with the documented message, no exception, no files.
TEST(Figures, SkippedWithoutGnuplot) {
  const fs::path d = snarc::test::fresh_dir("figures_none");
  const fs::path empty_bin = snarc::test::fresh_dir("figures_empty_path");
  PathGuard guard;
  setenv("PATH", empty_bin.c_str(), 1);
  snarc::report::FigureResult r;
  ASSERT_NO_THROW(r = snarc::report::make_figures(d.string(), snarc::test::synthetic_scenario(),
                                                  {snarc::test::synthetic_run("a", 10, 1.0, 1.0)}));
  EXPECT_FALSE(r.made);
  EXPECT_EQ(r.message, "figures skipped: gnuplot not found (install gnuplot-nox)");
  EXPECT_TRUE(r.files.empty());
  EXPECT_TRUE(fs::is_empty(d));
  fs::remove_all(d);
  fs::remove_all(empty_bin);
}

// Degenerate data (two samples, a signal that is NaN throughout, a constant path) never throws;
// whatever gnuplot makes of it is reported in the result.
TEST(Figures, DegenerateDataDoesNotThrow) {
  if (!gnuplot_on_path()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path d = snarc::test::fresh_dir("figures_degenerate");
  auto a = snarc::test::synthetic_run("two", 2, 1.0, 1.0);
  for (double& u : a.series.u_cmd) u = std::nan("");
  auto b = snarc::test::synthetic_run("still", 100, 1.0, 0.0);
  for (double& p : b.series.p) p = 0.5;
  for (double& p : b.series.p_d) p = 0.5;
  snarc::report::FigureResult r;
  ASSERT_NO_THROW(r = snarc::report::make_figures(d.string(), snarc::test::synthetic_scenario(), {a, b}));
  EXPECT_TRUE(r.made) << r.message;
  for (const std::string& f : r.files) EXPECT_GT(fs::file_size(f), 0u) << f;
  // No scripts, logs or temporaries are left behind, whatever happened.
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);
  fs::remove_all(d);
}
