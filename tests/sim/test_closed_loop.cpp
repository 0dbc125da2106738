// The simulator closed loop: the paper's controller converges on the SCARA and learns, runs
// are deterministic, divergence is detected with when and where, bad set-ups are refused.
#include "snarc/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "paper_like.hpp"

using snarc::sim::ControllerType;
using snarc::sim::RunOptions;
using snarc::sim::simulate;

TEST(ClosedLoop, PaperControllerConvergesAndTheNetworkLearns) {
  auto s = snarc::test::paper_like(40.0);
  auto off = snarc::test::eq29_controller();
  off.name = "no_network";
  off.snarc.Gamma_W = {0, 0};
  s.controllers.push_back(off);
  RunOptions o;
  o.record_series = false;
  const auto on = simulate(s, 0, o);
  const auto no = simulate(s, 1, o);
  ASSERT_TRUE(on.completed) << on.error;
  EXPECT_TRUE(on.certified);
  EXPECT_EQ(on.clamp_count, 0u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(on.joints[i].e_f, 0.05) << i;                     // rad, from 0.2 rad away at t = 0
    EXPECT_LT(on.joints[i].e_f, on.joints[i].e_M / 4) << i;     // it converged
    EXPECT_LT(5 * on.joints[i].e_f, no.joints[i].e_f) << i;     // learning: >= 5x smaller
    EXPECT_LE(on.joints[i].u_peak_cmd, 24.0) << i;             // certificate holds
  }
}

TEST(ClosedLoop, TwoRunsAreBitIdentical) {
  auto s = snarc::test::paper_like(3.0);
  s.final_window = 1.0;
  s.plant.joints[0].encoder.noise_std = 1e-4;  // noise and a random disturbance, seeded
  s.plant.joints[1].disturbance.rand_std = 0.3;
  const auto a = simulate(s, 0);
  const auto b = simulate(s, 0);
  ASSERT_EQ(a.series.t.size(), b.series.t.size());
  EXPECT_EQ(a.series.q, b.series.q);
  EXPECT_EQ(a.series.u_cmd, b.series.u_cmd);
  EXPECT_EQ(a.series.q_hat, b.series.q_hat);
  EXPECT_EQ(a.series.w_norm, b.series.w_norm);
  // A different seed changes the noise.
  s.seed = 2;
  const auto c = simulate(s, 0);
  EXPECT_NE(a.series.q_meas, c.series.q_meas);
}

TEST(ClosedLoop, ControllerSeesOnlyQuantizedPositions) {
  auto s = snarc::test::paper_like(1.0);
  s.final_window = 0.5;
  s.plant.joints[0].encoder.counts_per_rev = 1000;  // coarse: 6.3 mrad per count
  const auto r = simulate(s, 0);
  const double step = 2 * M_PI / 1000;
  for (std::size_t k = 0; k < r.series.t.size(); k += 97) {
    const double counts = r.series.q_meas[2 * k] / step;
    EXPECT_NEAR(counts, std::round(counts), 1e-6);
    EXPECT_LE(std::fabs(r.series.q_meas[2 * k] - r.series.q[2 * k]), step);
  }
}

TEST(ClosedLoop, DivergenceStopsTheRunWithWhenAndWhere) {
  auto s = snarc::test::paper_like(5.0);
  s.final_window = 1.0;
  snarc::sim::ControllerSpec pd;
  pd.name = "positive_feedback";
  pd.type = ControllerType::Pd;
  pd.pd.Kp = {-400, 0};  // destabilising on purpose
  pd.pd.Kd = {0, 0};
  s.controllers = {pd};
  s.divergence_velocity = 1.0;
  const auto r = simulate(s, 0);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.error.find("diverged at t = "), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("joint 1 q = "), std::string::npos) << r.error;  // joints count from 1
  EXPECT_LT(r.t_end, 5.0);
  EXPECT_EQ(r.series.t.size(), static_cast<std::size_t>(std::llround(r.t_end / s.sample_period)));
}

TEST(ClosedLoop, BadSetupsAreRefusedWithAMessage) {
  auto s = snarc::test::paper_like(2.0);
  s.final_window = 1.0;
  s.controllers[0].snarc.w_bar = {9.0, 5.2};
  const std::string msg = snarc::sim::check_scenario(s);
  EXPECT_NE(msg.find("controllers[0] (eq29): certified bound"), std::string::npos) << msg;
  EXPECT_NE(msg.find("on joint 1 "), std::string::npos) << msg;  // joints count from 1
  EXPECT_THROW(simulate(s, 0), std::invalid_argument);
  s.controllers[0].snarc.allow_uncertified = true;
  EXPECT_EQ(snarc::sim::check_scenario(s), "");

  auto t = snarc::test::paper_like(2.0);
  t.final_window = 1.0;
  t.plant.h_int = 3e-4;  // does not divide 1 ms
  EXPECT_NE(snarc::sim::check_scenario(t).find("does not divide"), std::string::npos);
  t = snarc::test::paper_like(2.0);
  t.final_window = 1.0;
  t.trajectory.infinity.cx = 0.9;  // leaves the reach of the arm
  EXPECT_NE(snarc::sim::check_scenario(t).find("workspace"), std::string::npos);
}

TEST(ClosedLoop, BaselinesRunOnTheSamePlant) {
  auto s = snarc::test::paper_like(8.0);
  snarc::sim::ControllerSpec pd, ct;
  pd.name = "pd";
  pd.type = ControllerType::Pd;
  pd.pd.Kp = {400, 400};
  pd.pd.Kd = {10, 10};
  ct.name = "ct";
  ct.type = ControllerType::ComputedTorque;
  ct.ct.Kp = {400, 400};
  ct.ct.Kd = {40, 40};
  s.controllers = {pd, ct};
  RunOptions o;
  o.record_series = false;
  const auto rp = simulate(s, 0, o), rc = simulate(s, 1, o);
  ASSERT_TRUE(rp.completed && rc.completed);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(rc.joints[i].e_f, 2e-3) << i;  // the ideal upper bound tracks almost exactly
    EXPECT_LT(rp.joints[i].e_f, 0.1) << i;
    EXPECT_LT(rc.joints[i].e_f, rp.joints[i].e_f) << i;
  }
}
