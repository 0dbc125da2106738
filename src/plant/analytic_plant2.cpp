// AnalyticPlant2: composition of the closed-form parts and the RK4 / Dopri5 integrators.
#include "snarc/plant/analytic_plant2.hpp"

#include <algorithm>
#include <cmath>

namespace snarc::plant {

namespace {
bool finite2(const Vec<2>& v) { return std::isfinite(v[0]) && std::isfinite(v[1]); }
Validation in_part(Validation v, const char* part, int index) {
  v.part = part;
  v.index = index;
  return v;
}
}  // namespace

// Fixed messages for logs.
const char* to_string(PlantStatus s) {
  switch (s) {
    case PlantStatus::Ok: return "ok";
    case PlantStatus::InvalidParams: return "plant parameters invalid";
    case PlantStatus::InvalidStep: return "advance step h must be finite and > 0";
    case PlantStatus::StepNotMultiple: return "advance step h is not a multiple of h_int";
    case PlantStatus::NonFiniteInput: return "non-finite input to the plant";
    case PlantStatus::SolveFailed: return "singular inertia or non-finite plant state";
    case PlantStatus::StepLimit:
      return "the error-controlled integrator needed more than max_steps steps in one sample (a stiff or "
             "discontinuous plant: loosen the tolerance or use rk4)";
  }
  return "unknown plant status";
}

// Validate the parts in a fixed order, first failure wins.
Validation AnalyticPlant2Params::validate() const {
  if (auto v = arm_params.validate(); !v) return in_part(v, "arm", -1);
  for (int k = 0; k < 2; ++k) {
    const auto j = static_cast<std::size_t>(k);
    if (!(std::isfinite(D[j]) && D[j] >= 0.0)) return in_part(invalid("D"), "", k);
    if (auto v = friction[j].validate(); !v) return in_part(v, "friction", k);
    if (auto v = motor[j].validate(); !v) return in_part(v, "motor", k);
    if (auto v = disturbance[j].validate(); !v) return in_part(v, "disturbance", k);
  }
  if (!(std::isfinite(h_int) && h_int > 0.0)) return invalid("h_int");
  if (integrator != Integrator::Rk4 && integrator != Integrator::Dopri5) return invalid("integrator");
  if (!(tolerance >= 1e-14 && tolerance <= 1e-2)) return invalid("tolerance");
  if (!(max_steps >= 1)) return invalid("max_steps");
  return {};
}

// Precompute the reflected motor terms and the disturbance tables.
AnalyticPlant2::AnalyticPlant2(const AnalyticPlant2Params& p)
    : p_(p), validation_(p.validate()), arm_(p.arm_params, p.arm) {
  config_ = validation_ ? PlantStatus::Ok : PlantStatus::InvalidParams;
  last_ = config_;
  for (std::size_t k = 0; k < 2; ++k) {
    dist_[k] = Disturbance(p.disturbance[k]);
    jr_[k] = p.motors_enabled ? reflected_inertia(p.motor[k]) : 0.0;
    dtot_[k] = p.D[k] + (p.motors_enabled ? reflected_damping(p.motor[k]) : 0.0);
  }
}

// Rest the currents at their u = 0 value and clear the torque average.
void AnalyticPlant2::reset(const Vec<2>& q0, const Vec<2>& qd0) {
  if (config_ != PlantStatus::Ok) return;
  if (!finite2(q0) || !finite2(qd0)) {
    last_ = PlantStatus::NonFiniteInput;
    return;
  }
  q_ = q0;
  qd_ = qd0;
  const State x{q_, qd_, {0.0, 0.0}};
  for (std::size_t k = 0; k < 2; ++k) i_[k] = joint_current(k, x, {0.0, 0.0});
  tau_avg_ = {0.0, 0.0};
  h_next_ = 0.0;
  last_steps_ = 0;
  last_ = PlantStatus::Ok;
}

// Quasi-static or state current of joint k.
double AnalyticPlant2::joint_current(std::size_t k, const State& x, const Vec<2>& u) const {
  if (!p_.motors_enabled) return 0.0;
  const DcMotorParams& m = p_.motor[k];
  return m.Lm > 0.0 ? x.i[k] : current_quasi_static(m, u[k], x.qd[k]);
}

// Right-hand side: motor torque, bias torques, friction solve, current rates.
bool AnalyticPlant2::deriv(double t, const State& x, const Vec<2>& u, State& dx,
                           Vec<2>& tau) const {
  Mat<2> M{};
  Vec<2> cqd{}, g{};
  arm_.dynamics(x.q, x.qd, M, cqd, g);
  M[0][0] += jr_[0];
  M[1][1] += jr_[1];
  Vec<2> b{};
  for (std::size_t k = 0; k < 2; ++k) {
    const double ik = joint_current(k, x, u);
    tau[k] = p_.motors_enabled ? link_torque(p_.motor[k], ik) : 0.0;
    b[k] = tau[k] - cqd[k] - dtot_[k] * x.qd[k] - g[k] - (dist_[k].active() ? dist_[k](t) : 0.0);
    const DcMotorParams& m = p_.motor[k];
    dx.i[k] = (p_.motors_enabled && m.Lm > 0.0) ? current_rate(m, u[k], x.i[k], x.qd[k]) : 0.0;
  }
  Vec<2> f{};
  dx.q = x.qd;
  return solve_with_friction(M, b, x.qd, p_.friction, dx.qd, f);
}

namespace {
// x + c * k for the plant state.
template <class S>
S axpy(const S& a, double c, const S& k) {
  S r;
  for (std::size_t j = 0; j < 2; ++j) {
    r.q[j] = a.q[j] + c * k.q[j];
    r.qd[j] = a.qd[j] + c * k.qd[j];
    r.i[j] = a.i[j] + c * k.i[j];
  }
  return r;
}
}  // namespace

// Check h and the input, integrate with the chosen method; commit the state only on success.
void AnalyticPlant2::advance(double t, double h, const Vec<2>& u_in) {
  if (config_ != PlantStatus::Ok) return;
  if (!(std::isfinite(h) && h > 0.0)) {
    last_ = PlantStatus::InvalidStep;
    return;
  }
  const double nsub_d = std::round(h / p_.h_int);
  if (nsub_d < 1.0 || std::fabs(nsub_d * p_.h_int - h) > 1e-9 * h) {
    last_ = PlantStatus::StepNotMultiple;
    return;
  }
  if (!std::isfinite(t) || !finite2(u_in)) {
    last_ = PlantStatus::NonFiniteInput;
    return;
  }
  const Vec<2> u{clamp_voltage(p_.motor[0], u_in[0]), clamp_voltage(p_.motor[1], u_in[1])};
  State x{q_, qd_, i_};
  Vec<2> tau{0.0, 0.0};  // mean motor torque over the advance, N m
  const double h_next_before = h_next_;
  const PlantStatus st = p_.integrator == Integrator::Dopri5 ? advance_dopri5(t, h, u, x, tau)
                                                             : advance_rk4(t, h, u, x, tau);
  if (st == PlantStatus::Ok && !(finite2(x.q) && finite2(x.qd) && finite2(x.i))) {
    last_ = PlantStatus::SolveFailed;
  } else {
    last_ = st;
  }
  if (last_ != PlantStatus::Ok) {
    h_next_ = h_next_before;
    return;
  }
  q_ = x.q;
  qd_ = x.qd;
  for (std::size_t k = 0; k < 2; ++k) {
    i_[k] = joint_current(k, x, u);
    tau_avg_[k] = tau[k];
  }
}

// Classic RK4 over round(h / h_int) equal substeps.
PlantStatus AnalyticPlant2::advance_rk4(double t, double h, const Vec<2>& u, State& x,
                                        Vec<2>& tau_avg) {
  const double nsub_d = std::round(h / p_.h_int);
  const long nsub = static_cast<long>(nsub_d);
  const double dt = h / nsub_d;
  Vec<2> tau_sum{0.0, 0.0};
  for (long s = 0; s < nsub; ++s) {
    const double ts = t + static_cast<double>(s) * dt;
    State k1, k2, k3, k4;
    Vec<2> t1, t2, t3, t4;
    bool ok = deriv(ts, x, u, k1, t1);
    ok = ok && deriv(ts + 0.5 * dt, axpy(x, 0.5 * dt, k1), u, k2, t2);
    ok = ok && deriv(ts + 0.5 * dt, axpy(x, 0.5 * dt, k2), u, k3, t3);
    ok = ok && deriv(ts + dt, axpy(x, dt, k3), u, k4, t4);
    if (!ok) return PlantStatus::SolveFailed;
    for (std::size_t j = 0; j < 2; ++j) {
      x.q[j] += dt / 6.0 * (k1.q[j] + 2.0 * k2.q[j] + 2.0 * k3.q[j] + k4.q[j]);
      x.qd[j] += dt / 6.0 * (k1.qd[j] + 2.0 * k2.qd[j] + 2.0 * k3.qd[j] + k4.qd[j]);
      x.i[j] += dt / 6.0 * (k1.i[j] + 2.0 * k2.i[j] + 2.0 * k3.i[j] + k4.i[j]);
      tau_sum[j] += (t1[j] + 2.0 * t2[j] + 2.0 * t3[j] + t4[j]) / 6.0;
    }
  }
  for (std::size_t j = 0; j < 2; ++j) tau_avg[j] = tau_sum[j] / nsub_d;
  last_steps_ = nsub;
  return PlantStatus::Ok;
}

// Dormand-Prince 5(4) with local extrapolation and FSAL (Hairer, Norsett, Wanner, "Solving
// Ordinary Differential Equations I", 2nd ed., Table II.5.2 for the coefficients, (4.10)-(4.13)
// for the error norm and step-size rule with facmax 5, facmin 0.2, safety 0.9). Steps are at
// most h_int and the last one is shortened to end exactly at t + h; the step proposed by the
// last accepted step carries over to the next advance (the input changes there, so the first
// stage is evaluated afresh).
PlantStatus AnalyticPlant2::advance_dopri5(double t, double h, const Vec<2>& u, State& x,
                                           Vec<2>& tau_avg) {
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  // 5th-order weights (= the 7th stage's row; b2 = b7 = 0).
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  // Error weights b - b* (5th minus embedded 4th order).
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  const double h_max = p_.h_int;
  const double t_end = t + h;
  double dt = h_next_ > 0.0 ? std::min(h_next_, h_max) : h_max;
  double tc = t;
  long trials = 0;
  bool rejected = false;      // the previous trial was rejected: no growth on acceptance
  Vec<2> tau_int{0.0, 0.0};   // integral of tau_m, N m s
  bool lm[2];
  int n_err = 4;
  for (std::size_t j = 0; j < 2; ++j) {
    lm[j] = p_.motors_enabled && p_.motor[j].Lm > 0.0;
    if (lm[j]) ++n_err;
  }
  State k1, k2, k3, k4, k5, k6, k7;
  Vec<2> t1, t2, t3, t4, t5, t6, t7;
  if (!deriv(tc, x, u, k1, t1)) return PlantStatus::SolveFailed;
  while (tc < t_end) {
    if (++trials > p_.max_steps) return PlantStatus::StepLimit;
    // The last step ends exactly at t_end (and one within 1e-9 h of it is stretched to it).
    bool last = false;
    const double dt_try = dt;
    if (tc + dt >= t_end - 1e-9 * h) {
      dt = t_end - tc;
      last = true;
    }
    // Stages 2..7; k7 is the derivative at the new point (first stage of the next step).
    State y;
    bool ok = deriv(tc + c2 * dt, axpy(x, a21 * dt, k1), u, k2, t2);
    if (ok) {
      y = axpy(axpy(x, a31 * dt, k1), a32 * dt, k2);
      ok = deriv(tc + c3 * dt, y, u, k3, t3);
    }
    if (ok) {
      y = axpy(axpy(axpy(x, a41 * dt, k1), a42 * dt, k2), a43 * dt, k3);
      ok = deriv(tc + c4 * dt, y, u, k4, t4);
    }
    if (ok) {
      y = axpy(axpy(axpy(axpy(x, a51 * dt, k1), a52 * dt, k2), a53 * dt, k3), a54 * dt, k4);
      ok = deriv(tc + c5 * dt, y, u, k5, t5);
    }
    if (ok) {
      y = axpy(axpy(axpy(axpy(axpy(x, a61 * dt, k1), a62 * dt, k2), a63 * dt, k3), a64 * dt, k4), a65 * dt, k5);
      ok = deriv(tc + dt, y, u, k6, t6);
    }
    State xn{};
    if (ok) {
      xn = axpy(axpy(axpy(axpy(axpy(x, b1 * dt, k1), b3 * dt, k3), b4 * dt, k4), b5 * dt, k5), b6 * dt, k6);
      ok = deriv(tc + dt, xn, u, k7, t7);
    }
    // A failed stage (singular inertia, non-finite values) counts as a rejected step.
    double err = 0.0;
    if (ok) {
      double sum = 0.0;
      const auto add = [&](double e, double y0, double y1) {
        const double sc = p_.tolerance * (1.0 + std::max(std::fabs(y0), std::fabs(y1)));
        const double r = dt * e / sc;
        sum += r * r;
      };
      for (std::size_t j = 0; j < 2; ++j) {
        add(e1 * k1.q[j] + e3 * k3.q[j] + e4 * k4.q[j] + e5 * k5.q[j] + e6 * k6.q[j] + e7 * k7.q[j], x.q[j], xn.q[j]);
        add(e1 * k1.qd[j] + e3 * k3.qd[j] + e4 * k4.qd[j] + e5 * k5.qd[j] + e6 * k6.qd[j] + e7 * k7.qd[j], x.qd[j],
            xn.qd[j]);
        if (lm[j])
          add(e1 * k1.i[j] + e3 * k3.i[j] + e4 * k4.i[j] + e5 * k5.i[j] + e6 * k6.i[j] + e7 * k7.i[j], x.i[j],
              xn.i[j]);
      }
      err = std::sqrt(sum / n_err);
      ok = std::isfinite(err);
    }
    if (!ok) {
      dt *= 0.2;
      rejected = true;
      continue;
    }
    double fac = err > 0.0 ? std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0) : 5.0;
    if (err > 1.0) {
      dt *= std::min(1.0, fac);
      rejected = true;
      continue;
    }
    if (rejected) fac = std::min(fac, 1.0);
    rejected = false;
    // Accepted: commit the step and its torque quadrature, reuse k7 as the next k1.
    for (std::size_t j = 0; j < 2; ++j)
      tau_int[j] += dt * (b1 * t1[j] + b3 * t3[j] + b4 * t4[j] + b5 * t5[j] + b6 * t6[j]);
    x = xn;
    k1 = k7;
    t1 = t7;
    // Next step: the proposal, at most h_int; a last step shortened to reach t_end that would
    // not have shrunk keeps the step tried before shortening.
    const double proposal = std::min(dt * fac, h_max);
    h_next_ = (last && dt < dt_try && fac >= 1.0) ? dt_try : proposal;
    tc = last ? t_end : tc + dt;
    dt = h_next_;
  }
  for (std::size_t j = 0; j < 2; ++j) tau_avg[j] = tau_int[j] / h;
  last_steps_ = trials;
  return PlantStatus::Ok;
}

// M + diag(n^2 Jm).
Mat<2> AnalyticPlant2::total_inertia(const Vec<2>& q) const {
  Mat<2> M = arm_.M(q);
  M[0][0] += jr_[0];
  M[1][1] += jr_[1];
  return M;
}

// Kinetic energy with reflected rotor inertia plus potential.
double AnalyticPlant2::energy(const Vec<2>& q, const Vec<2>& qd) const {
  const Vec<2> mqd = mul2(total_inertia(q), qd);
  return 0.5 * (qd[0] * mqd[0] + qd[1] * mqd[1]) + arm_.potential(q);
}

// Link torque from the rigid-body model, then the quasi-static motor inverse.
bool AnalyticPlant2::inverse_dynamics_voltage(const Vec<2>& q, const Vec<2>& qd,
                                              const Vec<2>& qdd, Vec<2>& u) const {
  if (config_ != PlantStatus::Ok || !p_.motors_enabled) return false;
  if (!(p_.motor[0].Kt > 0.0 && p_.motor[1].Kt > 0.0)) return false;
  const Vec<2> mqdd = mul2(total_inertia(q), qdd);
  const Vec<2> cqd = mul2(arm_.C(q, qd), qd);
  const Vec<2> g = arm_.G(q);
  for (std::size_t k = 0; k < 2; ++k) {
    const double tau = mqdd[k] + cqd[k] + dtot_[k] * qd[k] + g[k] +
                       friction_smooth(p_.friction[k], qd[k]);
    u[k] = voltage_for_torque(p_.motor[k], tau, qd[k]);
  }
  return true;
}

}  // namespace snarc::plant
