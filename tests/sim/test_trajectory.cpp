// Trajectories: analytic IK/derivatives against finite differences, reach check, ramp,
// joint sinusoid.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "snarc/plant/kinematics2.hpp"
#include "snarc/sim/trajectory.hpp"

using namespace snarc::plant;
using namespace snarc::sim;

namespace {
// Central difference of the joint reference q (or qd) at t.
Reference<2> fd_ref(const InfinityPath& p, double t, double h) {
  Reference<2> a, b, out;
  EXPECT_TRUE(p.joint(t - h, a));
  EXPECT_TRUE(p.joint(t + h, b));
  for (std::size_t i = 0; i < 2; ++i) {
    out.q[i] = (b.q[i] - a.q[i]) / (2 * h);
    out.qd[i] = (b.qd[i] - a.qd[i]) / (2 * h);
  }
  return out;
}
}  // namespace

// FK of the IK solution reproduces the path, on both elbow branches.
TEST(Trajectory, IkRoundTripAlongPath) {
  for (Elbow e : {Elbow::Up, Elbow::Down}) {
    InfinityPathParams pp;
    pp.elbow = e;
    const InfinityPath path(pp);
    for (int k = 0; k <= 200; ++k) {
      const double t = 2 * std::numbers::pi * k / 200.0;
      Reference<2> r;
      ASSERT_TRUE(path.joint(t, r));
      const Vec<2> p = fk2(pp.l1, pp.l2, r.q);
      const TaskReference tr = path.task(t);
      EXPECT_NEAR(p[0], tr.p[0], 1e-12);
      EXPECT_NEAR(p[1], tr.p[1], 1e-12);
      if (e == Elbow::Up) {
        EXPECT_LE(r.q[1], 0.0);
      } else {
        EXPECT_GE(r.q[1], 0.0);
      }
    }
  }
}

// qd and qdd agree with central differences of q and qd; task pd, pdd likewise.
TEST(Trajectory, AnalyticDerivativesMatchFiniteDifferences) {
  for (double ramp : {0.0, 3.0}) {
    InfinityPathParams pp;
    pp.t_ramp = ramp;
    const InfinityPath path(pp);
    const double h = 1e-5;
    for (int k = 1; k < 100; ++k) {
      const double t = 0.1 * k;
      Reference<2> r;
      ASSERT_TRUE(path.joint(t, r));
      const Reference<2> d = fd_ref(path, t, h);
      const TaskReference a = path.task(t - h), b = path.task(t + h), c = path.task(t);
      for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_NEAR(r.qd[i], d.q[i], 1e-7) << "t=" << t;
        EXPECT_NEAR(r.qdd[i], d.qd[i], 1e-6) << "t=" << t;
        EXPECT_NEAR(c.pd[i], (b.p[i] - a.p[i]) / (2 * h), 1e-8);
        EXPECT_NEAR(c.pdd[i], (b.pd[i] - a.pd[i]) / (2 * h), 1e-8);
      }
    }
  }
}

// The default path fits the default arm; a too-wide one fails and names the time.
TEST(Trajectory, ReachCheck) {
  EXPECT_TRUE(InfinityPath{}.check().ok);
  InfinityPathParams pp;
  pp.cx = 0.80;  // x up to 1.05 m > l1 + l2
  const PathCheck c = InfinityPath(pp).check();
  EXPECT_FALSE(c.ok);
  EXPECT_STREQ(c.why, "reach");
  EXPECT_GT(c.t_fail, 0.0);
  EXPECT_LT(c.t_fail, std::numbers::pi / 2 + 1e-3);
  pp = {};
  pp.omega = -1.0;
  EXPECT_STREQ(InfinityPath(pp).check().why, "params");
}

// With a ramp the path starts at rest at its centre and reaches full speed after t_ramp.
TEST(Trajectory, SmoothStart) {
  InfinityPathParams pp;
  pp.t_ramp = 2.0;
  const InfinityPath path(pp);
  const TaskReference t0 = path.task(0.0);
  EXPECT_DOUBLE_EQ(t0.p[0], pp.cx);
  EXPECT_DOUBLE_EQ(t0.pd[0], 0.0);
  EXPECT_DOUBLE_EQ(t0.pd[1], 0.0);
  EXPECT_DOUBLE_EQ(t0.pdd[1], 0.0);
  double phi, dphi, ddphi;
  path.warp(2.0, phi, dphi, ddphi);
  EXPECT_DOUBLE_EQ(dphi, 1.0);
  path.warp(2.0 - 1e-9, phi, dphi, ddphi);
  EXPECT_NEAR(phi, 1.0, 1e-8);
  EXPECT_NEAR(dphi, 1.0, 1e-8);
  EXPECT_NEAR(ddphi, 0.0, 1e-8);
}

// The joint sinusoid's derivatives are exact.
TEST(Trajectory, JointSinusoid) {
  JointSinusoidParams<3> p;
  p.offset = {0.1, -0.2, 0.3};
  p.amp = {0.5, 0.4, 0.0};
  p.omega = {1.0, 2.0, 3.0};
  p.phase = {0.0, 0.5, 1.0};
  ASSERT_TRUE(p.validate().ok);
  const JointSinusoid<3> s(p);
  const auto r = s(0.7);
  EXPECT_DOUBLE_EQ(r.q[0], 0.1 + 0.5 * std::sin(0.7));
  EXPECT_DOUBLE_EQ(r.qd[1], 0.4 * 2.0 * std::cos(1.4 + 0.5));
  EXPECT_DOUBLE_EQ(r.qdd[1], -0.4 * 4.0 * std::sin(1.4 + 0.5));
  EXPECT_DOUBLE_EQ(r.q[2], 0.3);
}
