// The shipped paper scenario, loaded from scenarios/paper_scara.yaml as a user would: the
// learning visibly works (final error of eq29 at least 5x smaller than with the network
// switched off), the command never exceeds u_max and the certificate holds (no clamp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "snarc/io/scenario_io.hpp"
#include "snarc/sim/simulator.hpp"

namespace {
std::size_t index_of(const snarc::sim::Scenario& s, const std::string& name) {
  for (std::size_t i = 0; i < s.controllers.size(); ++i)
    if (s.controllers[i].name == name) return i;
  ADD_FAILURE() << "no controller " << name;
  return 0;
}
}  // namespace

TEST(PaperScenario, LearningReducesTheFinalErrorFiveFoldWithinTheCertifiedBound) {
  const char* src = std::getenv("SNARC_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const auto s = snarc::io::load_scenario(std::string(src) + "/scenarios/paper_scara.yaml");
  snarc::sim::RunOptions o;
  o.record_series = false;
  const auto on = snarc::sim::simulate(s, index_of(s, "eq29"), o);
  const auto off = snarc::sim::simulate(s, index_of(s, "eq29_no_network"), o);
  ASSERT_TRUE(on.completed) << on.error;
  EXPECT_TRUE(on.certified);
  EXPECT_EQ(on.clamp_count, 0u);
  for (std::size_t j = 0; j < 2; ++j) {
    EXPECT_LE(5.0 * on.joints[j].e_f, off.joints[j].e_f) << "joint " << j;
    EXPECT_LE(on.joints[j].u_peak_cmd, 24.0) << "joint " << j;
    EXPECT_LE(on.certified_bound[j], 24.0) << "joint " << j;
  }
}

// Long run (shortened for CI; the hour is `snarc run --controller eq29 --set timing.duration=3600`,
// see docs/reliability.md): the estimates stay in their sets, the errors stay bounded, nothing
// becomes non-finite.
TEST(PaperScenario, LongRunStaysBoundedAndInsideTheSets) {
  const char* src = std::getenv("SNARC_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const double duration = std::getenv("SNARC_LONG_RUN_SECONDS") ? std::atof(std::getenv("SNARC_LONG_RUN_SECONDS")) : 600.0;
  const auto s = snarc::io::load_scenario(std::string(src) + "/scenarios/paper_scara.yaml",
                                          {"timing.duration=" + std::to_string(duration)});
  snarc::sim::RunOptions o;
  o.record_series = false;
  const std::size_t k = index_of(s, "eq29");
  const auto r = snarc::sim::simulate(s, k, o);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_TRUE(r.estimates_finite);
  EXPECT_EQ(r.clamp_count, 0u);
  EXPECT_EQ(r.rejected_samples, 0u);
  const auto& spec = s.controllers[k].snarc;
  std::printf("long run %.0f s: e_f %.4g %.4g rad, e_M %.4g %.4g rad, max ||W_i|| %.4g %.4g, max alpha %.4g, "
              "u_peak %.4g %.4g V\n", duration, r.joints[0].e_f, r.joints[1].e_f, r.joints[0].e_M, r.joints[1].e_M,
              r.w_norm_max[0], r.w_norm_max[1], r.alpha_max, r.joints[0].u_peak_cmd, r.joints[1].u_peak_cmd);
  EXPECT_LE(r.alpha_max, spec.alpha_bar);
  for (std::size_t j = 0; j < 2; ++j) {
    // Box set: every |W_ik| <= w_bar_i, so ||W_i|| <= w_bar_i sqrt(l).
    EXPECT_LE(r.w_norm_max[j], spec.w_bar[j] * std::sqrt(static_cast<double>(spec.network.count)) * (1 + 1e-12));
    EXPECT_LT(r.joints[j].e_f, 0.05) << "joint " << j;  // rad, the final error stays small
    EXPECT_LE(r.joints[j].u_peak_cmd, 24.0);
  }
}
