// Velocity observer (15)-(16) alone, fed a known smooth q(t): z and qhat_dot - qd converge to
// a small bound that shrinks as k_d grows.
#include "snarc/core/observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

using snarc::core::ObserverState;
using snarc::core::Saturation;
using snarc::core::SaturationKind;
using snarc::core::Vec;

namespace {
struct Errors {
  double z_max = 0, v_max = 0;  // over the last 2 s of a 10 s run
};

// Runs the observer at 1 kHz on q = 0.8 sin(1.3 t) + 0.2 sin(3 t) with q_d a different signal.
Errors run(double kd) {
  const std::array<Saturation<double>, 1> sat{Saturation<double>{SaturationKind::LinearTanh, 0.2, 0.1}};
  const Vec<double, 1> lambda{30.0};
  ObserverState<double, 1> st;
  auto q = [](double t) { return 0.8 * std::sin(1.3 * t) + 0.2 * std::sin(3 * t); };
  auto qd = [](double t) { return 1.04 * std::cos(1.3 * t) + 0.6 * std::cos(3 * t); };
  auto qd_des = [](double t) { return 0.7 * std::cos(t); };
  snarc::core::observer_reset(st, Vec<double, 1>{q(0)});
  const double ts = 1e-4;
  Errors e;
  for (int k = 0; k < 100000; ++k) {
    const double t = k * ts;
    const auto o = snarc::core::observer_output(st, Vec<double, 1>{q(t)}, Vec<double, 1>{qd_des(t)}, lambda,
                                                  Vec<double, 1>{kd}, sat);
    if (t >= 8.0) {
      e.z_max = std::max(e.z_max, std::abs(o.z[0]));
      e.v_max = std::max(e.v_max, std::abs(o.q_hat_dot[0] - qd(t)));
    }
    snarc::core::observer_advance(st, o, ts);
  }
  return e;
}
}  // namespace

TEST(Observer, InitialConditions) {
  ObserverState<double, 2> st;
  st.integral = {3, 4};
  snarc::core::observer_reset(st, Vec<double, 2>{0.1, -0.2});
  EXPECT_EQ(st.q_hat, (Vec<double, 2>{0.1, -0.2}));
  EXPECT_EQ(st.integral, (Vec<double, 2>{0, 0}));
  // z(0) = 0, so qhat_dot(0) = qd_d(0).
  const std::array<Saturation<double>, 2> sat{};
  const auto o = snarc::core::observer_output(st, Vec<double, 2>{0.1, -0.2}, Vec<double, 2>{1.0, 2.0},
                                              Vec<double, 2>{10, 10}, Vec<double, 2>{5, 5}, sat);
  EXPECT_EQ(o.z, (Vec<double, 2>{0, 0}));
  EXPECT_EQ(o.q_hat_dot, (Vec<double, 2>{1.0, 2.0}));
}

TEST(Observer, ErrorsConvergeAndShrinkAsKdGrows) {
  const Errors e10 = run(10.0), e40 = run(40.0), e160 = run(160.0);
  // Small bounds: linear theory gives |z| <= max|q'' - qd_d''| / (k_d Lambda), with
  // max|q'' - qd_d''| <= 1.352 + 1.8 + 0.7 < 3.9 rad/s^2 here.
  for (auto [e, kd] : {std::pair{e10, 10.0}, std::pair{e40, 40.0}, std::pair{e160, 160.0}}) {
    EXPECT_LT(e.z_max, 3.9 / (kd * 30.0)) << kd;
  }
  EXPECT_LT(e10.v_max, 0.2);
  // Shrinking with k_d: linear theory gives |z| ~ |q'' - qd_d''| / (k_d Lambda).
  EXPECT_LT(e40.z_max, 0.5 * e10.z_max);
  EXPECT_LT(e160.z_max, 0.5 * e40.z_max);
  EXPECT_LT(e40.v_max, 0.7 * e10.v_max);
  EXPECT_LT(e160.v_max, 0.7 * e40.v_max);
}

// The two starts of the integral (16): as written, the estimate at the first sample is the
// desired velocity; with the paper's initial values (after (16)) it is 0 for an arm at rest.
TEST(Observer, StartRules) {
  const std::array<Saturation<double>, 2> sat{Saturation<double>{SaturationKind::LinearTanh, 0.1, 0.05},
                                              Saturation<double>{SaturationKind::Tanh, 0.1, 0.05}};
  const Vec<double, 2> lambda{20.0, 42.0}, q0{0.3, -0.4}, qd_d0{1.10, -0.71};
  const Vec<double, 2> kd{30.0, 45.0};
  ObserverState<double, 2> a, b;
  snarc::core::observer_reset(a, q0, qd_d0, lambda, kd, snarc::core::ObserverStart::IntegralZero);
  snarc::core::observer_reset(b, q0, qd_d0, lambda, kd, snarc::core::ObserverStart::EstimateAtRest);
  const auto oa = snarc::core::observer_output(a, q0, qd_d0, lambda, kd, sat);
  const auto ob = snarc::core::observer_output(b, q0, qd_d0, lambda, kd, sat);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.integral[i], 0.0);
    EXPECT_DOUBLE_EQ(b.integral[i], -qd_d0[i] / (kd[i] * lambda[i]));
    EXPECT_DOUBLE_EQ(oa.q_hat_dot[i], qd_d0[i]);
    EXPECT_NEAR(ob.q_hat_dot_o[i], 0.0, 1e-15);  // = -(Lambda s(z(0)) + k_d z(0)) with z(0) = 0
    EXPECT_NEAR(ob.q_hat_dot[i], 0.0, 1e-15);
  }
}

// K_d = diag(k_d,i): the joints of (15)-(16) are decoupled, so a 3-joint observer with a
// different k_d per joint is, bit for bit, three 1-joint observers with the scalar k_d,i.
TEST(Observer, PerJointGainIsScalarObserverPerJoint) {
  const std::array<Saturation<double>, 3> sat{Saturation<double>{SaturationKind::LinearTanh, 0.2, 0.1},
                                              Saturation<double>{SaturationKind::Tanh, 0.1, 0.05},
                                              Saturation<double>{SaturationKind::LinearTanh, 0.05, 0.02}};
  const Vec<double, 3> lambda{30.0, 20.0, 45.0}, kd{10.0, 35.0, 120.0};
  auto q = [](std::size_t i, double t) { return 0.3 * static_cast<double>(i + 1) * std::sin((1.1 + 0.4 * static_cast<double>(i)) * t); };
  auto qd_des = [](std::size_t i, double t) { return 0.5 * std::cos(t + static_cast<double>(i)); };
  for (auto start : {snarc::core::ObserverStart::IntegralZero, snarc::core::ObserverStart::EstimateAtRest}) {
    ObserverState<double, 3> all;
    std::array<ObserverState<double, 1>, 3> one;
    snarc::core::observer_reset(all, Vec<double, 3>{q(0, 0), q(1, 0), q(2, 0)},
                                Vec<double, 3>{qd_des(0, 0), qd_des(1, 0), qd_des(2, 0)}, lambda, kd, start);
    for (std::size_t i = 0; i < 3; ++i)
      snarc::core::observer_reset(one[i], Vec<double, 1>{q(i, 0)}, Vec<double, 1>{qd_des(i, 0)},
                                  Vec<double, 1>{lambda[i]}, Vec<double, 1>{kd[i]}, start);
    const double ts = 1e-3;
    for (int k = 0; k < 3000; ++k) {
      const double t = k * ts;
      const auto o = snarc::core::observer_output(all, Vec<double, 3>{q(0, t), q(1, t), q(2, t)},
                                                  Vec<double, 3>{qd_des(0, t), qd_des(1, t), qd_des(2, t)}, lambda, kd, sat);
      for (std::size_t i = 0; i < 3; ++i) {
        const auto oi = snarc::core::observer_output(one[i], Vec<double, 1>{q(i, t)}, Vec<double, 1>{qd_des(i, t)},
                                                     Vec<double, 1>{lambda[i]}, Vec<double, 1>{kd[i]},
                                                     std::array<Saturation<double>, 1>{sat[i]});
        ASSERT_EQ(o.q_hat_dot[i], oi.q_hat_dot[0]) << "joint " << i << " step " << k;
        ASSERT_EQ(o.q_hat_dot_o[i], oi.q_hat_dot_o[0]) << "joint " << i << " step " << k;
        snarc::core::observer_advance(one[i], oi, ts);
      }
      snarc::core::observer_advance(all, o, ts);
      for (std::size_t i = 0; i < 3; ++i) ASSERT_EQ(all.q_hat[i], one[i].q_hat[0]) << "joint " << i << " step " << k;
    }
  }
}
