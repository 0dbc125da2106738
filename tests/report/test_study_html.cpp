// report.html of the study outputs (montecarlo, sweep, tune) on hand-built results: every
// number in the page equals the value its output's JSON holds at its data-path, the number of
// such cells is what the layout promises, values are scaled as labelled (mrad), names are
// escaped, and the page loads nothing from outside.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "html_cells.hpp"
#include "snarc/report/montecarlo_report.hpp"
#include "snarc/report/sweep_report.hpp"
#include "snarc/report/tune_report.hpp"
#include "synthetic_run.hpp"

namespace {

using snarc::sim::JointStats;
using snarc::sim::Stat;

const std::string kAwkward = "eq29 <b>&\"x\"";
const std::string kAwkwardEscaped = "eq29 &lt;b&gt;&amp;&quot;x&quot;";

// A statistic with distinct values (scaled by k); mean NaN when nan is set (JSON null).
Stat make_stat(double k, bool nan = false) {
  return {nan ? std::nan("") : 0.0211701 * k, 0.001 * k, 0.021 * k, 0.0305 * k, 0.0411 * k};
}
JointStats joint(double k) { return {make_stat(k), make_stat(10 * k), make_stat(2 * k), make_stat(0.5 * k), make_stat(20 * k)}; }

// The page needs nothing outside itself and shows names escaped.
void expect_self_contained_and_escaped(const std::string& page) {
  EXPECT_EQ(page.find("<b>&"), std::string::npos);
  EXPECT_NE(page.find(kAwkwardEscaped), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("</html>\n"), std::string::npos);
}

TEST(StudyHtml, MonteCarloNumbersEqualMontecarloJson) {
  snarc::sim::Scenario s = snarc::test::synthetic_scenario();
  s.uncertainty.mass = 0.2;
  snarc::sim::MonteCarloResult r;
  r.runs = 3;
  r.types = {"snarc", "pd"};
  for (std::size_t c = 0; c < 2; ++c) {
    snarc::sim::ControllerStats cs;
    cs.name = c == 0 ? kAwkward : "pd";
    cs.runs = 3;
    cs.runs_at_limit = 1;
    cs.diverged = c;
    cs.verdict_failed = 2 * c;
    cs.joints = {joint(1.0 + static_cast<double>(c)), joint(3.0)};
    r.controllers.push_back(cs);
  }
  r.controllers[1].joints[1].e_f = make_stat(1.0, true);
  const std::string page = snarc::report::montecarlo_html(s, r, 9);
  const std::size_t checked = snarc::test::expect_cells_equal_json(page, snarc::report::montecarlo_json(s, r, 9));
  // 2 controllers x 2 joints x 5 indices x 5 statistics, 6 counters x 2, study: runs, seed,
  // final window, 6 ranges, reseed.
  EXPECT_EQ(checked, 100u + 12u + 10u);
  // Errors in mrad, the exact value in rad beside it; a missing statistic as n/a.
  EXPECT_NE(page.find("data-path=\"controllers.0.joints.0.rms_e.mean\" data-raw=\"0.0211701\">21.17</td>"),
            std::string::npos);
  EXPECT_NE(page.find("data-path=\"controllers.1.joints.1.e_f.mean\" data-raw=\"null\">n/a</td>"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"#def-p95\">p95</a>"), std::string::npos);
  EXPECT_NE(page.find("<dt id=\"def-p95\">"), std::string::npos) << "a heading links to a definition that is there";
  expect_self_contained_and_escaped(page);
}

TEST(StudyHtml, SweepNumbersEqualSweepJsonAndHeatMapsAreInline) {
  const snarc::sim::Scenario s = snarc::test::synthetic_scenario();
  snarc::sim::SweepResult r;
  r.axes.push_back({"trajectory.omega", "[0.5,1]", {0.5, 1.0}, {}, {}});
  r.axes.push_back({"cell_name", "study", {0.0, 1.0}, {"low <u>", "high"}, {{}, {}}});
  r.draws = 3;
  r.seed = 5;
  r.types = {"snarc"};
  for (std::size_t k = 0; k < 4; ++k) {
    snarc::sim::SweepRow row;
    row.cell = k;
    row.index = {k / 2, k % 2};
    row.stats.name = kAwkward;
    row.stats.runs = 3;
    row.stats.diverged = k == 3 ? 1 : 0;
    row.stats.joints = {joint(1.0 + static_cast<double>(k)), joint(2.0)};
    row.note = k == 2 ? "cannot build <x>" : "";
    r.rows.push_back(row);
  }
  const std::string svg = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><text>a</text></svg>";
  const std::string page = snarc::report::sweep_html(s, r, {{"heatmap_eq29_e_f_j1.svg", svg}});
  const std::size_t checked = snarc::test::expect_cells_equal_json(page, snarc::report::sweep_json(s, r));
  // Axes 4 values, cells/draws/seed; per row: 5 index tables x (2 axis cells + 2 joints x
  // mean/p95/worst) and the runs table (2 axis cells + 6 counters).
  EXPECT_EQ(checked, 4u + 3u + 4u * (5u * (2u + 6u) + 8u));
  EXPECT_NE(page.find("low &lt;u&gt;"), std::string::npos);
  EXPECT_NE(page.find("cannot build &lt;x&gt;"), std::string::npos);
  EXPECT_NE(page.find("<img alt=\"heatmap_eq29_e_f_j1.svg\" src=\"data:image/svg+xml,"), std::string::npos);
  expect_self_contained_and_escaped(page);
  // Without draws: means only, and no figure means a note instead.
  r.draws = 0;
  const std::string nominal = snarc::report::sweep_html(s, r, {});
  EXPECT_EQ(nominal.find(".p95\""), std::string::npos);
  EXPECT_NE(nominal.find("No heat map"), std::string::npos);
  EXPECT_EQ(snarc::test::expect_cells_equal_json(nominal, snarc::report::sweep_json(s, r)),
            4u + 3u + 4u * (5u * (2u + 2u) + 8u));
}

// Two evaluations (the second best), a fixed and a free variable, one draw diverged.
snarc::tune::TuneResult tune_result() {
  snarc::tune::TuneResult r;
  r.controller = kAwkward;
  r.tuned = snarc::test::synthetic_scenario();
  snarc::tune::Variable k1;
  k1.name = "K1[0]";
  k1.lo = 0.1;
  k1.hi = 2.0;
  k1.scale = snarc::tune::Scale::Log;
  snarc::tune::Variable kd;
  kd.name = "kd";
  kd.fixed = true;
  kd.value = 18;
  r.space = {k1, kd};
  snarc::tune::Evaluation e0, e1;
  e0.values = {0.32, 18};
  e0.objective = 1.0;
  e1.values = {0.55, 18};
  e1.objective = 0.4;
  e1.M = {10, 5};
  e1.w_bar = {3, 2};
  e1.alpha_bar = 1.25;
  e1.sigma_sup = 2.5;
  e1.bound = {22.5, 20};
  r.history = {e0, e1};
  r.best = 1;
  r.simulated = 2;
  r.rejected = 2;
  r.reject_reasons = {{"sampled-time rule", 1}, {"Ts*kd > 0.5", 1}};
  r.stop_reason = "evals";
  r.wall_s = 1.5;
  r.cpu_s = 2.75;
  r.best_objective_at = {1.0, 0.4};
  r.elapsed_at = {0.5, 1.5};
  r.start_nominal = snarc::test::synthetic_run("start", 10, 1.0, 1.0);
  r.tuned_nominal = snarc::test::synthetic_run("tuned", 10, 1.0, 0.5);
  r.tuned_nominal.joints[0].e_f = 0.0025;
  snarc::tune::DrawStats d;
  d.joints = {joint(1.0), joint(2.0)};
  d.task_rms_mm = make_stat(100.0);
  d.runs = 4;
  d.diverged = 1;
  r.start_search = r.start_holdout = d;
  d.joints = {joint(0.5), joint(0.25)};
  d.diverged = 0;
  r.tuned_search = r.tuned_holdout = d;
  return r;
}

TEST(StudyHtml, TuneNumbersEqualTuneJsonInTableILayout) {
  const snarc::tune::TuneResult r = tune_result();
  const snarc::tune::TuneOptions o;
  const std::string svg = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><text>c</text></svg>";
  const std::string page = snarc::report::tune_html(r, o, {{"convergence.svg", svg}});
  const std::size_t checked = snarc::test::expect_cells_equal_json(page, snarc::report::tune_json(r, o, "fp", 1));
  // Search 12 (one reason has a '.', so no path); Table I: nominal and search 2 cases x (4
  // indices x 2 joints + task + completion), held-out 3 cases x 10; certificate 2 x 4, budget
  // 2 x 3 + 2; variables 4 (free) + 2 (fixed).
  EXPECT_EQ(checked, 12u + 20u + 20u + 30u + 16u + 6u);
  EXPECT_NE(page.find("data-path=\"tuned_nominal.e_f.0\" data-raw=\"0.0025\">2.500</td>"), std::string::npos);
  EXPECT_NE(page.find("data-path=\"tuned_holdout.joints.1.e_f.worst\""), std::string::npos);
  EXPECT_NE(page.find("data-path=\"start_nominal.certified_bound.1\" data-raw=\"null\">inf / 24.00</td>"),
            std::string::npos) << "an unbounded certificate against the limit";
  EXPECT_NE(page.find("Ts*kd &gt; 0.5"), std::string::npos);
  EXPECT_NE(page.find("<img alt=\"convergence.svg\" src=\"data:image/svg+xml,"), std::string::npos);
  expect_self_contained_and_escaped(page);
  // No held-out draws: no held-out table.
  snarc::tune::TuneResult none = r;
  none.tuned_holdout.runs = 0;
  EXPECT_EQ(snarc::report::tune_html(none, o, {}).find("Held-out draws"), std::string::npos);
}

}  // namespace
