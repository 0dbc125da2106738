// The controller (10)-(13): terms as the equations say, learning on a toy plant, bad inputs,
// gain conditions and parameter validation.
#include "snarc/core/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core_fixture.hpp"
#include "test_config.hpp"

using snarc::core::Controller;
using snarc::core::Status;
using snarc::core::Vec;

using Ctl = Controller<double, 2, 16>;

namespace {
// Reference q_d = (0.5 sin t, 0.5 cos t), matching the fixture's centres.
struct Ref {
  Vec<double, 2> q, qd, qdd;
};
Ref ref(double t) {
  return {{0.5 * std::sin(t), 0.5 * std::cos(t)}, {0.5 * std::cos(t), -0.5 * std::sin(t)},
          {-0.5 * std::sin(t), -0.5 * std::cos(t)}};
}

// Toy plant per joint: m q'' + b q' + fc tanh(q'/0.01) = k u, integrated with small Euler steps.
struct Toy {
  Vec<double, 2> q{0.3, -0.2}, v{0, 0};
  void advance(const Vec<double, 2>& u, double ts) {
    const int sub = 20;
    const double h = ts / sub;
    for (int s = 0; s < sub; ++s)
      for (int i = 0; i < 2; ++i) {
        const double a = (2.0 * u[i] - 1.5 * v[i] - 0.8 * std::tanh(v[i] / 0.01) - 3.0 * std::sin(q[i])) / 0.6;
        q[i] += h * v[i];
        v[i] += h * a;
      }
  }
};

// Runs 60 s on the toy plant; returns max |e| over the last 2 pi s per joint.
Vec<double, 2> final_error(snarc::core::ControllerParams<double, 2, 16> p) {
  Ctl c;
  EXPECT_EQ(c.configure(p), Status::Ok);
  Toy plant;
  c.reset(plant.q);
  const double ts = 1e-3;
  Vec<double, 2> u{}, ef{0, 0};
  for (int k = 0; k < 60000; ++k) {
    const double t = k * ts;
    const Ref r = ref(t);
    EXPECT_EQ(c.step(t, ts, plant.q, r.q, r.qd, r.qdd, u), Status::Ok);
    if (t > 60 - 2 * M_PI)
      for (int i = 0; i < 2; ++i) ef[i] = std::max(ef[i], std::abs(plant.q[i] - r.q[i]));
    plant.advance(u, ts);
  }
  EXPECT_EQ(c.state().clamp_count, 0u);
  return ef;
}
}  // namespace

TEST(Controller, TermsFollowTheEquations) {
  auto p = snarc::test::certified_params();
  p.kd = {30.0, 47.0};  // K_d = diag(k_d,i), unequal
  Ctl c;
  ASSERT_EQ(c.configure(p), Status::Ok);
  c.reset({0.1, -0.1});
  Vec<double, 2> u{};
  const Ref r0 = ref(0.0);
  ASSERT_EQ(c.step(0.0, 1e-3, {0.1, -0.1}, r0.q, r0.qd, r0.qdd, u), Status::Ok);
  // Second step, with a nonzero observer error, checked against (5)-(16) written out here.
  const auto st = c.state();
  const Vec<double, 2> q{0.102, -0.099};
  const Ref r = ref(1e-3);
  ASSERT_EQ(c.step(1e-3, 1e-3, q, r.q, r.qd, r.qdd, u), Status::Ok);
  const auto& tm = c.terms();
  for (int i = 0; i < 2; ++i) {
    const double e = q[i] - r.q[i], z = q[i] - st.observer.q_hat[i];
    const double se = p.error_sat[i].value(e), sz = p.error_sat[i].value(z);
    const double qhdo = r.qd[i] + p.kd[i] * p.Lambda[i] * st.observer.integral[i];  // (16)
    const double qhd = qhdo + p.Lambda[i] * sz + p.kd[i] * z;                         // (15)
    const double qdo = qhd - p.Lambda[i] * sz;                                     // (7)
    const double qdr = r.qd[i] - p.Lambda[i] * se;                                 // (5)
    const double rhat = qhd - r.qd[i] + p.Lambda[i] * se + p.Lambda[i] * sz;       // (13)
    EXPECT_NEAR(tm.r_hat[i], rhat, 1e-12);
    EXPECT_NEAR(tm.q_hat_dot[i], qhd, 1e-12);
    EXPECT_NEAR(tm.u_feedback[i], -p.control_sat[i].value(p.K1[i][i] * (qdo - qdr)), 1e-12);  // K1 diagonal
    EXPECT_NEAR(tm.u_robust[i], -st.alpha * std::tanh(p.nu * st.alpha * rhat / 150.0), 1e-12);
    EXPECT_NEAR(u[i], tm.u_feedback[i] + tm.u_network[i] + tm.u_robust[i], 1e-12);
  }
  // W_hat moved along Gamma_W r_hat sigma^T (11); alpha_hat along gamma_alpha ||r_hat|| (12).
  EXPECT_GT(c.state().W[0][0] * tm.r_hat[0], 0.0);
  EXPECT_NEAR(c.state().alpha,
              st.alpha + 1e-3 * p.gamma_alpha * std::hypot(tm.r_hat[0], tm.r_hat[1]), 1e-15);
}

TEST(Controller, NetworkLearningReducesTheFinalErrorOnAToyPlant) {
  auto p = snarc::test::certified_params();
  // Soft feedback, so that the feedforward the network learns matters.
  p.K1 = snarc::core::diag(Vec<double, 2>{1.0, 1.0});
  p.Lambda = {5.0, 5.0};
  p.Gamma_W = {200.0, 200.0};
  const Vec<double, 2> with = final_error(p);
  p.Gamma_W = {0, 0};
  const Vec<double, 2> without = final_error(p);
  std::printf("final error with network %.5f %.5f, without %.5f %.5f\n", with[0], with[1], without[0], without[1]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(with[i], 0.05) << i;
    EXPECT_LT(with[i], 0.4 * without[i]) << i;
  }
}

TEST(Controller, BadSamplesHoldTheLastCommandAndDoNotSpoilLaterControl) {
  auto p = snarc::test::certified_params();
  Ctl good, tested;
  ASSERT_EQ(good.configure(p), Status::Ok);
  ASSERT_EQ(tested.configure(p), Status::Ok);
  good.reset({0.3, -0.2});
  tested.reset({0.3, -0.2});
  Vec<double, 2> u{}, ug{};
  const double ts = 1e-3;
  struct Bad {
    Status expect;
    int kind;
  };
  const Bad bads[] = {{Status::NonFiniteInput, 0}, {Status::NonFiniteInput, 1}, {Status::InputOutOfRange, 2},
                      {Status::MeasurementJump, 3}, {Status::InvalidSamplePeriod, 4},
                      {Status::InvalidSamplePeriod, 5}, {Status::TimeWentBackwards, 6},
                      {Status::NonFiniteInput, 7}};
  Toy plant;
  int bad_index = 0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * ts;
    const Ref r = ref(t);
    ASSERT_EQ(good.step(t, ts, plant.q, r.q, r.qd, r.qdd, ug), Status::Ok);
    if (k % 300 == 150 && bad_index < 8) {
      // Inject one bad sample in the tested controller: the output is the held command.
      const Vec<double, 2> held = tested.state().u_last;
      const auto before = tested.state();
      Vec<double, 2> q = plant.q, qdes = r.q;
      double tt = t, tts = ts;
      switch (bads[bad_index].kind) {
        case 0: q[0] = NAN; break;
        case 1: qdes[1] = INFINITY; break;
        case 2: q[1] = 1e6; break;
        case 3: q[0] += 3.0; break;
        case 4: tts = 0.0; break;
        case 5: tts = NAN; break;
        case 6: tt = t - 1.0; break;
        case 7: tt = NAN; break;
      }
      EXPECT_EQ(tested.step(tt, tts, q, qdes, r.qd, r.qdd, u), bads[bad_index].expect) << bad_index;
      EXPECT_EQ(u, held);
      EXPECT_EQ(tested.state().W, before.W);
      EXPECT_EQ(tested.state().alpha, before.alpha);
      EXPECT_EQ(tested.state().observer.q_hat, before.observer.q_hat);
      ++bad_index;
    }
    ASSERT_EQ(tested.step(t, ts, plant.q, r.q, r.qd, r.qdd, u), Status::Ok);
    plant.advance(u, ts);
  }
  EXPECT_EQ(bad_index, 8);
  EXPECT_EQ(tested.state().rejected, 8u);
  // After the bad samples the tracking is as good as before: the error is small again.
  const Ref r = ref(3.0);
  EXPECT_LT(std::abs(plant.q[0] - r.q[0]), 0.05);
  EXPECT_LT(std::abs(plant.q[1] - r.q[1]), 0.05);
}

TEST(Controller, ManyBadSamplesInARowStopTheOutput) {
  auto p = snarc::test::certified_params();
  p.safety.hold_limit = 3;
  Ctl c;
  ASSERT_EQ(c.configure(p), Status::Ok);
  c.reset({0.3, 0.3});
  Vec<double, 2> u{};
  ASSERT_EQ(c.step(0, 1e-3, {0.3, 0.3}, {0, 0}, {0, 0}, {0, 0}, u), Status::Ok);
  const Vec<double, 2> first = u;
  EXPECT_NE(first[0], 0.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(c.step(0, 1e-3, {NAN, 0.3}, {0, 0}, {0, 0}, {0, 0}, u), Status::NonFiniteInput);
    EXPECT_EQ(u, first);
  }
  EXPECT_EQ(c.step(0, 1e-3, {NAN, 0.3}, {0, 0}, {0, 0}, {0, 0}, u), Status::HoldLimitReached);
  EXPECT_EQ(u, (Vec<double, 2>{0, 0}));
  EXPECT_EQ(c.step(0, 1e-3, {0.3, 0.3}, {0, 0}, {0, 0}, {0, 0}, u), Status::Ok);  // recovers
}

TEST(Controller, StepBeforeResetIsRefused) {
  Ctl c;
  Vec<double, 2> u{1, 1};
  EXPECT_EQ(c.step(0, 1e-3, {0, 0}, {0, 0}, {0, 0}, {0, 0}, u), Status::NotReset);
  EXPECT_EQ(u, (Vec<double, 2>{0, 0}));
  c.reset({0, 0});  // reset without a configuration does not arm it either
  EXPECT_EQ(c.step(0, 1e-3, {0, 0}, {0, 0}, {0, 0}, {0, 0}, u), Status::NotReset);
}

TEST(Controller, ValidateNamesTheBrokenRule) {
  const auto base = snarc::test::certified_params();
  auto p = base;
  std::size_t j = 9;
  p.error_sat[1].L = 0.5;  // L > M
  EXPECT_EQ(p.validate(&j), Status::InvalidSaturationKnee);
  EXPECT_EQ(j, 1u);
  p = base;
  p.Lambda[0] = 0.4;  // (26)
  EXPECT_EQ(p.validate(), Status::GainCondition26Violated);
  p = base;
  p.K1[0][1] = 30;  // not symmetric
  EXPECT_EQ(p.validate(), Status::InvalidGain);
  p.K1[1][0] = 30;  // symmetric but indefinite (20*10 < 900)
  EXPECT_EQ(p.validate(), Status::InvalidGain);
  p = base;
  p.kd[1] = 0;
  EXPECT_EQ(p.validate(&j), Status::InvalidGain);
  EXPECT_EQ(j, 1u);
  p.kd[1] = INFINITY;
  EXPECT_EQ(p.validate(&j), Status::InvalidGain);
  p.kd[1] = NAN;
  EXPECT_EQ(p.validate(&j), Status::InvalidGain);
  EXPECT_EQ(j, 1u);
  p = base;
  p.alpha0 = 3;  // outside [0, alpha_bar]
  EXPECT_EQ(p.validate(), Status::InvalidProjectionBound);
  p = base;
  p.gamma_d.gamma0 = -1;
  EXPECT_EQ(p.validate(), Status::InvalidGammaD);
  p = base;
  p.output_limit[1] = NAN;
  EXPECT_EQ(p.validate(&j), Status::InvalidActuatorLimit);
  EXPECT_EQ(j, 1u);
  p = base;
  p.safety.jump_limit = 0;
  EXPECT_EQ(p.validate(), Status::InvalidSafetyLimit);
  // A rejected configuration leaves the controller's previous one in place.
  Ctl c;
  ASSERT_EQ(c.configure(base), Status::Ok);
  p = base;
  p.kd[0] = -1;
  EXPECT_NE(c.configure(p), Status::Ok);
  EXPECT_EQ(c.params().kd, base.kd);
}

TEST(Controller, GammaDDecaysFromGamma0ToGammaInf) {
  snarc::core::GammaD<double> g{300, 100, 2.0};
  EXPECT_DOUBLE_EQ(g.value(0), 300);
  EXPECT_NEAR(g.value(2.0), 100 + 200 * std::exp(-1.0), 1e-12);
  EXPECT_NEAR(g.value(1e3), 100, 1e-9);
  EXPECT_DOUBLE_EQ((snarc::core::GammaD<double>{150, 1, 0}.value(5)), 150);
}

TEST(Controller, GainConditions27And28WithModelBounds) {
  const auto p = snarc::test::certified_params();
  snarc::core::ModelBounds<double> b{};
  b.lambda_d = 30;  // > 1 * 20 + 0.5 + 0.5 (xi1 + xi2)
  b.lambda_m = 0.5;
  b.xi1 = 1;
  b.xi2 = 1;
  b.xi3 = 1;
  b.xi4 = 1;
  // (28): kd > (2 * 20 + 0.5 + 1) / 0.5 = 83
  EXPECT_EQ(snarc::core::check_conditions_27_28(p.control_sat, 20.0, 30.0, b), Status::GainCondition28Violated);
  EXPECT_EQ(snarc::core::check_conditions_27_28(p.control_sat, 20.0, 90.0, b), Status::Ok);
  b.lambda_d = 20;
  EXPECT_EQ(snarc::core::check_conditions_27_28(p.control_sat, 20.0, 90.0, b), Status::GainCondition27Violated);
}

// A member of the saturation family with slope bound k (Lemma 1 item 3 allows any s'_iM).
struct SlopeOnly {
  double k;
  double max_slope() const { return k; }
};

TEST(Controller, GainConditions27And28TakeTheSlopeOfTheControlSaturation) {
  // Error saturation slope 1, feedback (outer) saturation slope 2: s'_MM must be 2.
  const std::array<SlopeOnly, 2> error_sat{{{1.0}, {1.0}}};
  const std::array<SlopeOnly, 2> control_sat{{{1.0}, {2.0}}};
  snarc::core::ModelBounds<double> b{};
  b.lambda_d = 25;  // (27): > 1 * 20 + 0.5 holds, > 2 * 20 + 0.5 does not
  b.lambda_m = 1;
  EXPECT_DOUBLE_EQ(snarc::core::largest_slope<double>(control_sat), 2.0);
  EXPECT_EQ(snarc::core::check_conditions_27_28(error_sat, 20.0, 100.0, b), Status::Ok);
  EXPECT_EQ(snarc::core::check_conditions_27_28(control_sat, 20.0, 100.0, b), Status::GainCondition27Violated);
  b.lambda_d = 45;  // (27) holds with slope 2; (28): kd > (2 * 2 * 20 + 0.5) / 1 = 80.5
  EXPECT_EQ(snarc::core::check_conditions_27_28(control_sat, 20.0, 80.0, b), Status::GainCondition28Violated);
  EXPECT_EQ(snarc::core::check_conditions_27_28(control_sat, 20.0, 81.0, b), Status::Ok);
}

TEST(Controller, ParamsGainConditionsUseK1BoundAndKd) {
  auto p = snarc::test::certified_params();
  p.K1 = {{{3.0, 1.0}, {1.0, 2.0}}};  // Gershgorin bound 4 >= lambda_max = 3.618
  p.kd = {20, 20};
  EXPECT_DOUBLE_EQ(p.k1_max_bound(), 4.0);
  snarc::core::ModelBounds<double> b{};
  b.lambda_m = 1;
  b.lambda_d = 4.4;  // (27): needs > 1 * 4 + 0.5
  EXPECT_EQ(p.check_gain_conditions_27_28(b), Status::GainCondition27Violated);
  b.lambda_d = 4.6;  // (28): needs kd > 8.5
  EXPECT_EQ(p.check_gain_conditions_27_28(b), Status::Ok);
  p.kd = {8, 8};
  EXPECT_EQ(p.check_gain_conditions_27_28(b), Status::GainCondition28Violated);
}

// (28) with K_d = diag(k_d,i): the proof's term r2^T M K_d r2 is bounded by k_d,m lambda_m less
// (k_d,M - k_d,m)(lambda_M - lambda_m) / 2 times |r2|^2, so the smallest k_d,i decides when
// M = m I, and a spread of M(q) costs more.
TEST(Controller, GainCondition28PerJointUsesTheSmallestKd) {
  auto p = snarc::test::certified_params();
  p.K1 = {{{3.0, 1.0}, {1.0, 2.0}}};  // k_1M bound 4: (28) needs k_d > 8.5 at lambda_m = 1
  snarc::core::ModelBounds<double> b{};
  b.lambda_m = 1;
  b.lambda_M = 1;
  b.lambda_d = 4.6;
  p.kd = {9, 20};
  EXPECT_EQ(p.check_gain_conditions_27_28(b), Status::Ok);
  p.kd = {20, 8};  // the largest passes, the smallest does not
  EXPECT_EQ(p.check_gain_conditions_27_28(b), Status::GainCondition28Violated);
  p.kd = {9, 10};
  b.lambda_M = 1.2;  // 9 - 1 * 0.2 / 2 = 8.9 > 8.5
  EXPECT_EQ(p.check_gain_conditions_27_28(b), Status::Ok);
  p.kd = {9, 20};  // 9 - 11 * 0.2 / 2 = 7.9
  EXPECT_EQ(p.check_gain_conditions_27_28(b), Status::GainCondition28Violated);
  b.lambda_M = 0;  // unknown: unequal gains cannot be certified, equal ones are the paper's
  p.kd = {9, 10};
  EXPECT_EQ(p.check_gain_conditions_27_28(b), Status::GainCondition28Violated);
  p.kd = {9, 9};
  EXPECT_EQ(p.check_gain_conditions_27_28(b), Status::Ok);
}

// The bound behind it, on 2 x 2 matrices: lambda_min(sym(M K)) >= k_m l_m - (k_M - k_m)(l_M - l_m) / 2
// for SPD M with eigenvalues in [l_m, l_M] and diagonal K in [k_m, k_M]; k_m l_m alone is wrong.
TEST(Controller, GainCondition28BoundOfMKd) {
  auto min_eig_sym = [](double m00, double m01, double m11, double k0, double k1) {
    const double a = m00 * k0, c = m11 * k1, off = 0.5 * m01 * (k0 + k1);  // sym(M K)
    return 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + off * off);
  };
  // M with eigenvalues 0.1 and 1.9, K = diag(1, 100): k_m l_m = 0.1 > 0, yet sym(M K) is indefinite.
  EXPECT_LT(min_eig_sym(1, 0.9, 1, 1, 100), 0.0);
  EXPECT_GE(min_eig_sym(1, 0.9, 1, 1, 100), 0.1 - 99 * 1.8 / 2);
  double worst = INFINITY;
  for (int k = 0; k < 2000; ++k) {
    const double th = 0.0031 * k, l0 = 0.5 + 0.37 * (k % 7), l1 = 0.5 + 0.61 * (k % 11);
    const double c = std::cos(th), s = std::sin(th);
    const double m00 = l0 * c * c + l1 * s * s, m11 = l0 * s * s + l1 * c * c, m01 = (l0 - l1) * c * s;
    const double k0 = 5 + 3.0 * (k % 13), k1 = 5 + 2.0 * (k % 17);
    const double bound = std::min(k0, k1) * std::min(l0, l1) - std::fabs(k0 - k1) * std::fabs(l0 - l1) / 2;
    worst = std::min(worst, min_eig_sym(m00, m01, m11, k0, k1) - bound);
  }
  EXPECT_GE(worst, -1e-9);
}

TEST(Controller, FloatInstantiationTracksLikeDouble) {
  const auto pd = snarc::test::certified_params<double>();
  const auto pf = snarc::test::certified_params<float>();
  Controller<double, 2, 16> cd;
  Controller<float, 2, 16> cf;
  ASSERT_EQ(cd.configure(pd), Status::Ok);
  ASSERT_EQ(cf.configure(pf), Status::Ok);
  cd.reset({0.3, -0.2});
  cf.reset({0.3f, -0.2f});
  Vec<double, 2> ud{};
  Vec<float, 2> uf{};
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 1e-3;
    const Ref r = ref(t);
    const Vec<double, 2> q{0.3 + 0.1 * std::sin(3 * t), -0.2 + 0.05 * t};
    ASSERT_EQ(cd.step(t, 1e-3, q, r.q, r.qd, r.qdd, ud), Status::Ok);
    auto f = [](const Vec<double, 2>& v) { return Vec<float, 2>{static_cast<float>(v[0]), static_cast<float>(v[1])}; };
    ASSERT_EQ(cf.step(static_cast<float>(t), 1e-3f, f(q), f(r.q), f(r.qd), f(r.qdd), uf), Status::Ok);
    for (int i = 0; i < 2; ++i) worst = std::max(worst, std::abs(ud[i] - static_cast<double>(uf[i])));
  }
  EXPECT_LT(worst, 1e-2);  // volts, against outputs of several volts
}
