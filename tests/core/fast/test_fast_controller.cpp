// The fast controller against the exact Controller<double> (same parameters, same inputs):
// bounded output error on a closed loop and on random input sequences, the same status on bad
// inputs, and the certificate |u_i| <= bound_i for random inputs of any size.
#include "snarc/core/fast/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "fast/fast_fixture.hpp"
#include "test_config.hpp"

namespace core = snarc::core;
using core::Status;
using core::Vec;
using snarc::test::uniform;

namespace {

/// Documented bound on |u_fast - u_exact_double| (V) in the two cross-checks below.
constexpr double kOutputTolerance = 2e-4;

Vec<float, 2> fv(const Vec<double, 2>& v) { return {static_cast<float>(v[0]), static_cast<float>(v[1])}; }
Vec<double, 2> dv(const Vec<float, 2>& v) { return {v[0], v[1]}; }

// Toy plant per joint (as tests/core/test_controller.cpp): m q'' + b q' + c sin q = k u.
struct Toy {
  Vec<double, 2> q{0.1, 0.6}, v{0, 0};
  void advance(const Vec<double, 2>& u, double ts) {
    const int sub = 10;
    const double h = ts / sub;
    for (int s = 0; s < sub; ++s)
      for (int i = 0; i < 2; ++i) {
        const double a = (2.0 * u[i] - 1.5 * v[i] - 3.0 * std::sin(q[i])) / 0.6;
        q[i] += h * v[i];
        v[i] += h * a;
      }
  }
};

struct Diff {
  double fast = 0, flt = 0;
  // Largest |r_hat - r_hat_double| and |qhat_dot - qhat_dot_double| (rad/s): fast, float.
  double r_fast = 0, r_flt = 0, qhd_fast = 0, qhd_flt = 0;
};

/// Documented bound on the fixed-point signal path's r_hat and qhat_dot against double in the
/// closed loops below (rad/s), and on their ratio to the exact float controller's error (both
/// are dominated by the float rounding of the observer states); fixed_signals.hpp gives the
/// per-step budget.
constexpr double kSignalTolerance = 1e-4;
constexpr double kSignalRatioToFloat = 1.5;

// 20 s closed loop driven by the exact double controller; the fast and the exact float
// controllers get the same (float-rounded) inputs. Returns the largest |u - u_double|.
// sup_scale < 1 lowers sup ||sigma||_2 and _1 below the path's, so the sigma cap acts.
template <std::size_t L>
Diff closed_loop_difference(float sup_scale = 1.0f) {
  auto pf = snarc::test::fast::trajectory_params<L>();
  if (sup_scale < 1.0f) {
    pf.sigma_sup = pf.effective_sigma_sup() * sup_scale;
    pf.sigma_sup1 = pf.effective_sigma_sup1() * sup_scale;
  }
  core::Controller<double, 2, L> exact;
  core::Controller<float, 2, L> flt;
  static core::fast::Controller<2, L> fast;
  EXPECT_EQ(exact.configure(snarc::test::fast::to_double(pf)), Status::Ok);
  EXPECT_EQ(flt.configure(pf), Status::Ok);
  EXPECT_EQ(fast.configure(pf), Status::Ok);
  Toy plant;
  exact.reset(dv(fv(plant.q)));
  flt.reset(fv(plant.q));
  fast.reset(fv(plant.q));
  Diff d;
  Vec<double, 2> u{};
  Vec<float, 2> uf{}, ux{};
  for (int k = 0; k < 20000; ++k) {
    const double t = k * 1e-3;
    const auto r = snarc::test::fast::ref(t);
    const auto q = fv(plant.q), a = fv(r.q), b = fv(r.qd), c = fv(r.qdd);
    EXPECT_EQ(exact.step(static_cast<float>(t), 1e-3f, dv(q), dv(a), dv(b), dv(c), u), Status::Ok);
    EXPECT_EQ(flt.step(static_cast<float>(t), 1e-3f, q, a, b, c, ux), Status::Ok);
    EXPECT_EQ(fast.step(static_cast<float>(t), 1e-3f, q, a, b, c, uf), Status::Ok);
    {
      const auto tf = fast.terms(), tx = flt.terms();
      const auto& te = exact.terms();
      for (std::size_t i = 0; i < 2; ++i) {
        d.r_fast = std::max(d.r_fast, std::fabs(static_cast<double>(tf.r_hat[i]) - te.r_hat[i]));
        d.r_flt = std::max(d.r_flt, std::fabs(static_cast<double>(tx.r_hat[i]) - te.r_hat[i]));
        d.qhd_fast = std::max(d.qhd_fast, std::fabs(static_cast<double>(tf.q_hat_dot[i]) - te.q_hat_dot[i]));
        d.qhd_flt = std::max(d.qhd_flt, std::fabs(static_cast<double>(tx.q_hat_dot[i]) - te.q_hat_dot[i]));
      }
    }
    // The network term within its part of the certificate (what the cap is for).
    for (std::size_t i = 0; i < 2; ++i) EXPECT_LE(std::fabs(fast.terms().u_network[i]), fast.certificate().network[i]);
    for (int i = 0; i < 2; ++i) {
      d.fast = std::max(d.fast, std::fabs(static_cast<double>(uf[i]) - u[i]));
      d.flt = std::max(d.flt, std::fabs(static_cast<double>(ux[i]) - u[i]));
    }
    plant.advance(u, 1e-3);
  }
  // The adaptive states agree too.
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t k = 0; k < L; ++k) EXPECT_NEAR(fast.weight(i, k), exact.state().W[i][k], 1e-3);
  EXPECT_NEAR(fast.alpha_hat(), exact.state().alpha, 1e-5);
  const auto tf = fast.terms();
  const auto& te = exact.terms();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(tf.w_row_norm[i], te.w_row_norm[i], 1e-3);
    EXPECT_NEAR(tf.r_hat[i], te.r_hat[i], 1e-3);
  }
  // A cap near the Q30 resolution errs on the small side: never above the exact one.
  if (sup_scale < 1e-3f) {
    EXPECT_LE(tf.sigma_norm, te.sigma_norm * (1.0 + 1e-6));
  } else {
    EXPECT_NEAR(tf.sigma_norm, te.sigma_norm, 1e-5);
  }
  EXPECT_EQ(fast.gain_clip_count(), 0u);
  // Every step of these loops lies in the fixed-point envelope.
  EXPECT_TRUE(fast.fixed_enabled());
  EXPECT_EQ(fast.fixed_steps(), fast.steps());
  EXPECT_LE(d.r_fast, kSignalTolerance);
  EXPECT_LE(d.qhd_fast, kSignalTolerance);
  EXPECT_LE(d.r_fast, kSignalRatioToFloat * d.r_flt);
  EXPECT_LE(d.qhd_fast, kSignalRatioToFloat * d.qhd_flt);
  EXPECT_EQ(fast.clamp_count(), exact.state().clamp_count);
  EXPECT_EQ(fast.sigma_cap_count(), exact.state().sigma_cap_count);
  if (sup_scale < 1.0f) {
    EXPECT_GT(fast.sigma_cap_count(), 10000u);
  }
  return d;
}

}  // namespace

TEST(FastController, ClosedLoopMatchesExactDouble) {
  const Diff d16 = closed_loop_difference<16>();
  const Diff d32 = closed_loop_difference<32>();
  const Diff d64 = closed_loop_difference<64>();
  std::printf("max |u - u_double| (V), 20 s loop: fast %.3g %.3g %.3g, exact float %.3g %.3g %.3g (L = 16, 32, 64)\n",
              d16.fast, d32.fast, d64.fast, d16.flt, d32.flt, d64.flt);
  std::printf("max |r_hat - double| (rad/s): fast %.3g %.3g %.3g, float %.3g %.3g %.3g; qhat_dot: fast %.3g %.3g %.3g, float %.3g %.3g %.3g\n",
              d16.r_fast, d32.r_fast, d64.r_fast, d16.r_flt, d32.r_flt, d64.r_flt, d16.qhd_fast, d32.qhd_fast,
              d64.qhd_fast, d16.qhd_flt, d32.qhd_flt, d64.qhd_flt);
  EXPECT_LE(d16.fast, kOutputTolerance);
  EXPECT_LE(d32.fast, kOutputTolerance);
  EXPECT_LE(d64.fast, kOutputTolerance);
}

// The same with the sigma cap acting in most steps: sups at a quarter of the path's, and at
// 1e-5 of it (a 2-norm cap near the Q30 resolution, where s2's rounding up makes c smaller).
TEST(FastController, CappedClosedLoopMatchesExactDouble) {
  const Diff quarter = closed_loop_difference<32>(0.25f);
  const Diff tiny = closed_loop_difference<32>(1e-5f);
  std::printf("sigma cap acting: max |u - u_double| (V) fast %.3g / %.3g, exact float %.3g / %.3g (sups x 0.25 / x 1e-5)\n",
              quarter.fast, tiny.fast, quarter.flt, tiny.flt);
  EXPECT_LE(quarter.fast, kOutputTolerance);
  EXPECT_LE(tiny.fast, kOutputTolerance);
}

// Random input sequences (measurement up to 0.05 rad off the observer, i.e. far beyond what a
// 1 kHz observer sees, random phase jumps of
// the reference, random sample periods); every step accepted; outputs compared.
TEST(FastController, RandomInputsMatchExactDouble) {
  auto pf = snarc::test::fast::trajectory_params<32>();
  pf.kd = {18.0f, 40.0f};  // unequal k_d per joint
  core::Controller<double, 2, 32> exact;
  static core::fast::Controller<2, 32> fast;
  ASSERT_EQ(exact.configure(snarc::test::fast::to_double(pf)), Status::Ok);
  ASSERT_EQ(fast.configure(pf), Status::Ok);
  std::mt19937_64 g(snarc::test::config().seed);
  double worst = 0, t = 0;
  const std::uint64_t n = snarc::test::cases(100000);
  for (std::uint64_t k = 0; k < n; ++k) {
    if (k % 2000 == 0) {
      const Vec<float, 2> q0{static_cast<float>(uniform(g, -1, 1)), static_cast<float>(uniform(g, -1, 1))};
      exact.reset(dv(q0));
      fast.reset(q0);
    }
    const float ts = static_cast<float>(uniform(g, 2e-4, 2e-3));
    t += static_cast<double>(ts);
    const auto r = snarc::test::fast::ref(uniform(g, 0, 7));
    Vec<float, 2> q{};
    for (std::size_t i = 0; i < 2; ++i)
      q[i] = static_cast<float>(exact.state().observer.q_hat[i] + uniform(g, -0.05, 0.05));
    Vec<double, 2> u{};
    Vec<float, 2> uf{};
    ASSERT_EQ(exact.step(static_cast<float>(t), ts, dv(q), dv(fv(r.q)), dv(fv(r.qd)), dv(fv(r.qdd)), u), Status::Ok);
    ASSERT_EQ(fast.step(static_cast<float>(t), ts, q, fv(r.q), fv(r.qd), fv(r.qdd), uf), Status::Ok);
    for (int i = 0; i < 2; ++i) worst = std::max(worst, std::fabs(static_cast<double>(uf[i]) - u[i]));
  }
  std::printf("random inputs: max |u_fast - u_double| = %.3g V over %llu steps\n", worst,
              static_cast<unsigned long long>(n));
  EXPECT_LE(worst, kOutputTolerance);
  EXPECT_EQ(fast.gain_clip_count(), 0u);
}

// Samples on both sides of the fixed-point envelope (|q|, |q_d| < 8 rad, |qd_d| < 64 rad/s):
// the reference shifted by up to 9.5 rad and, in a quarter of the blocks, its rate scaled by
// 80, so that the controller switches between the fixed-point and the float signal paths with
// the same state; every output against Controller<double>.
TEST(FastController, EnvelopeCrossingMatchesExactDouble) {
  auto pf = snarc::test::fast::trajectory_params<32>();
  pf.kd = {40.0f, 18.0f};  // unequal k_d per joint
  core::Controller<double, 2, 32> exact;
  core::Controller<float, 2, 32> flt;
  static core::fast::Controller<2, 32> fast;
  ASSERT_EQ(exact.configure(snarc::test::fast::to_double(pf)), Status::Ok);
  ASSERT_EQ(flt.configure(pf), Status::Ok);
  ASSERT_EQ(fast.configure(pf), Status::Ok);
  ASSERT_TRUE(fast.fixed_enabled());
  std::mt19937_64 g(snarc::test::config().seed);
  double worst = 0, worst_flt = 0, t = 0, off = 0, rate = 1;
  std::uint64_t fixed = 0, total = 0;
  const std::uint64_t n = snarc::test::cases(40000);
  for (std::uint64_t k = 0; k < n; ++k) {
    if (k % 500 == 0) {
      fixed += fast.fixed_steps();
      total += fast.steps();
      off = uniform(g, -9.5, 9.5);
      rate = g() % 4 == 0 ? 80.0 : 1.0;
      const auto r0 = snarc::test::fast::ref(t);
      const Vec<float, 2> q0{static_cast<float>(r0.q[0] + off), static_cast<float>(r0.q[1] + off)};
      exact.reset(dv(q0));
      flt.reset(q0);
      fast.reset(q0);
    }
    t += 1e-3;
    const auto r = snarc::test::fast::ref(t);
    const Vec<double, 2> qd{r.q[0] + off, r.q[1] + off}, qdv{r.qd[0] * rate, r.qd[1] * rate};
    Vec<float, 2> q{};
    for (std::size_t i = 0; i < 2; ++i)
      q[i] = static_cast<float>(exact.state().observer.q_hat[i] + uniform(g, -0.01, 0.01));
    Vec<double, 2> u{};
    Vec<float, 2> uf{}, ux{};
    ASSERT_EQ(exact.step(static_cast<float>(t), 1e-3f, dv(q), dv(fv(qd)), dv(fv(qdv)), dv(fv(r.qdd)), u), Status::Ok);
    ASSERT_EQ(flt.step(static_cast<float>(t), 1e-3f, q, fv(qd), fv(qdv), fv(r.qdd), ux), Status::Ok);
    ASSERT_EQ(fast.step(static_cast<float>(t), 1e-3f, q, fv(qd), fv(qdv), fv(r.qdd), uf), Status::Ok);
    for (int i = 0; i < 2; ++i) {
      worst = std::max(worst, std::fabs(static_cast<double>(uf[i]) - u[i]));
      worst_flt = std::max(worst_flt, std::fabs(static_cast<double>(ux[i]) - u[i]));
    }
  }
  fixed += fast.fixed_steps();
  total += fast.steps();
  std::printf("envelope crossing: max |u - u_double| = %.3g V (exact float %.3g V), %llu of %llu steps in fixed point\n",
              worst, worst_flt, static_cast<unsigned long long>(fixed), static_cast<unsigned long long>(total));
  // Far from 0 (|q| up to 9.5 rad) float rounding alone gives several 1e-4 V: the bound is the
  // exact float controller's error plus the documented tolerance.
  EXPECT_LE(worst, worst_flt + kOutputTolerance);
  EXPECT_GT(fixed, total / 5);
  EXPECT_LT(fixed, total - total / 5);
}

// Bad samples give the exact controller's status and output (hold, then zero).
TEST(FastController, RejectsLikeTheExactController) {
  const auto pf = snarc::test::fast::trajectory_params<16>();
  core::Controller<float, 2, 16> exact;
  static core::fast::Controller<2, 16> fast;
  Vec<float, 2> u{}, uf{};
  EXPECT_EQ(fast.step(0, 1e-3f, {0, 0}, {0, 0}, {0, 0}, {0, 0}, uf), Status::NotReset);
  ASSERT_EQ(exact.configure(pf), Status::Ok);
  ASSERT_EQ(fast.configure(pf), Status::Ok);
  exact.reset({0.1f, 0.2f});
  fast.reset({0.1f, 0.2f});
  std::mt19937_64 g(snarc::test::config().seed);
  const float bad[] = {NAN, INFINITY, -INFINITY, 2e4f, -0.0f, 0.0f, 0.6f, 1e-3f};
  float t = 0;
  for (int k = 0; k < 20000; ++k) {
    Vec<float, 2> q{0.1f, 0.2f}, a{0, 0}, b{0, 0}, c{0, 0};
    float ts = 1e-3f, tk = t + 1e-3f;
    const auto pick = [&] { return bad[g() % 8]; };
    switch (g() % 8) {
      case 0: q[g() % 2] += pick(); break;
      case 1: a[g() % 2] = pick(); break;
      case 2: c[g() % 2] = pick(); break;
      case 3: ts = pick(); break;
      case 4: tk = t - 1e-3f * static_cast<float>(g() % 3); break;
      case 5: tk = pick(); break;
      default: break;
    }
    const Status se = exact.step(tk, ts, q, a, b, c, u);
    const Status sf = fast.step(tk, ts, q, a, b, c, uf);
    ASSERT_EQ(se, sf) << k;
    if (core::ok(se)) t = tk;
    for (int i = 0; i < 2; ++i) ASSERT_NEAR(u[i], uf[i], 1e-3) << k;
  }
  EXPECT_EQ(exact.state().rejected, fast.rejected());
}

// The certificate of the exact controller holds for any finite input (as test_certificate).
class FastCertificate : public ::testing::TestWithParam<core::WeightSetKind> {};

TEST_P(FastCertificate, OutputNeverExceedsTheBoundForRandomInputs) {
  auto p = snarc::test::fast::trajectory_params<32>();
  p.weight_set.kind = GetParam();
  p.weight_set.bound = {1.5f, 1.5f};
  if (GetParam() == core::WeightSetKind::Box) p.weight_set.bound = {0.25f, 0.25f};
  p.Gamma_W = {50.0f, 50.0f};
  p.output_limit = {100, 100};  // so that the safety clamp cannot hide a violation
  p.safety.jump_limit = 1e9f;   // accept every finite sample
  p.safety.input_limit = 1e9f;
  static core::fast::Controller<2, 32> c;
  ASSERT_EQ(c.configure(p), Status::Ok);
  const auto bound = c.certificate().bound;
  std::mt19937_64 g(snarc::test::config().seed);
  auto wide = [&g] {
    const double m = std::pow(10.0, uniform(g, -6, 4));
    return static_cast<float>((g() & 1) ? m : -m);
  };
  const std::uint64_t n = snarc::test::cases(200000);
  c.reset({0.0f, 0.0f});
  float t = 0;
  double worst = 0;
  Vec<float, 2> u{};
  for (std::uint64_t k = 0; k < n; ++k) {
    if (k % 5000 == 0) c.reset({wide(), wide()});
    t += static_cast<float>(uniform(g, 1e-5, 0.05));
    const Vec<float, 2> q{wide(), wide()}, qd{wide(), wide()}, qdv{wide(), wide()}, qdd{wide(), wide()};
    ASSERT_EQ(c.step(t, static_cast<float>(uniform(g, 1e-5, 0.05)), q, qd, qdv, qdd, u), Status::Ok);
    for (int i = 0; i < 2; ++i) {
      ASSERT_TRUE(std::isfinite(u[i]));
      ASSERT_LE(std::fabs(u[i]), bound[i]) << "case " << k;
      worst = std::max(worst, static_cast<double>(std::fabs(u[i]) / bound[i]));
    }
  }
  EXPECT_EQ(c.clamp_count(), 0u);
  std::printf("largest |u| / bound: %.6f over %llu cases, W update clipped %llu times\n", worst,
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(c.gain_clip_count()));
}

INSTANTIATE_TEST_SUITE_P(Sets, FastCertificate,
                         ::testing::Values(core::WeightSetKind::RowBall, core::WeightSetKind::Box,
                                           core::WeightSetKind::Frobenius));
