// terms.png / .svg (src/report/figure_terms.cpp): drawn for the controllers that have the
// terms of (10), with their values in the datablock; no figure when no controller has them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "figure_terms.hpp"
#include "snarc/report/report.hpp"
#include "synthetic_run.hpp"

namespace fs = std::filesystem;

namespace {

snarc::sim::RunResult with_terms(const std::string& name, double robust) {
  auto r = snarc::test::synthetic_run(name, 201, 1.0, 1.0);
  for (auto& j : r.joints) {
    j.rms_u_feedback = 0.5;
    j.rms_u_network = 6.25;
    j.rms_u_robust = robust;
  }
  return r;
}

TEST(FigureTerms, OnlyControllersWithTheTermsWithTheirValues) {
  const auto a = with_terms("snarc_a", 3.5e-6), b = snarc::test::synthetic_run("pd_like", 201, 1.0, 1.0);
  const std::vector<snarc::sim::RunResult> runs{a, b};
  const auto sel = snarc::report::detail::runs_with_terms(runs);
  ASSERT_EQ(sel.size(), 1u);
  EXPECT_EQ(sel[0]->controller, "snarc_a");
  const auto f = snarc::report::detail::terms_figure(snarc::test::synthetic_scenario(), sel);
  EXPECT_NE(f.data.find("\"snarc_a\" 0.5 6.25 3.5e-06"), std::string::npos) << f.data;
  EXPECT_EQ(f.data.find("pd_like"), std::string::npos);
  // The log axis reaches below the smallest term, so a dead term still shows as a bar.
  EXPECT_NE(f.body.find("set logscale y"), std::string::npos);
  const auto at = f.body.find("set yrange [");
  ASSERT_NE(at, std::string::npos) << f.body;
  const double ylo = std::stod(f.body.substr(at + 12));
  EXPECT_LT(ylo, 3.5e-6);
  EXPECT_NEAR(ylo, std::pow(10.0, -6.5), 1e-12);  // half a decade below the decade of 3.5e-6
}

TEST(FigureTerms, WrittenByMakeFiguresOnlyWhenAControllerHasTheTerms) {
  const fs::path d = snarc::test::fresh_dir("figure_terms");
  const auto r = snarc::report::make_figures(d.string(), snarc::test::synthetic_scenario(), {with_terms("a", 0.2)});
  if (!r.made && r.message.find("gnuplot not found") != std::string::npos) GTEST_SKIP() << r.message;
  EXPECT_TRUE(fs::exists(d / "terms.svg")) << r.message;
  EXPECT_TRUE(fs::exists(d / "terms.png"));
  const fs::path e = snarc::test::fresh_dir("figure_no_terms");
  snarc::report::make_figures(e.string(), snarc::test::synthetic_scenario(), {snarc::test::synthetic_run("b", 201, 1.0, 1.0)});
  EXPECT_FALSE(fs::exists(e / "terms.svg"));
  fs::remove_all(d);
  fs::remove_all(e);
}

}  // namespace
