// The construction cache (snarc/sim/network_cache.hpp): a hit gives bit for bit the design a
// fresh build computes, any change of the key (trajectory, network spec, sup mode) misses, and
// runs give the same results cold and warm. Also the simulator's vector-step option.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "paper_like.hpp"
#include "snarc/sim/network_cache.hpp"
#include "snarc/sim/simulator.hpp"
#include "snarc/sim/snarc_builder.hpp"

namespace {

using snarc::sim::clear_network_cache;
using snarc::sim::network_cache_stats;
using Params = snarc::core::ControllerParams<double, 2, 32>;

// Builds controller 0 of s through the cache; the design's bytes and sups go to p.
std::string build(const snarc::sim::Scenario& s, Params& p) {
  std::string err;
  const snarc::sim::ReferenceFn<2> ref(s.trajectory, s.plant.arm, err);
  if (!err.empty()) return err;
  return snarc::sim::build_snarc_params<2, 32>(s.controllers[0].snarc, ref, {24.0, 24.0}, p);
}

bool same_design(const Params& a, const Params& b) {
  return std::memcmp(&a.network, &b.network, sizeof(a.network)) == 0 &&
         std::memcmp(&a.sigma_sup, &b.sigma_sup, sizeof(double)) == 0 &&
         std::memcmp(&a.sigma_sup1, &b.sigma_sup1, sizeof(double)) == 0;
}

TEST(NetworkCache, HitEqualsFreshDesignBitForBit) {
  clear_network_cache();
  const auto s = snarc::test::paper_like(2.0);
  auto cold = std::make_unique<Params>(), warm = std::make_unique<Params>(), fresh = std::make_unique<Params>();
  ASSERT_EQ(build(s, *cold), "");
  ASSERT_EQ(build(s, *warm), "");
  EXPECT_EQ(network_cache_stats().misses, 1u);
  EXPECT_EQ(network_cache_stats().hits, 1u);
  EXPECT_TRUE(same_design(*cold, *warm));
  // The uncached design function, called directly, agrees too.
  std::string err;
  const snarc::sim::ReferenceFn<2> ref(s.trajectory, s.plant.arm, err);
  const auto& spec = s.controllers[0].snarc;
  ASSERT_EQ((snarc::sim::detail::design_network<2, 32>(spec.network, spec.sigma_sup, spec.sigma_sup_value, ref, *fresh)), "");
  EXPECT_TRUE(same_design(*cold, *fresh));
  EXPECT_GT(cold->sigma_sup1, 0.0);
}

TEST(NetworkCache, AnyChangeOfTheKeyMisses) {
  clear_network_cache();
  const auto base = snarc::test::paper_like(2.0);
  auto p0 = std::make_unique<Params>(), p = std::make_unique<Params>();
  ASSERT_EQ(build(base, *p0), "");
  auto s = base;
  s.trajectory.infinity.omega = 1.1;  // another reference
  ASSERT_EQ(build(s, *p), "");
  EXPECT_FALSE(same_design(*p0, *p));
  s = base;
  s.plant.arm.l2 = 0.46;  // the inverse kinematics changes with the arm
  ASSERT_EQ(build(s, *p), "");
  EXPECT_FALSE(same_design(*p0, *p));
  s = base;
  s.controllers[0].snarc.network.width = 0.6;
  ASSERT_EQ(build(s, *p), "");
  EXPECT_NE(p->sigma_sup1, p0->sigma_sup1);
  s = base;
  s.controllers[0].snarc.sigma_sup = snarc::sim::SigmaSupMode::Global;
  ASSERT_EQ(build(s, *p), "");
  EXPECT_EQ(p->sigma_sup1, 0.0);
  EXPECT_EQ(network_cache_stats().misses, 5u);
  EXPECT_EQ(network_cache_stats().hits, 0u);
  // Gains are not part of the design: a hit, and the gains are the new ones.
  s = base;
  s.controllers[0].snarc.kd = {31, 32};
  ASSERT_EQ(build(s, *p), "");
  EXPECT_EQ(network_cache_stats().hits, 1u);
  EXPECT_EQ(p->kd[0], 31.0);
  EXPECT_EQ(p->kd[1], 32.0);
  EXPECT_TRUE(same_design(*p0, *p));
}

TEST(NetworkCache, RunsAgreeColdAndWarm) {
  auto s = snarc::test::paper_like(1.0);
  s.final_window = 0.5;
  clear_network_cache();
  const auto cold = snarc::sim::simulate(s, 0);
  const auto warm = snarc::sim::simulate(s, 0);
  EXPECT_GE(network_cache_stats().hits, 1u);
  ASSERT_TRUE(cold.completed);
  EXPECT_EQ(cold.series.u_cmd, warm.series.u_cmd);
  EXPECT_EQ(cold.series.q, warm.series.q);
  EXPECT_EQ(cold.task_rms_mm, warm.task_rms_mm);
}

// The vector step runs the same closed loop: the task error agrees to a small fraction (the
// encoder and PWM quantisation turn rounding differences into different counts now and then).
TEST(VectorStepOption, ClosedLoopAgreesWithTheScalarStep) {
  auto s = snarc::test::paper_like(2.0);
  s.final_window = 1.0;
  snarc::sim::RunOptions vec;
  vec.vector_step = true;
  const auto a = snarc::sim::simulate(s, 0);
  const auto b = snarc::sim::simulate(s, 0, vec);
  ASSERT_TRUE(a.completed);
  ASSERT_TRUE(b.completed);
  EXPECT_EQ(a.certified, b.certified);
  EXPECT_NEAR(b.task_rms_mm, a.task_rms_mm, 1e-3 * a.task_rms_mm);
  double du = 0;
  for (std::size_t k = 0; k < a.series.u_cmd.size(); ++k) du = std::fmax(du, std::fabs(a.series.u_cmd[k] - b.series.u_cmd[k]));
  EXPECT_LT(du, 0.05);  // V, of a 24 V range
  std::printf("vector vs scalar step, 2 s paper-like run: task rms %.9g vs %.9g mm, max |du| %.3g V\n", b.task_rms_mm,
              a.task_rms_mm, du);
}

}  // namespace
