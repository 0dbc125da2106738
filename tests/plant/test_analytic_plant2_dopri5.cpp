// AnalyticPlant2 with the error-controlled Dormand-Prince 5(4) integrator: accuracy against a
// fine RK4 reference, the error falling with the tolerance, energy, the torque quadrature,
// discontinuous friction, the step limit and parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "snarc/plant/analytic_plant2.hpp"

using namespace snarc::plant;

namespace {

constexpr double kTs = 1e-3;  // the advance interval: one controller sample, s

// A voltage that changes every sample, as a controller's does (V).
Vec<2> voltage(double t) { return {10.0 * std::sin(3.0 * t) + 2.0, 8.0 * std::cos(5.0 * t)}; }

AnalyticPlant2Params dopri5(double tolerance, double h_max = kTs) {
  AnalyticPlant2Params p;
  p.integrator = Integrator::Dopri5;
  p.tolerance = tolerance;
  p.h_int = h_max;
  return p;
}

AnalyticPlant2Params rk4(double h) {
  AnalyticPlant2Params p;
  p.h_int = h;
  return p;
}

struct Gap {
  double max_dq = 0;       // max over samples of |q - q_ref|, rad
  double max_dtau = 0;     // max over samples of |applied torque - reference|, N m
  double mean_steps = 0;   // trial steps per sample
  bool ok = true;
};

// The same voltage sequence through two plants for `seconds`, compared at every sample.
Gap compare(AnalyticPlant2Params a, AnalyticPlant2Params ref, double seconds) {
  AnalyticPlant2 pa(a), pr(ref);
  pa.reset({0.2, -0.4}, {0.0, 0.0});
  pr.reset({0.2, -0.4}, {0.0, 0.0});
  Gap r;
  const long n = std::lround(seconds / kTs);
  long steps = 0;
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * kTs;
    pa.advance(t, kTs, voltage(t));
    pr.advance(t, kTs, voltage(t));
    if (pa.last_status() != PlantStatus::Ok || pr.last_status() != PlantStatus::Ok) {
      r.ok = false;
      return r;
    }
    steps += pa.last_steps();
    for (std::size_t j = 0; j < 2; ++j) {
      r.max_dq = std::fmax(r.max_dq, std::fabs(pa.q()[j] - pr.q()[j]));
      r.max_dtau = std::fmax(r.max_dtau, std::fabs(pa.applied_torque()[j] - pr.applied_torque()[j]));
    }
  }
  r.mean_steps = static_cast<double>(steps) / static_cast<double>(n);
  return r;
}

}  // namespace

// At the shipped tolerance (1e-10, steps up to one sample) the trajectory and the mean torque
// agree with RK4 at 1e-5 s; a looser tolerance is visibly worse, so the test tells them apart.
TEST(AnalyticPlant2Dopri5, MatchesFineRk4AndTracksTolerance) {
  const Gap tight = compare(dopri5(1e-10), rk4(1e-5), 3.0);
  const Gap loose = compare(dopri5(1e-5), rk4(1e-5), 3.0);
  ASSERT_TRUE(tight.ok);
  ASSERT_TRUE(loose.ok);
  std::printf("dopri5 1e-10: max |dq| %.3g rad, |dtau| %.3g N m, %.2f steps/sample; 1e-5: %.3g rad, %.2f\n",
              tight.max_dq, tight.max_dtau, tight.mean_steps, loose.max_dq, loose.mean_steps);
  EXPECT_LE(tight.max_dq, 1e-10);
  EXPECT_LE(tight.max_dtau, 1e-7);
  EXPECT_GT(loose.max_dq, 10.0 * tight.max_dq);
  EXPECT_LT(loose.mean_steps, tight.mean_steps);
  // It integrates with few steps: each costs 6 new right-hand sides, RK4 at 1e-4 s costs 40.
  EXPECT_LE(tight.mean_steps, 4.0);
}

// Unforced conservative arm: the energy stays constant to the tolerance's order over 5 s.
TEST(AnalyticPlant2Dopri5, EnergyConserved) {
  AnalyticPlant2Params p = dopri5(1e-10);
  p.arm = ArmKind::Vertical2;
  p.D = {0.0, 0.0};
  p.motors_enabled = false;
  for (auto& f : p.friction) f.model = FrictionModel::None;
  AnalyticPlant2 plant(p);
  plant.reset({0.3, -0.5}, {2.0, -3.0});
  const double e0 = plant.energy();
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    plant.advance(kTs * k, kTs, {0.0, 0.0});
    ASSERT_EQ(plant.last_status(), PlantStatus::Ok);
    worst = std::fmax(worst, std::fabs(plant.energy() - e0));
  }
  EXPECT_LT(worst, 1e-7 * std::fabs(e0));
  EXPECT_GT(std::fabs(plant.q()[0] - 0.3), 0.1);  // it did move
}

// Karnopp stiction (discontinuous at the band edge) and an inductive motor: the step control
// copes without hitting the step limit and stays near the fine RK4 run.
TEST(AnalyticPlant2Dopri5, DiscontinuousFrictionAndInductance) {
  AnalyticPlant2Params p = dopri5(1e-10), ref = rk4(1e-5);
  for (auto* q : {&p, &ref}) {
    for (auto& f : q->friction) {
      f.model = FrictionModel::Stiction;
      f.Fc = 0.5;
      f.Fs = 0.7;
    }
    q->motor[1].Lm = 1e-3;  // electrical pole R / Lm = 2000 1/s
  }
  const Gap r = compare(p, ref, 3.0);
  ASSERT_TRUE(r.ok);
  std::printf("stiction + Lm: max |dq| %.3g rad, %.2f steps/sample\n", r.max_dq, r.mean_steps);
  EXPECT_LE(r.max_dq, 1e-6);
}

// More trial steps than max_steps in one advance: StepLimit, and the state is unchanged.
TEST(AnalyticPlant2Dopri5, StepLimitLeavesStateUnchanged) {
  AnalyticPlant2Params p = dopri5(1e-14);
  p.max_steps = 2;
  AnalyticPlant2 plant(p);
  plant.reset({0.2, -0.4}, {1.0, 0.0});
  plant.advance(0.0, kTs, {20.0, -20.0});
  EXPECT_EQ(plant.last_status(), PlantStatus::StepLimit);
  EXPECT_EQ(plant.q()[0], 0.2);
  EXPECT_EQ(plant.qd()[0], 1.0);
  EXPECT_NE(std::string(plant.last_failure()).find("max_steps"), std::string::npos);
  // The same plant with room for the steps advances.
  p.max_steps = 1000;
  AnalyticPlant2 ok(p);
  ok.reset({0.2, -0.4}, {1.0, 0.0});
  ok.advance(0.0, kTs, {20.0, -20.0});
  EXPECT_EQ(ok.last_status(), PlantStatus::Ok);
  EXPECT_GT(ok.last_steps(), 2);
}

// Two copies advanced alike stay bit-identical (the carried step size is part of the state).
TEST(AnalyticPlant2Dopri5, CopiesStayIdentical) {
  AnalyticPlant2 a(dopri5(1e-9));
  a.reset({0.1, 0.2}, {0.0, 0.0});
  for (int k = 0; k < 100; ++k) a.advance(kTs * k, kTs, voltage(kTs * k));
  AnalyticPlant2 b = a;
  for (int k = 100; k < 600; ++k) {
    a.advance(kTs * k, kTs, voltage(kTs * k));
    b.advance(kTs * k, kTs, voltage(kTs * k));
  }
  EXPECT_EQ(a.q()[0], b.q()[0]);
  EXPECT_EQ(a.qd()[1], b.qd()[1]);
}

// Out-of-range integrator settings fail validate() naming the field.
TEST(AnalyticPlant2Dopri5, ValidatesSettings) {
  for (double tol : {0.0, 1e-15, 0.1, std::nan("")}) {
    AnalyticPlant2Params p = dopri5(tol);
    const Validation v = p.validate();
    EXPECT_FALSE(v) << tol;
    EXPECT_STREQ(v.field, "tolerance") << tol;
    EXPECT_EQ(AnalyticPlant2(p).status(), PlantStatus::InvalidParams);
  }
  AnalyticPlant2Params p = dopri5(1e-10);
  p.max_steps = 0;
  EXPECT_STREQ(p.validate().field, "max_steps");
  EXPECT_TRUE(dopri5(1e-14).validate());
  EXPECT_TRUE(dopri5(1e-2).validate());
}
