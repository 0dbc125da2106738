// The controller under any input: NaN, +-Inf, huge values, encoder jumps, bad Ts, time going
// backwards. The output stays finite and within the certified bound, step() names the
// problem, and W_hat, alpha_hat, q_hat and the integral stay finite and inside their sets.
// Seeded; the case count comes from the command line (--cases=N) so CI runs 10^6 per variant.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core_fixture.hpp"
#include "test_config.hpp"

using snarc::core::Controller;
using snarc::core::SaturationKind;
using snarc::core::Status;
using snarc::core::Vec;
using snarc::test::uniform;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A value that is usually a plausible signal and sometimes garbage.
double nasty(std::mt19937_64& g, double typical) {
  switch (g() % 16) {
    case 0: return kNan;
    case 1: return kInf;
    case 2: return -kInf;
    case 3: return (g() & 1 ? 1 : -1) * std::pow(10.0, uniform(g, 3, 300));
    case 4: return (g() & 1 ? 1 : -1) * std::numeric_limits<double>::denorm_min();
    default: return uniform(g, -typical, typical);
  }
}

struct Variant {
  const char* name;
  SaturationKind kind;
};
}  // namespace

class BadInput : public ::testing::TestWithParam<Variant> {};

TEST_P(BadInput, OutputFiniteBoundedAndStatesInsideTheirSets) {
  auto p = snarc::test::certified_params();
  const Variant v = GetParam();
  p.error_sat = decltype(p)::filled_sat(0.3, 0.1, v.kind);
  p.control_sat = decltype(p)::filled_sat(10, 6, v.kind);
  p.allow_uncertified = v.kind == SaturationKind::Identity;
  Controller<double, 2, 16> c;
  ASSERT_EQ(c.configure(p), Status::Ok);
  // Uncertified (identity): the bound is the actuator limit, enforced by the safety clamp.
  const auto cert = c.certificate();
  Vec<double, 2> bound = p.output_limit;
  if (cert.bounded) bound = cert.bound;

  std::mt19937_64 g(snarc::test::config().seed + static_cast<std::uint64_t>(v.kind));
  const std::uint64_t n = snarc::test::cases(1000000);  // 10^6 per variant by default
  c.reset({0.1, -0.1});
  double t = 0;
  std::uint64_t good = 0, bad = 0;
  Vec<double, 2> u{}, q{0.1, -0.1};
  for (std::uint64_t k = 0; k < n; ++k) {
    // Mostly a smooth motion with occasional garbage in any input.
    const bool clean = g() % 4 != 0;
    t += clean ? 1e-3 : nasty(g, 0.01);
    const double ts = clean ? 1e-3 : nasty(g, 0.01);
    q[0] += uniform(g, -1e-3, 1e-3);
    q[1] += uniform(g, -1e-3, 1e-3);
    Vec<double, 2> qm = q;
    if (!clean && g() % 3 == 0) qm[g() % 2] = nasty(g, 5.0);  // glitch, jump or garbage
    if (!clean && g() % 5 == 0) qm[g() % 2] += uniform(g, -6, 6);
    const Vec<double, 2> qd{clean ? 0.5 * std::sin(t) : nasty(g, 1), 0.2},
        qdv{clean ? 0.5 * std::cos(t) : nasty(g, 1), 0}, qdd{clean ? 0.0 : nasty(g, 1), 0};
    const Status s = c.step(t, ts, qm, qd, qdv, qdd, u);
    (s == Status::Ok ? good : bad)++;
    if (!std::isfinite(t)) t = c.state().t_last;  // keep a usable clock after a garbage time
    for (int i = 0; i < 2; ++i) {
      ASSERT_TRUE(std::isfinite(u[i])) << k;
      ASSERT_LE(std::abs(u[i]), bound[i]) << k;
    }
    const auto& st = c.state();
    ASSERT_TRUE(p.weight_set.contains(st.W, p.network.count)) << k;
    ASSERT_GE(st.alpha, 0.0);
    ASSERT_LE(st.alpha, p.alpha_bar);
    for (int i = 0; i < 2; ++i) {
      ASSERT_TRUE(std::isfinite(st.observer.q_hat[i])) << k;
      ASSERT_TRUE(std::isfinite(st.observer.integral[i])) << k;
    }
    // Re-centre the simulated motion on the observer now and then, as a real arm would be.
    if (k % 1000 == 0) q = st.observer.q_hat;
  }
  EXPECT_GT(good, n / 2);  // most samples were used ...
  EXPECT_GT(bad, n / 20);  // ... and many were rejected
  if (cert.bounded) {
    EXPECT_EQ(c.state().clamp_count, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, BadInput,
                         ::testing::Values(Variant{"eq29", SaturationKind::LinearTanh},
                                           Variant{"tanh", SaturationKind::Tanh},
                                           Variant{"unsaturated", SaturationKind::Identity}),
                         [](const auto& pinfo) { return std::string(pinfo.param.name); });

TEST(BadInput, OneBadSampleOfEachKindNamesItsProblem) {
  Controller<double, 2, 16> c;
  ASSERT_EQ(c.configure(snarc::test::certified_params()), Status::Ok);
  c.reset({0, 0});
  Vec<double, 2> u{};
  ASSERT_EQ(c.step(1.0, 1e-3, {0, 0}, {0, 0}, {0, 0}, {0, 0}, u), Status::Ok);
  EXPECT_EQ(c.step(1.001, -1e-3, {0, 0}, {0, 0}, {0, 0}, {0, 0}, u), Status::InvalidSamplePeriod);
  EXPECT_EQ(c.step(1.001, 1.0, {0, 0}, {0, 0}, {0, 0}, {0, 0}, u), Status::InvalidSamplePeriod);  // > max
  EXPECT_EQ(c.step(1.001, kInf, {0, 0}, {0, 0}, {0, 0}, {0, 0}, u), Status::InvalidSamplePeriod);
  EXPECT_EQ(c.step(kNan, 1e-3, {0, 0}, {0, 0}, {0, 0}, {0, 0}, u), Status::NonFiniteInput);
  EXPECT_EQ(c.step(0.5, 1e-3, {0, 0}, {0, 0}, {0, 0}, {0, 0}, u), Status::TimeWentBackwards);
  EXPECT_EQ(c.step(1.001, 1e-3, {0, 0}, {0, 0}, {0, 0}, {0, -kInf}, u), Status::NonFiniteInput);
  EXPECT_EQ(c.step(1.001, 1e-3, {0, 0}, {0, 0}, {2e4, 0}, {0, 0}, u), Status::InputOutOfRange);
  EXPECT_EQ(c.step(1.001, 1e-3, {0, 0.6}, {0, 0}, {0, 0}, {0, 0}, u), Status::MeasurementJump);
  EXPECT_EQ(c.step(1.001, 1e-3, {0, 0}, {0, 0}, {0, 0}, {0, 0}, u), Status::Ok);
  EXPECT_EQ(c.state().rejected, 8u);
}
