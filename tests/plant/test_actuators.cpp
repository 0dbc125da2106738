// Actuator and sensor models: rng, PWM, encoder, DC motor, friction, disturbance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "snarc/plant/dc_motor.hpp"
#include "snarc/plant/disturbance.hpp"
#include "snarc/plant/encoder.hpp"
#include "snarc/plant/friction.hpp"
#include "snarc/plant/pwm.hpp"
#include "snarc/plant/rng.hpp"

using namespace snarc::plant;

// splitmix64 reference values (Vigna's splitmix64.c, seed 0) and stream determinism.
TEST(Rng, ReferenceValuesAndDeterminism) {
  std::uint64_t s = 0;
  EXPECT_EQ(splitmix64(s), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64(s), 0x6E789E6AA1B965F4ULL);
  Rng a(42), b(42), c(43);
  for (int k = 0; k < 100; ++k) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    EXPECT_NE(x, c.normal());
  }
}

// Normal deviates have mean ~0 and variance ~1; uniforms stay in [0, 1).
TEST(Rng, NormalMoments) {
  Rng r(5);
  double s1 = 0, s2 = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double x = r.normal();
    s1 += x;
    s2 += x * x;
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  EXPECT_NEAR(s1 / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.01);
}

// 13-bit PWM over +/-24 V: hand-computed duties, rounding, saturation, NaN.
TEST(Pwm, HandComputedCases) {
  const PwmParams p;
  ASSERT_EQ(p.max_count(), 4095);
  EXPECT_EQ(pwm_quantize(p, 0.0).duty, 0);
  EXPECT_EQ(pwm_quantize(p, 12.0).duty, 2048);   // 2047.5 rounds away from zero
  EXPECT_EQ(pwm_quantize(p, -12.0).duty, -2048);
  EXPECT_EQ(pwm_quantize(p, 24.0).duty, 4095);
  EXPECT_EQ(pwm_quantize(p, 100.0).duty, 4095);
  EXPECT_EQ(pwm_quantize(p, -100.0).duty, -4095);
  EXPECT_EQ(pwm_quantize(p, 1.0).duty, 171);     // 170.625
  EXPECT_EQ(pwm_quantize(p, 0.002).duty, 0);     // 0.34125
  EXPECT_EQ(pwm_quantize(p, std::nan("")).duty, 0);
  EXPECT_DOUBLE_EQ(pwm_quantize(p, 1.0).voltage, 171.0 * 24.0 / 4095.0);
  EXPECT_DOUBLE_EQ(pwm_quantize(p, 30.0).voltage, 24.0);
  PwmParams bad;
  bad.bits = 1;
  EXPECT_STREQ(bad.validate().field, "bits");
}

// Encoder counts floor(q cpr / 2 pi) on hand-computed cases; noise is seeded.
TEST(Encoder, QuantizationAndNoise) {
  EncoderParams p;
  p.counts_per_rev = 4000.0;
  const Encoder e(p);
  const double step = 2 * std::numbers::pi / 4000.0;
  EXPECT_EQ(e.count(0.0), 0);
  EXPECT_EQ(e.count(0.5 * step), 0);
  EXPECT_EQ(e.count(1.5 * step), 1);
  EXPECT_EQ(e.count(-0.5 * step), -1);
  EXPECT_EQ(e.count(1000.5 * step), 1000);       // quarter turn
  EXPECT_EQ(e.count(-3.7 * step), -4);
  EXPECT_EQ(e.count(2 * std::numbers::pi + 0.5 * step), 4000);
  Encoder e2(p);
  EXPECT_DOUBLE_EQ(e2.measure(10.5 * step), 10 * step);
  EXPECT_DOUBLE_EQ(encoder_cpr(500, 80), 160000.0);
  p.noise_std = 1e-3;
  Encoder n1(p), n2(p);
  double d = 0;
  for (int k = 0; k < 10; ++k) {
    const double a = n1.measure(0.3);
    EXPECT_EQ(a, n2.measure(0.3));
    d += std::fabs(a - e.angle(e.count(0.3)));
  }
  EXPECT_GT(d, 0.0);
  n1.reset();
  n2.reset();
  EXPECT_EQ(n1.measure(0.1), n2.measure(0.1));
  p.counts_per_rev = 100.5;
  EXPECT_STREQ(p.validate().field, "counts_per_rev");
}

// Motor relations on hand-computed values.
TEST(DcMotor, Relations) {
  DcMotorParams m;
  m.Kt = 0.1;
  m.Kb = 0.1;
  m.R = 2.0;
  m.n = 50;
  m.eta = 0.8;
  m.Jm = 1e-5;
  m.bm = 2e-5;
  ASSERT_TRUE(m.validate().ok);
  EXPECT_DOUBLE_EQ(reflected_inertia(m), 2500 * 1e-5);
  EXPECT_DOUBLE_EQ(reflected_damping(m), 2500 * 2e-5);
  EXPECT_DOUBLE_EQ(back_emf(m, 2.0), 10.0);
  EXPECT_DOUBLE_EQ(current_quasi_static(m, 12.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(link_torque(m, 1.0), 4.0);
  EXPECT_NEAR(voltage_for_torque(m, 4.0, 2.0), 12.0, 1e-12);
  EXPECT_EQ(clamp_voltage(m, 30.0), 24.0);
  EXPECT_EQ(clamp_voltage(m, -30.0), -24.0);
  EXPECT_EQ(clamp_voltage(m, std::nan("")), 0.0);
  m.Lm = 1e-3;
  EXPECT_DOUBLE_EQ(current_rate(m, 12.0, 0.5, 2.0), 1000.0);
  m.eta = 1.5;
  EXPECT_STREQ(m.validate().field, "eta");
}

// Friction laws and the stick/slip solve.
TEST(Friction, LawsAndStickSlip) {
  FrictionParams p;
  p.Fc = 1.0;
  p.Fs = 1.5;
  p.v_stribeck = 0.1;
  EXPECT_DOUBLE_EQ(friction_level(p, 0.0), 1.5);
  EXPECT_NEAR(friction_level(p, 10.0), 1.0, 1e-12);
  EXPECT_NEAR(friction_smooth(p, 10.0), 1.0, 1e-12);
  EXPECT_NEAR(friction_smooth(p, -10.0), -1.0, 1e-12);
  const Mat<2> M{{{2.0, 0.5}, {0.5, 1.0}}};
  std::array<FrictionParams, 2> fr{p, p};
  fr[0].model = fr[1].model = FrictionModel::Stiction;
  fr[0].stick_relax_time = fr[1].stick_relax_time = 0.0;
  Vec<2> qdd{}, f{};
  // Both at rest with small pushes: both stick, friction balances the push.
  ASSERT_TRUE(solve_with_friction(M, {1.0, -0.4}, {0.0, 0.0}, fr, qdd, f));
  EXPECT_EQ(qdd[0], 0.0);
  EXPECT_EQ(qdd[1], 0.0);
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  EXPECT_DOUBLE_EQ(f[1], -0.4);
  // Joint 0 pushed above Fs: it slips with the break-away level, joint 1 stays stuck.
  ASSERT_TRUE(solve_with_friction(M, {3.0, 0.0}, {0.0, 0.0}, fr, qdd, f));
  EXPECT_DOUBLE_EQ(f[0], 1.5);
  EXPECT_EQ(qdd[1], 0.0);
  EXPECT_NEAR(qdd[0], 1.5 / 2.0, 1e-12);
  EXPECT_NEAR(f[1], -0.5 * qdd[0], 1e-12);
  // Moving joints: kinetic friction opposes the velocity.
  ASSERT_TRUE(solve_with_friction(M, {0.0, 0.0}, {1.0, -1.0}, fr, qdd, f));
  EXPECT_NEAR(f[0], friction_level(p, 1.0), 1e-12);
  EXPECT_NEAR(f[1], -friction_level(p, 1.0), 1e-12);
  FrictionParams bad = p;
  bad.Fs = 0.5;
  EXPECT_STREQ(bad.validate().field, "Fs");
}

// Disturbance terms add up, the random part is deterministic per seed and has the set rms.
TEST(Disturbance, TermsAndDeterminism) {
  DisturbanceParams p;
  p.sin_amp = 2.0;
  p.sin_omega = 3.0;
  p.sin_phase = 0.5;
  p.step_value = 1.0;
  p.step_time = 1.0;
  const Disturbance d(p);
  EXPECT_DOUBLE_EQ(d(0.5), 2.0 * std::sin(2.0));
  EXPECT_DOUBLE_EQ(d(1.0), 2.0 * std::sin(3.5) + 1.0);
  DisturbanceParams r;
  r.rand_std = 0.3;
  r.rand_cutoff = 5.0;
  r.rand_terms = 32;
  r.seed = 99;
  ASSERT_TRUE(r.validate().ok);
  const Disturbance a(r), b(r);
  r.seed = 100;
  const Disturbance c(r);
  double sq = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double t = 1e-3 * k;
    EXPECT_EQ(a(t), b(t));
    sq += a(t) * a(t);
  }
  EXPECT_NE(a(0.123), c(0.123));
  EXPECT_NEAR(std::sqrt(sq / n), 0.3, 0.03);
  EXPECT_EQ(Disturbance(DisturbanceParams{})(3.0), 0.0);
  r.rand_terms = 0;
  EXPECT_STREQ(r.validate().field, "rand_terms");
}
