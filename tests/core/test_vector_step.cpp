// The vectorised step (vector_step.hpp) against the reference path (controller.hpp):
// vmath::exp_neg against libm over the range the network sees, and the two controllers on
// seeded random inputs (cases from the command line: --cases=N, --seed=S).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "snarc/core/controller.hpp"
#include "snarc/core/vector_step.hpp"
#include "test_config.hpp"

namespace {

using snarc::core::Status;
using snarc::test::uniform;

// Distance in units in the last place of the reference value.
template <class S>
double ulps(S got, S want) {
  return std::fabs(static_cast<double>(got) - static_cast<double>(want)) /
         static_cast<double>(std::nextafter(std::fabs(want), S(INFINITY)) - std::fabs(want));
}

template <class S>
double worst_exp_ulps(S lo, std::uint64_t n, std::mt19937_64& g) {
  double worst = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    // Half the points uniform over [lo, 0], half near 0 where sigma is largest.
    const S x = i % 2 == 0 ? static_cast<S>(uniform(g, static_cast<double>(lo), 0.0))
                           : static_cast<S>(-std::exp(uniform(g, -30.0, 3.0)));
    worst = std::fmax(worst, ulps(snarc::core::vmath::exp_neg(x), std::exp(x)));
  }
  return worst;
}

TEST(VectorStep, ExpNegWithinStatedUlpsOfLibm) {
  std::mt19937_64 g(snarc::test::config().seed);
  const std::uint64_t n = snarc::test::cases(200000);
  const double wd = worst_exp_ulps<double>(-708.0, n, g);
  const double wf = worst_exp_ulps<float>(-87.0f, n, g);
  EXPECT_LE(wd, 2.0) << "double";
  EXPECT_LE(wf, 2.0) << "float";
  // Edges: exactly 1 at 0, the clamp below, never NaN or above 1.
  EXPECT_EQ(snarc::core::vmath::exp_neg(0.0), 1.0);
  EXPECT_EQ(snarc::core::vmath::exp_neg(0.0f), 1.0f);
  EXPECT_EQ(snarc::core::vmath::exp_neg(-1e6), snarc::core::vmath::exp_neg(-708.0));
  EXPECT_GT(snarc::core::vmath::exp_neg(-1e6f), 0.0f);
  EXPECT_EQ(snarc::core::vmath::exp_neg(5.0), 1.0);
  std::printf("exp_neg worst error vs libm over %llu points: double %.2f ulp, float %.2f ulp\n",
              static_cast<unsigned long long>(n), wd, wf);
}

// A random joint sinusoid per joint: q_d = amp sin(w t + ph).
template <class S, std::size_t N>
struct Sines {
  snarc::core::Vec<S, N> amp{}, w{}, ph{};
  explicit Sines(std::mt19937_64& g) {
    for (std::size_t i = 0; i < N; ++i) {
      amp[i] = static_cast<S>(uniform(g, 0.2, 0.8));
      w[i] = static_cast<S>(uniform(g, 0.5, 3.0));
      ph[i] = static_cast<S>(uniform(g, 0.0, 6.28));
    }
  }
  void at(S t, snarc::core::Vec<S, N>& q, snarc::core::Vec<S, N>& qd, snarc::core::Vec<S, N>& qdd) const {
    for (std::size_t i = 0; i < N; ++i) {
      q[i] = amp[i] * std::sin(w[i] * t + ph[i]);
      qd[i] = amp[i] * w[i] * std::cos(w[i] * t + ph[i]);
      qdd[i] = -amp[i] * w[i] * w[i] * std::sin(w[i] * t + ph[i]);
    }
  }
};

// Paper-like parameters for N joints and L centres (the last 3 unused) placed along the
// reference over 2 pi / min w, each input scaled to about [-1, 1], so the network is active.
template <class S, std::size_t N, std::size_t L>
snarc::core::ControllerParams<S, N, L> random_params(const Sines<S, N>& ref, snarc::core::WeightSetKind kind) {
  using P = snarc::core::ControllerParams<S, N, L>;
  P p;
  p.error_sat = P::filled_sat(S(0.1), S(0.05));
  p.control_sat = P::filled_sat(S(6), S(4.8));
  for (std::size_t i = 0; i < N; ++i) {
    p.K1[i][i] = S(5);
    p.Lambda[i] = S(20);
    p.kd[i] = S(20 + 7 * static_cast<int>(i));  // unequal k_d per joint
    p.Gamma_W[i] = S(200);
    p.weight_set.bound[i] = S(1.0);
    p.output_limit[i] = S(1e3);
  }
  p.gamma_alpha = S(0.1);
  p.alpha_bar = S(1.5);
  p.weight_set.kind = kind;
  p.allow_uncertified = true;
  S wmin = ref.w[0];
  for (std::size_t i = 0; i < N; ++i) {
    wmin = std::fmin(wmin, ref.w[i]);
    p.network.gain[i] = S(1) / ref.amp[i];
    p.network.gain[N + i] = S(1) / (ref.amp[i] * ref.w[i]);
    p.network.gain[2 * N + i] = S(1) / (ref.amp[i] * ref.w[i] * ref.w[i]);
  }
  auto xd = [&](S t) {
    snarc::core::Vec<S, N> q{}, qd{}, qdd{};
    ref.at(t, q, qd, qdd);
    return snarc::core::RbfNetwork<S, N, L>::input(q, qd, qdd);
  };
  EXPECT_EQ(p.network.place_along(xd, S(0), S(6.2831853) / wmin, L - 3), Status::Ok);  // a tail left at 0
  p.network.set_width(S(0.5) * std::sqrt(static_cast<S>(N)));
  return p;
}

// Runs both controllers over `steps` samples of a random smooth reference with measurement
// noise; returns the largest |u_vec - u_ref| / (1 + |u_ref|) and checks the state agrees.
template <class S, std::size_t N, std::size_t L>
double worst_difference(snarc::core::WeightSetKind kind, std::uint64_t steps, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  const Sines<S, N> sines(g);
  const auto p = random_params<S, N, L>(sines, kind);
  snarc::core::Controller<S, N, L> ref;
  snarc::core::VectorController<S, N, L> vec;
  EXPECT_EQ(ref.configure(p), Status::Ok);
  EXPECT_EQ(vec.configure(p), Status::Ok);
  snarc::core::Vec<S, N> q0{}, qd0{}, qdd0{};
  sines.at(S(0), q0, qd0, qdd0);
  ref.reset(q0);
  vec.reset(q0);
  const S ts = S(1e-3);
  double worst = 0, network = 0;
  for (std::uint64_t k = 0; k < steps; ++k) {
    const S t = static_cast<S>(k) * ts;
    snarc::core::Vec<S, N> q{}, qd{}, qdd{}, qm{}, u1{}, u2{};
    sines.at(t, q, qd, qdd);
    for (std::size_t i = 0; i < N; ++i) qm[i] = q[i] + static_cast<S>(uniform(g, -0.03, 0.03));
    EXPECT_EQ(ref.step(t, ts, qm, q, qd, qdd, u1), vec.step(t, ts, qm, q, qd, qdd, u2));
    for (std::size_t i = 0; i < N; ++i)
      worst = std::fmax(worst, std::fabs(static_cast<double>(u2[i] - u1[i])) / (1.0 + std::fabs(static_cast<double>(u1[i]))));
    for (std::size_t i = 0; i < N; ++i) network = std::fmax(network, std::fabs(static_cast<double>(ref.terms().u_network[i])));
  }
  // The comparison means something only when the network term takes part.
  EXPECT_GT(network, 0.05) << "network term too small to compare";
  const auto& a = ref.state();
  const auto& b = vec.state();
  for (std::size_t k = p.network.count; k < L; ++k) EXPECT_EQ(b.sigma[k], S(0));
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t k = p.network.count; k < L; ++k) EXPECT_EQ(b.W[i][k], S(0));
    EXPECT_NEAR(b.terms.w_row_norm[i], a.terms.w_row_norm[i], 1e3 * worst + 1e-5);
  }
  EXPECT_EQ(a.clamp_count, b.clamp_count);
  return worst;
}

// Tolerances (docs/performance.md): relative to 1 + |u|, over the default 2000 samples.
constexpr double kTolDouble = 1e-12;
constexpr double kTolFloat = 2e-5;

template <class S, std::size_t N, std::size_t L>
void check_all_sets(double tol, const char* label) {
  const std::uint64_t steps = snarc::test::cases(2000);
  const std::uint64_t seed = snarc::test::config().seed;
  double worst = 0;
  for (auto kind : {snarc::core::WeightSetKind::RowBall, snarc::core::WeightSetKind::Box,
                    snarc::core::WeightSetKind::Frobenius}) {
    const double d = worst_difference<S, N, L>(kind, steps, seed + static_cast<std::uint64_t>(kind));
    EXPECT_LE(d, tol) << label << " weight set " << static_cast<int>(kind);
    worst = std::fmax(worst, d);
  }
  std::printf("%s: worst |u_vector - u_scalar| / (1 + |u|) over %llu samples = %.3g\n", label,
              static_cast<unsigned long long>(steps), worst);
}

TEST(VectorStep, DoubleN2L64MatchesScalar) { check_all_sets<double, 2, 64>(kTolDouble, "double N2 L64"); }
TEST(VectorStep, DoubleN6L32MatchesScalar) { check_all_sets<double, 6, 32>(kTolDouble, "double N6 L32"); }
TEST(VectorStep, FloatN2L64MatchesScalar) { check_all_sets<float, 2, 64>(kTolFloat, "float N2 L64"); }
TEST(VectorStep, FloatN6L16MatchesScalar) { check_all_sets<float, 6, 16>(kTolFloat, "float N6 L16"); }
// A capacity that is not a multiple of the 8 partial sums: the loops' remainders.
TEST(VectorStep, DoubleN2L20MatchesScalar) { check_all_sets<double, 2, 20>(kTolDouble, "double N2 L20"); }

// Reconfigured to a smaller network without a reset: the columns the new network does not use
// are ignored by the scalar path and zeroed by the vector one, so both still agree.
TEST(VectorStep, SmallerNetworkWithoutResetMatchesScalar) {
  std::mt19937_64 g(snarc::test::config().seed);
  const Sines<double, 2> sines(g);
  auto p = random_params<double, 2, 64>(sines, snarc::core::WeightSetKind::Box);
  snarc::core::Controller<double, 2, 64> ref;
  snarc::core::VectorController<double, 2, 64> vec;
  ASSERT_EQ(ref.configure(p), Status::Ok);
  ASSERT_EQ(vec.configure(p), Status::Ok);
  snarc::core::Vec<double, 2> q{}, qd{}, qdd{}, u1{}, u2{};
  sines.at(0.0, q, qd, qdd);
  ref.reset(q);
  vec.reset(q);
  double worst = 0;
  auto run = [&](std::uint64_t from, std::uint64_t to) {
    for (std::uint64_t k = from; k < to; ++k) {
      const double t = static_cast<double>(k) * 1e-3;
      sines.at(t, q, qd, qdd);
      snarc::core::Vec<double, 2> qm{q[0] + 0.01, q[1] - 0.01};
      EXPECT_EQ(ref.step(t, 1e-3, qm, q, qd, qdd, u1), vec.step(t, 1e-3, qm, q, qd, qdd, u2));
      for (std::size_t i = 0; i < 2; ++i) worst = std::fmax(worst, std::fabs(u2[i] - u1[i]) / (1.0 + std::fabs(u1[i])));
    }
  };
  run(0, 500);
  double tail = 0;
  const std::size_t small = p.network.count - 20;
  for (std::size_t k = small; k < p.network.count; ++k) tail = std::fmax(tail, std::fabs(vec.state().W[0][k]));
  ASSERT_GT(tail, 0.0) << "the columns to drop must have learnt something";
  p.network.count = small;
  ASSERT_EQ(ref.configure(p), Status::Ok);
  ASSERT_EQ(vec.configure(p), Status::Ok);
  run(500, 1000);
  EXPECT_LE(worst, kTolDouble);
  for (std::size_t k = small; k < 64; ++k) EXPECT_EQ(vec.state().W[0][k], 0.0);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(vec.terms().w_row_norm[i], ref.terms().w_row_norm[i], 1e-12);
}

// The same rejection behaviour: a NaN sample holds the last output on both paths.
TEST(VectorStep, RejectsLikeTheScalarPath) {
  std::mt19937_64 g(snarc::test::config().seed);
  const Sines<double, 2> sines(g);
  const auto p = random_params<double, 2, 16>(sines, snarc::core::WeightSetKind::Box);
  snarc::core::VectorController<double, 2, 16> vec;
  ASSERT_EQ(vec.configure(p), Status::Ok);
  vec.reset({0.0, 0.0});
  snarc::core::Vec<double, 2> u{}, z{}, bad{NAN, 0.0};
  EXPECT_EQ(vec.step(0.0, 1e-3, z, z, z, z, u), Status::Ok);
  const auto held = u;
  EXPECT_EQ(vec.step(1e-3, 1e-3, bad, z, z, z, u), Status::NonFiniteInput);
  EXPECT_EQ(u, held);
}

}  // namespace
