// Rigid 2-link arm: M SPD, dM/dt - 2C skew, G = dV/dq, J and Jdot vs finite differences,
// FK/IK round trip, parameter validation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "snarc/plant/arm2.hpp"
#include "snarc/plant/kinematics2.hpp"
#include "snarc/plant/rng.hpp"

using namespace snarc::plant;

namespace {
Vec<2> random_vec(Rng& rng, double scale) {
  return {scale * (2 * rng.uniform() - 1), scale * (2 * rng.uniform() - 1)};
}
}  // namespace

// M symmetric with positive leading minors over random q.
TEST(Arm2, InertiaSymmetricPositiveDefinite) {
  Rng rng(11);
  const Scara2 arm;
  for (int k = 0; k < 1000; ++k) {
    const Mat<2> M = arm.M(random_vec(rng, 2 * std::numbers::pi));
    EXPECT_EQ(M[0][1], M[1][0]);
    EXPECT_GT(M[0][0], 0.0);
    EXPECT_GT(M[0][0] * M[1][1] - M[0][1] * M[1][0], 0.0);
  }
}

// The combined dynamics() agrees with M, C qd and G computed apart.
TEST(Arm2, CombinedDynamicsMatchesTheParts) {
  Rng rng(12);
  const Vertical2 arm;
  for (int k = 0; k < 1000; ++k) {
    const Vec<2> q = random_vec(rng, 2 * std::numbers::pi), qd = random_vec(rng, 5.0);
    Mat<2> m{};
    Vec<2> cqd{}, g{};
    arm.dynamics(q, qd, m, cqd, g);
    const Mat<2> m_ref = arm.M(q);
    const Vec<2> cqd_ref = mul2(arm.C(q, qd), qd), g_ref = arm.G(q);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(cqd[i], cqd_ref[i], 1e-12 * (1 + std::fabs(cqd_ref[i])));
      EXPECT_EQ(g[i], g_ref[i]);
      for (int j = 0; j < 2; ++j) EXPECT_NEAR(m[i][j], m_ref[i][j], 1e-15);
    }
  }
}

// dM/dt (central difference along qd) - 2C is skew-symmetric.
TEST(Arm2, MdotMinus2CSkew) {
  Rng rng(12);
  const Vertical2 arm;
  const double h = 1e-6;
  for (int k = 0; k < 200; ++k) {
    const Vec<2> q = random_vec(rng, 3.0), qd = random_vec(rng, 2.0);
    const Mat<2> Mp = arm.M({q[0] + h * qd[0], q[1] + h * qd[1]});
    const Mat<2> Mm = arm.M({q[0] - h * qd[0], q[1] - h * qd[1]});
    const Mat<2> C = arm.C(q, qd);
    Mat<2> S{};
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t j = 0; j < 2; ++j) S[i][j] = (Mp[i][j] - Mm[i][j]) / (2 * h) - 2 * C[i][j];
    EXPECT_NEAR(S[0][0], 0.0, 1e-8);
    EXPECT_NEAR(S[1][1], 0.0, 1e-8);
    EXPECT_NEAR(S[0][1] + S[1][0], 0.0, 1e-8);
  }
}

// G is the gradient of V (Vertical2) and zero for Scara2.
TEST(Arm2, GravityIsGradientOfPotential) {
  Rng rng(13);
  const Vertical2 arm;
  const Scara2 flat;
  const double h = 1e-6;
  for (int k = 0; k < 100; ++k) {
    const Vec<2> q = random_vec(rng, 3.0);
    const Vec<2> g = arm.G(q);
    EXPECT_NEAR(g[0], (arm.potential({q[0] + h, q[1]}) - arm.potential({q[0] - h, q[1]})) / (2 * h), 1e-6);
    EXPECT_NEAR(g[1], (arm.potential({q[0], q[1] + h}) - arm.potential({q[0], q[1] - h})) / (2 * h), 1e-6);
    EXPECT_EQ(flat.G(q)[0], 0.0);
    EXPECT_EQ(flat.potential(q), 0.0);
  }
}

// J = dp/dq and Jdot = dJ/dt by central differences.
TEST(Arm2, JacobianAndDerivative) {
  Rng rng(14);
  const Scara2 arm;
  const double h = 1e-6;
  for (int k = 0; k < 200; ++k) {
    const Vec<2> q = random_vec(rng, 3.0), qd = random_vec(rng, 2.0);
    const Mat<2> J = arm.J(q);
    for (std::size_t j = 0; j < 2; ++j) {
      Vec<2> qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const Vec<2> pp = arm.p(qp), pm = arm.p(qm);
      for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(J[i][j], (pp[i] - pm[i]) / (2 * h), 1e-8);
    }
    const Mat<2> Jp = arm.J({q[0] + h * qd[0], q[1] + h * qd[1]});
    const Mat<2> Jm = arm.J({q[0] - h * qd[0], q[1] - h * qd[1]});
    const Mat<2> Jd = arm.Jdot(q, qd);
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t j = 0; j < 2; ++j)
        EXPECT_NEAR(Jd[i][j], (Jp[i][j] - Jm[i][j]) / (2 * h), 1e-8);
  }
}

// IK(FK(q)) = q on the branch that matches the sign of q2; unreachable points are refused.
TEST(Arm2, ForwardInverseRoundTrip) {
  Rng rng(15);
  const Arm2Params p;
  for (int k = 0; k < 500; ++k) {
    Vec<2> q = {std::numbers::pi * (2 * rng.uniform() - 1), 0.05 + 3.0 * rng.uniform()};
    if (rng.uniform() < 0.5) q[1] = -q[1];
    Vec<2> qi{};
    ASSERT_TRUE(ik2(p.l1, p.l2, fk2(p.l1, p.l2, q), q[1] < 0 ? Elbow::Up : Elbow::Down, qi));
    EXPECT_NEAR(std::remainder(qi[0] - q[0], 2 * std::numbers::pi), 0.0, 1e-9);
    EXPECT_NEAR(qi[1], q[1], 1e-7);
  }
  Vec<2> qi{};
  EXPECT_FALSE(ik2(p.l1, p.l2, {1.0, 0.0}, Elbow::Up, qi));
  EXPECT_FALSE(ik2(p.l1, p.l2, {0.01, 0.0}, Elbow::Up, qi));
}

// validate() names the first bad field.
TEST(Arm2, Validate) {
  EXPECT_TRUE(Arm2Params{}.validate().ok);
  Arm2Params p;
  p.lc2 = 0.5;
  EXPECT_STREQ(p.validate().field, "lc2");
  p = {};
  p.m1 = std::nan("");
  EXPECT_STREQ(p.validate().field, "m1");
}
