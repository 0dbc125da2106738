// Fast variant of snarc::core::Controller<float, N, L> for an MCU without FPU (Cortex-M3):
// the same control law (10)-(13), observer (15)-(16), adaptation (11)-(12), projection,
// sigma cap, safety checks and output clamp, with the same interface shape (configure(params),
// reset(q0), step(...), terms()). What differs, and by how much (tests/core/fast/):
//   - the RBF layer, W_hat and its updates are fixed point (FixedRbf; W_hat in Q(kWq) of the
//     weight-set bound per row), neurons with sigma < 2^-31 are not evaluated (exact test on
//     the integer distance, so this holds for any input);
//   - the saturations are FastSaturation (fixed point, |error| <= 3e-7 M), tanh in the robust
//     term is tanh_fast (|error| <= 1.2e-7), gamma_d's exp is exp_neg_fast, sqrt is sqrt_fast
//     (1 ulp); divisions by constants are multiplications by reciprocals; float sums are
//     regrouped (float rounding differs);
//   - observer, errors, feedback, the W_hat gain and the robust term's tanh argument are fixed
//     point (FixedSignals: Q26 angles, Q(fv) rates) for samples inside its envelope (|q|, |q_d|,
//     |z| < 8 rad, |qd_d|, |kd_i Lambda_i int s(z)| < 16 rad/s), float as in the exact controller
//     outside it; the observer states stay in fixed point between such samples; alpha_hat is
//     float;
//   - on the fixed-point path the three terms of (10) are summed in Q40 (kQu): the feedback
//     term exact from the saturation's Q(f) (its top value M as floor(M 2^f) 2^-f), the network
//     term W_hat sigma times the row's scale and the robust term alpha_hat tanh(.) each rounded
//     once to 2^-41 V, the sum rounded once to float: |u - u_exact sum| <= ulp(u)/2 + 2^-40 +
//     2^-f V, where the float sum had the three terms and two additions rounded to 24 bits
//     (outside the envelope, or for gains without a Q40 form, the float sum);
//   - a W_hat update larger than twice the bound in one step (|Ts Gamma_i r_i| > 2 wbar_i) is
//     clipped to it (counted in gain_clip_count()); the row-ball projection rounds inwards by
//     <= 2^-20 relative (the exact controller by 4 eps); the sigma cap engages <= 2^-20 early
//     (earlier still near the Q30 resolution of ||sigma||^2, which is rounded up) and scales
//     the output and the update gains rather than each sigma_k.
// The certificate is the exact controller's: |u_i| <= certificate().bound[i] for any input.
// No heap, no exceptions, no I/O; bounded work per step.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "snarc/core/certificate.hpp"
#include "snarc/core/controller.hpp"
#include "snarc/core/controller_params.hpp"
#include "snarc/core/fast/fixed.hpp"
#include "snarc/core/fast/fixed_rbf.hpp"
#include "snarc/core/fast/fixed_saturation.hpp"
#include "snarc/core/fast/fixed_signals.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core::fast {

template <std::size_t N, std::size_t L>
class Controller {
 public:
  using Scalar = float;
  using Params = ControllerParams<float, N, L>;
  /// Fractional bits of W_hat relative to the weight-set bound: sums of N L products of W_hat
  /// (<= 3 2^kWq before projection) and sigma (<= 2^30) and the squared row norms fit 64 bits.
  static constexpr int kWq = 31 - static_cast<int>(std::bit_width(N * L - 1));
  static_assert(kWq >= 16, "network too large for the fixed-point W_hat");
  static_assert(N * L >= 16, "the fixed-point update needs kWq <= 27");
  /// Fractional bits of the fixed-point sum of the three terms of (10).
  static constexpr int kQu = 40;

  /// Validate (as the exact controller) and take the parameters; on failure keep the old ones.
  [[nodiscard]] Status configure(const Params& p, std::size_t* joint = nullptr) {
    if (Status s = p.validate(joint); !ok(s)) return s;
    FixedRbf<N, L> rbf{};
    if (Status s = rbf.configure(p.network); !ok(s)) return s;
    leave_fixed_state();  // the fixed-point states are in the old formats
    rbf_ = rbf;
    for (std::size_t i = 0; i < N; ++i) {
      esat_[i] = FastSaturation::from(p.error_sat[i]);
      csat_[i] = FastSaturation::from(p.control_sat[i]);
      lambda_[i] = p.Lambda[i];
      kd_lambda_[i] = p.kd[i] * p.Lambda[i];
      out_lim_[i] = p.output_limit[i];
      out_lim_bits_[i] = fx::bits(p.output_limit[i]);
      ws_scale_[i] = p.weight_set.kind == WeightSetKind::Frobenius ? p.weight_set.bound[0] : p.weight_set.bound[i];
      gw_to_fix_[i] = static_cast<float>(static_cast<double>(p.Gamma_W[i]) * std::ldexp(1.0, kWq) /
                                         static_cast<double>(ws_scale_[i]));
    }
    K1_ = p.K1;
    k1_diag_ = true;
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = 0; j < N; ++j)
        if (i != j && p.K1[i][j] != 0.0f) k1_diag_ = false;
    kd_ = p.kd;
    gamma_alpha_ = p.gamma_alpha;
    nu_ = p.nu;
    gamma_d_ = p.gamma_d;
    nu_inv_gamma0_ = p.nu * (1.0f / p.gamma_d.gamma0);
    gamma_varies_ = p.gamma_d.tau > 0.0f;
    inv_tau_ = gamma_varies_ ? 1.0f / p.gamma_d.tau : 0.0f;
    ts_bits_ = 0;  // the products with Ts are recomputed at the next step
    alpha_bar_ = p.alpha_bar;
    alpha0_ = p.alpha0;
    ws_kind_ = p.weight_set.kind;
    input_lim_bits_ = fx::bits(p.safety.input_limit);
    jump_bits_ = fx::bits(p.safety.jump_limit);
    max_ts_bits_ = fx::bits(p.safety.max_sample_period);
    hold_limit_ = p.safety.hold_limit;
    // Sigma caps in Q30 with margins for the floor in s2 and the rounding of the scale.
    const double c2 = static_cast<double>(p.effective_sigma_sup()), c1 = static_cast<double>(p.effective_sigma_sup1());
    // s2 is rounded up (sum2), so comparing it with the cap errs on the safe side.
    cap2_q_ = static_cast<std::uint64_t>(std::floor(c2 * c2 * 0x1p30 * (1.0 - 0x1p-21)));
    cap1_q_ = static_cast<std::uint64_t>(std::floor(c1 * 0x1p30 * (1.0 - 0x1p-21)));
    cap2_low_ = static_cast<float>(c2 * (1.0 - 0x1p-20));
    cap1_low_ = static_cast<float>(c1 * (1.0 - 0x1p-20));
    cert_ = p.certificate();
    (void)fs_.configure(p, esat_, csat_, k1_diag_);
    // The Q40 sum needs each term's conversion in range (apply_wide: s >= 33).
    sum_fixed_ = fs_.enabled && !fx::Gain::from(alpha_bar_, 30, kQu).big;
    for (std::size_t i = 0; i < N; ++i) {
      fb_shift_[i] = kQu - csat_[i].frac;
      net_gain_[i] = fx::Gain::from(ws_scale_[i], kWq + 30, kQu);
      if (fb_shift_[i] < 0 || fb_shift_[i] > 32 || net_gain_[i].big || (net_gain_[i].m != 0 && net_gain_[i].s < 33))
        sum_fixed_ = false;
    }
    configured_ = true;
    return Status::Ok;
  }

  /// Start at the measured position q0 (rad): qhat = q0, integral 0, W_hat 0, alpha0.
  void reset(const Vec<float, N>& q0) {
    q_hat_ = q0;
    kint_ = filled<float, N>(0.0f);
    state_fixed_ = false;
    for (auto& row : W_) row.fill(0);
    norm2_.fill(0);
    alpha_ = alpha0_;
    t_last_ = 0.0f;
    has_t_last_ = false;
    u_last_ = filled<float, N>(0.0f);
    bad_in_row_ = 0;
    steps_ = rejected_ = clamp_count_ = sigma_cap_count_ = gain_clip_count_ = fixed_steps_ = 0;
    tm_fixed_ = sum_q_ = false;
    n_active_ = 0;
    sigma_scale_ = 1.0f;
    tm_ = StepTerms<float, N>{};
    initialised_ = configured_;
  }

  /// One sample; same contract as snarc::core::controller_step.
  [[nodiscard]] Status step(float t, float ts, const Vec<float, N>& q, const Vec<float, N>& q_d,
                            const Vec<float, N>& qd_d, const Vec<float, N>& qdd_d, Vec<float, N>& u) {
    // Reject untrustworthy samples: hold, then stop. z = q - q_hat in float for the float
    // state, exact in zx for the fixed-point one (which needs |q| < 8).
    if (state_fixed_ && !FixedSignals<N>::angles_inside(q)) leave_fixed_state();
    Vec<float, N> z{};
    std::array<std::int64_t, N> zx{};
    if (Status s = check(t, ts, q, q_d, qd_d, qdd_d, z, zx); !ok(s)) {
      if (s == Status::NotReset) {
        u = filled<float, N>(0.0f);
        return s;
      }
      ++rejected_;
      if (bad_in_row_ < hold_limit_) {
        ++bad_in_row_;
        u = u_last_;
        return s;
      }
      u_last_ = filled<float, N>(0.0f);
      u = u_last_;
      return Status::HoldLimitReached;
    }
    bad_in_row_ = 0;
    // Products of Ts with constants, recomputed only when Ts changes (a fixed-rate loop: once).
    if (fx::bits(ts) != ts_bits_) {
      ts_bits_ = fx::bits(ts);
      for (std::size_t i = 0; i < N; ++i) {
        ts_gw_[i] = ts * gw_to_fix_[i];
        ts_kdl_[i] = ts * kd_lambda_[i];
      }
      ts_ga_ = ts * gamma_alpha_;
      if (fs_.enabled) fs_.set_ts(ts, kd_lambda_, gw_to_fix_);
    }
    // The fixed-point path inside the envelope; the observer states move with it.
    bool fixed = false;
    if (state_fixed_) {
      fixed = fs_.inside_fixed(q_d, qd_d, zx);
      if (!fixed) {
        leave_fixed_state();
        for (std::size_t i = 0; i < N; ++i) z[i] = q[i] - q_hat_[i];
      }
    } else if (fs_.enabled && fs_.inside(q, q_d, qd_d, z, kint_)) {
      fs_.load(q_hat_, kint_);
      state_fixed_ = fixed = true;
      for (std::size_t i = 0; i < N; ++i) zx[i] = fs_.z_of(i, q[i]);
    }
    tm_fixed_ = fixed;
    const std::int32_t glim = std::int32_t{1} << (kWq + 3);  // |Ts Gamma_i r_i| <= 2 wbar_i
    std::array<std::int32_t, N> G{};
    Vec<float, N> s_z{}, qhd{};
    if (fixed) {
      // Fixed point (FixedSignals): observer, errors, r_hat, feedback, G and the next state.
      ++fixed_steps_;
      for (std::size_t i = 0; i < N; ++i) {
        const auto j = fs_.run(i, q[i], q_d[i], qd_d[i], zx[i], esat_[i], csat_[i], glim);
        if (sum_fixed_) {
          uq_fb_[i] = -csat_[i].value_frac_q(j.k1v) * (std::int64_t{1} << fb_shift_[i]);
        } else {
          tm_.u_feedback[i] = -csat_[i].value_frac(j.k1v);
        }
        G[i] = j.G;
      }
    } else {
      float_signals(q, q_d, qd_d, z, s_z, qhd);
      for (std::size_t i = 0; i < N; ++i) G[i] = fx::to_fixed(tm_.r_hat[i] * ts_gw_[i], 2, glim);
    }

    // Network term -W_hat sigma(x_d): fixed-point sigma of the non-negligible neurons, capped.
    std::uint64_t s1 = 0, s2 = 0;
    n_active_ = rbf_.evaluate(q_d, qd_d, qdd_d, active_.data(), sigma_.data(), s1, s2);
    // Above a certified sup (2-norm or 1-norm), sigma is scaled by c < 1: applied to the
    // output and to the update gains, W_hat (c sigma) = c (W_hat sigma), not per neuron.
    const bool capped = s2 > cap2_q_ || s1 > cap1_q_;
    sigma_scale_ = capped ? sigma_scale(s1, s2) : 1.0f;
    const std::int32_t cq = capped ? fx::to_fixed(sigma_scale_, 30, 1 << 30) : 0;
    if (capped) ++sigma_cap_count_;
    // G_i = Ts Gamma_i r_i in Q(kWq + 2) of the bound (clipped at twice the bound); then one
    // pass over the active neurons: y = W_hat sigma with the old W_hat, and the Euler step (11).
    for (std::size_t i = 0; i < N; ++i) {
      if (G[i] == glim || G[i] == -glim) ++gain_clip_count_;
      if (capped) G[i] = static_cast<std::int32_t>((static_cast<std::int64_t>(G[i]) * cq) >> 30);
    }
    std::array<std::int64_t, N> y{};
    network_and_update(G, y);
    const bool sum_q = fixed && sum_fixed_;
    sum_q_ = sum_q;
    for (std::size_t i = 0; i < N; ++i) {
      const float scale = capped ? ws_scale_[i] * sigma_scale_ : ws_scale_[i];
      if (sum_q) {
        uq_net_[i] = -(capped ? fx::Gain::from(scale, kWq + 30, kQu) : net_gain_[i]).apply_wide(y[i]);
      } else {
        tm_.u_network[i] = -(fx::to_float_signed(y[i], kWq + 30) * scale);
      }
    }

    // Robust term -alpha_hat tanh(nu alpha_hat r_hat / gamma_d(t)) of (10).
    float nu_inv_gamma = nu_inv_gamma0_;
    if (gamma_varies_) {
      const float tt = static_cast<std::int32_t>(fx::bits(t)) > 0 ? t : 0.0f;
      tm_.gamma_d = gamma_d_.gamma_inf + (gamma_d_.gamma0 - gamma_d_.gamma_inf) * exp_neg_fast(tt * inv_tau_);
      nu_inv_gamma = nu_ / tm_.gamma_d;
    } else {
      tm_.gamma_d = gamma_d_.gamma0;
    }
    const float k_rob = alpha_ * nu_inv_gamma;
    if (fixed) {
      const fx::Gain kr = fx::Gain::from(k_rob, fs_.fv, 26);
      const fx::Gain ga = fx::Gain::from(alpha_, 30, kQu);
      for (std::size_t i = 0; i < N; ++i) {
        const std::uint32_t th = fs_.tanh_abs_r(i, kr);  // Q30, <= 2^30
        if (sum_q) {
          const std::int64_t rq = ga.apply_exact(static_cast<std::int32_t>(th));
          uq_rob_[i] = fs_.r[i] < 0 ? rq : -rq;
        } else {
          const float thf = fx::to_float(th, 30);
          tm_.u_robust[i] = fs_.r[i] < 0 ? alpha_ * thf : -(alpha_ * thf);
        }
      }
    } else {
      for (std::size_t i = 0; i < N; ++i) tm_.u_robust[i] = -alpha_ * tanh_fast(k_rob * tm_.r_hat[i]);
    }

    // Sum (10), then the safety clamp to the actuator limit.
    for (std::size_t i = 0; i < N; ++i) {
      float ui = sum_q ? fx::to_float_signed(uq_fb_[i] + uq_net_[i] + uq_rob_[i], kQu)
                       : tm_.u_feedback[i] + tm_.u_network[i] + tm_.u_robust[i];
      tm_.u_unclamped[i] = ui;
      if ((fx::bits(ui) & 0x7FFFFFFFu) > out_lim_bits_[i]) {
        const float lim = out_lim_[i];
        ui = (fx::bits(ui) & 0x7FFFFFFFu) > 0x7F800000u ? 0.0f : ((fx::bits(ui) >> 31) != 0u ? -lim : lim);
        ++clamp_count_;
      }
      u[i] = ui;
    }
    u_last_ = u;

    // Adaptation (11)-(12): fixed-point Euler update of the active columns, exact row norms,
    // projection; alpha_hat in float.
    // (W_hat was stepped with the network term above.)
    float r_norm2 = 0.0f;
    if (fixed) {
      r_norm2 = fx::to_float(fs_.r_norm2(), 2 * fs_.fv - 2);
    } else {
      r_norm2 = tm_.r_hat[0] * tm_.r_hat[0];
      for (std::size_t i = 1; i < N; ++i) r_norm2 += tm_.r_hat[i] * tm_.r_hat[i];
    }
    project();
    const float an = alpha_ + ts_ga_ * sqrt_fast(r_norm2);
    const std::uint32_t ab = fx::bits(an);  // projection onto [0, alpha_bar] on the bits
    alpha_ = (ab >> 31) != 0u || ab > 0x7F800000u ? 0.0f : (ab > fx::bits(alpha_bar_) ? alpha_bar_ : an);
    tm_.alpha_hat = alpha_;

    // Observer states to the next sample (the fixed-point ones were advanced by fs_.run).
    if (!fixed) {
      for (std::size_t i = 0; i < N; ++i) {
        q_hat_[i] += ts * qhd[i];
        kint_[i] += ts_kdl_[i] * s_z[i];
      }
    }
    t_last_ = t;
    has_t_last_ = true;
    ++steps_;
    return Status::Ok;
  }

  // Float path (outside FixedSignals' envelope): observer (15)-(16), tracking error, r_hat
  // (13), v = qd_o - qd_r and the feedback term of (10), as the exact controller.
  void float_signals(const Vec<float, N>& q, const Vec<float, N>& q_d, const Vec<float, N>& qd_d,
                     const Vec<float, N>& z, Vec<float, N>& s_z, Vec<float, N>& qhd) {
    Vec<float, N> v{};
    for (std::size_t i = 0; i < N; ++i) {
      s_z[i] = esat_[i].value(z[i]);
      // dq = qhat_dot - qd_d = kd Lambda int s(z) + Lambda s(z) + kd z, by (15)-(16);
      // kint_ holds kd Lambda int s(z).
      const float ls_z = lambda_[i] * s_z[i];
      const float dq = kint_[i] + ls_z + kd_[i] * z[i];
      qhd[i] = qd_d[i] + dq;
      tm_.e[i] = q[i] - q_d[i];
      const float a = dq + lambda_[i] * esat_[i].value(tm_.e[i]);
      tm_.r_hat[i] = a + ls_z;
      v[i] = a - ls_z;
      tm_.z[i] = z[i];
      tm_.q_hat[i] = q_hat_[i];
      tm_.q_hat_dot[i] = qhd[i];
    }

    // Feedback term -s(K1 (qd_o - qd_r)) of (10).
    for (std::size_t i = 0; i < N; ++i) {
      float k1v = 0.0f;
      if (k1_diag_) {
        k1v = K1_[i][i] * v[i];
      } else {
        for (std::size_t j = 0; j < N; ++j) k1v += K1_[i][j] * v[j];
      }
      tm_.u_feedback[i] = -csat_[i].value(k1v);
    }

  }

  /// Signals of the last step; w_row_norm and sigma_norm are computed here, not in step().
  StepTerms<float, N> terms() const {
    StepTerms<float, N> t = tm_;
    if (tm_fixed_) {
      for (std::size_t i = 0; i < N; ++i) {
        t.z[i] = fx::to_float_signed(fs_.z_q[i], FixedSignals<N>::kQa);
        t.q_hat[i] = fx::to_float_even(fs_.qhat_used[i], fs_.fv + FixedSignals<N>::kQhExtra);
        t.e[i] = fx::to_float_signed(fs_.e[i], FixedSignals<N>::kQa);
        t.r_hat[i] = fx::to_float_signed(fs_.r[i], fs_.fv);
        t.q_hat_dot[i] = fx::to_float_signed(fs_.qhd[i], fs_.fv);
      }
    }
    if (sum_q_) {
      for (std::size_t i = 0; i < N; ++i) {
        t.u_feedback[i] = fx::to_float_signed(uq_fb_[i], kQu);
        t.u_network[i] = fx::to_float_signed(uq_net_[i], kQu);
        t.u_robust[i] = fx::to_float_signed(uq_rob_[i], kQu);
      }
    }
    for (std::size_t i = 0; i < N; ++i)
      t.w_row_norm[i] = std::sqrt(fx::to_float(row_norm2(i), 2 * kWq)) * ws_scale_[i];
    t.sigma_norm = sigma_scale_ * std::sqrt(fx::to_float(FixedRbf<N, L>::sum2(sigma_.data(), n_active_), 30));
    return t;
  }

  Certificate<float, N> certificate() const { return cert_; }
  /// W_hat(i, k) in output units per unit sigma.
  float weight(std::size_t i, std::size_t k) const {
    return fx::to_float_signed(W_[i][k], kWq) * ws_scale_[i];
  }
  float alpha_hat() const { return alpha_; }
  std::uint64_t steps() const { return steps_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t clamp_count() const { return clamp_count_; }
  std::uint64_t sigma_cap_count() const { return sigma_cap_count_; }
  std::uint64_t gain_clip_count() const { return gain_clip_count_; }
  /// Steps computed by the fixed-point signal path (FixedSignals); the others in float.
  std::uint64_t fixed_steps() const { return fixed_steps_; }
  /// Whether the fixed-point signal path is enabled for these parameters, and its rate format.
  bool fixed_enabled() const { return fs_.enabled; }
  int rate_frac() const { return fs_.fv; }
  /// Neurons evaluated in the last step (the others had sigma < 2^-31).
  std::size_t active_count() const { return n_active_; }
  const FixedRbf<N, L>& rbf() const { return rbf_; }

 private:
  // The exact controller's check_sample, on float bit patterns where that is equivalent; the
  // jump check on the exact z (zx) for the fixed-point state.
  Status check(float t, float ts, const Vec<float, N>& q, const Vec<float, N>& q_d, const Vec<float, N>& qd_d,
               const Vec<float, N>& qdd_d, Vec<float, N>& z, std::array<std::int64_t, N>& zx) const {
    if (!initialised_) return Status::NotReset;
    const std::uint32_t tb = fx::bits(ts);
    if (!(static_cast<std::int32_t>(tb) > 0 && tb <= max_ts_bits_)) return Status::InvalidSamplePeriod;
    if ((fx::bits(t) & 0x7FFFFFFFu) >= 0x7F800000u) return Status::NonFiniteInput;
    for (std::size_t i = 0; i < N; ++i) {
      const float x4[4] = {q[i], q_d[i], qd_d[i], qdd_d[i]};
      for (float x : x4) {
        const std::uint32_t a = fx::bits(x) & 0x7FFFFFFFu;
        if (a > input_lim_bits_) return a >= 0x7F800000u ? Status::NonFiniteInput : Status::InputOutOfRange;
      }
    }
    if (has_t_last_ && ordered(t) < ordered(t_last_)) return Status::TimeWentBackwards;
    for (std::size_t i = 0; i < N; ++i) {
      if (state_fixed_) {
        zx[i] = fs_.z_of(i, q[i]);
        if ((zx[i] < 0 ? -zx[i] : zx[i]) > fs_.jump_q) return Status::MeasurementJump;
      } else {
        z[i] = q[i] - q_hat_[i];
        if ((fx::bits(z[i]) & 0x7FFFFFFFu) > jump_bits_) return Status::MeasurementJump;
      }
    }
    return Status::Ok;
  }

  // The observer states back to the floats of the float path (when they are in fs_).
  void leave_fixed_state() {
    if (state_fixed_) fs_.store(q_hat_, kint_);
    state_fixed_ = false;
  }

  // Signed integer with the order of the (finite) float x; -0 and +0 map to 0.
  static std::int32_t ordered(float x) {
    const auto b = static_cast<std::int32_t>(fx::bits(x));
    return b < 0 ? -(b & 0x7FFFFFFF) : b;
  }

  // The scale c < 1 that brings sigma (sums s1, s2 in Q30) within both certified sups,
  // min(cap2 / ||sigma||_2, cap1 / ||sigma||_1) over the sups exceeded, by rsqrt_fast and
  // recip_fast; the caps are lowered by 2^-20 (more than the float rounding here).
  float sigma_scale(std::uint64_t s1, std::uint64_t s2) const {
    // Positive floats order as their bits; s2 >= ||sigma||^2, so cap2 / sqrt(s2) is safe.
    std::uint32_t c = fx::bits(1.0f);
    if (s2 > cap2_q_) c = fx::bits(cap2_low_ * rsqrt_fast(fx::to_float(s2, 30)));
    if (s1 > cap1_q_) {
      const std::uint32_t c1 = fx::bits(cap1_low_ * recip_fast(fx::to_float(s1, 30)));
      c = c1 < c ? c1 : c;
    }
    return fx::from_bits(c);
  }

  // y_i = W_i sigma (Q(kWq + 30)) with the old W_hat; then W_i += G_i sigma (rounded) on the
  // active columns. Box: each entry clamped to [-2^kWq, 2^kWq - 1] (inside the bound, one
  // SSAT on the M3; the top one unit of 2^-kWq below it), norms not kept;
  // balls: ||W_i||^2 kept exact in norm2_ for project(). Entries stay within 3 2^kWq and
  // sigma <= 2^30, so every product is a signed 32x32 -> 64 multiply.
  void network_and_update(const std::array<std::int32_t, N>& G, std::array<std::int64_t, N>& y) {
    if (ws_kind_ == WeightSetKind::Box) {
      // Row by row, so that the row's gain, sum and base stay in the M3's registers.
      const std::uint16_t* const end = active_.data() + n_active_;
      for (std::size_t i = 0; i < N; ++i) {
        const std::int32_t gi = G[i];
        std::int32_t* const row = W_[i].data();
        std::int64_t acc = 0;
        const std::uint32_t* sp = sigma_.data();
        for (const std::uint16_t* p = active_.data(); p != end; ++p, ++sp) {
          const std::size_t k = *p;
          const auto sk = static_cast<std::int32_t>(*sp);
          const std::int32_t w = row[k];
          acc += static_cast<std::int64_t>(w) * sk;
          row[k] = fx::ssat<kWq>(w + fx::mul_round32(gi, sk));
        }
        y[i] = acc;
      }
      return;
    }
    std::array<std::uint64_t, N> n2 = norm2_;
    for (std::size_t a = 0; a < n_active_; ++a) {
      const std::size_t k = active_[a];
      const auto sk = static_cast<std::int32_t>(sigma_[a]);
      for (std::size_t i = 0; i < N; ++i) {
        const std::int32_t w = W_[i][k];
        y[i] += static_cast<std::int64_t>(w) * sk;
        const std::int32_t d = fx::mul_round32(G[i], sk);
        const std::int32_t sum = 2 * w + d;  // |wn + w| <= 2^(kWq + 2)
        n2[i] += static_cast<std::uint64_t>(static_cast<std::int64_t>(d) * sum);  // wn^2 - w^2
        W_[i][k] = w + d;
      }
    }
    norm2_ = n2;
  }

  // ||W_i||^2 in Q(2 kWq): kept by the update for the balls, summed here for the box.
  std::uint64_t row_norm2(std::size_t i) const {
    if (ws_kind_ != WeightSetKind::Box) return norm2_[i];
    std::uint64_t s = 0;
    for (std::size_t k = 0; k < rbf_.count(); ++k) s += static_cast<std::uint64_t>(static_cast<std::int64_t>(W_[i][k]) * W_[i][k]);
    return s;
  }

  // Projection onto the row balls or the Frobenius ball (Box is done in network_and_update).
  void project() {
    const std::uint64_t r2 = std::uint64_t{1} << (2 * kWq);
    if (ws_kind_ == WeightSetKind::RowBall) {
      for (std::size_t i = 0; i < N; ++i)
        if (norm2_[i] > r2) shrink(i, i + 1, norm2_[i]);
    } else if (ws_kind_ == WeightSetKind::Frobenius) {
      std::uint64_t f = 0;
      for (std::size_t i = 0; i < N; ++i) f += norm2_[i];
      if (f > r2) shrink(0, N, f);
    }
  }

  // Rows i0..i1-1 scaled by c < bound / ||.|| (magnitudes truncated), norms recomputed exactly;
  // repeated with a smaller c in the (never observed) case the result is still outside.
  void shrink(std::size_t i0, std::size_t i1, std::uint64_t n2) {
    const std::uint64_t r2 = std::uint64_t{1} << (2 * kWq);
    const std::size_t cols = rbf_.count();
    auto cq = static_cast<std::uint32_t>(
        fx::to_fixed((1.0f - 0x1p-21f) * rsqrt_fast(fx::to_float(n2, 2 * kWq)), 30, 1 << 30));
    for (int attempt = 0; attempt < 8; ++attempt) {
      std::uint64_t total = 0;
      for (std::size_t i = i0; i < i1; ++i) {
        std::uint64_t s = 0;
        for (std::size_t k = 0; k < cols; ++k) {
          const std::int32_t w = W_[i][k];
          const auto m = static_cast<std::int32_t>((static_cast<std::uint64_t>(w < 0 ? -w : w) * cq) >> 30);
          W_[i][k] = w < 0 ? -m : m;
          s += static_cast<std::uint64_t>(static_cast<std::int64_t>(m) * m);
        }
        norm2_[i] = s;
        total += s;
      }
      if (total <= r2) return;
      cq -= cq >> 16;
    }
  }

  // Configuration.
  FixedRbf<N, L> rbf_{};
  std::array<FastSaturation, N> esat_{}, csat_{};
  Mat<float, N, N> K1_{};
  bool k1_diag_ = true;
  Vec<float, N> lambda_{}, kd_{}, kd_lambda_{}, out_lim_{}, ws_scale_{}, gw_to_fix_{};
  std::array<std::uint32_t, N> out_lim_bits_{};
  float gamma_alpha_ = 0.0f, nu_ = 0.0f, alpha_bar_ = 1.0f, alpha0_ = 0.0f;
  float nu_inv_gamma0_ = 0.0f, inv_tau_ = 0.0f;
  bool gamma_varies_ = false;
  GammaD<float> gamma_d_{};
  WeightSetKind ws_kind_ = WeightSetKind::RowBall;
  std::uint32_t input_lim_bits_ = 0, jump_bits_ = 0, max_ts_bits_ = 0, hold_limit_ = 0;
  std::uint64_t cap2_q_ = 0, cap1_q_ = 0;
  float cap2_low_ = 0.0f, cap1_low_ = 0.0f;  ///< the sups lowered by 2^-20
  Certificate<float, N> cert_{};
  bool configured_ = false;

  // State.
  bool initialised_ = false;
  Vec<float, N> q_hat_{}, kint_{}, u_last_{};  ///< q_hat_, kint_: while !state_fixed_
  bool state_fixed_ = false;  ///< the observer states are in fs_ (fixed point), not in q_hat_, kint_
  // Ts and its products with constants (Ts Gamma_W scaled, Ts kd Lambda, Ts gamma_alpha).
  std::uint32_t ts_bits_ = 0;
  Vec<float, N> ts_gw_{}, ts_kdl_{};
  float ts_ga_ = 0.0f;
  std::array<std::array<std::int32_t, L>, N> W_{};
  std::array<std::uint64_t, N> norm2_{};
  float alpha_ = 0.0f, t_last_ = 0.0f;
  bool has_t_last_ = false;
  std::uint32_t bad_in_row_ = 0;
  std::uint64_t steps_ = 0, rejected_ = 0, clamp_count_ = 0, sigma_cap_count_ = 0, gain_clip_count_ = 0;
  std::uint64_t fixed_steps_ = 0;
  FixedSignals<N> fs_{};
  bool tm_fixed_ = false;  ///< the last step's e, r_hat, qhat_dot are in fs_
  // The Q40 sum of (10): enabled for these parameters; used in the last step; its terms.
  bool sum_fixed_ = false, sum_q_ = false;
  std::array<int, N> fb_shift_{};     ///< kQu - the control saturation's frac
  std::array<fx::Gain, N> net_gain_{};  ///< the row's scale, Q(kWq + 30) -> Q(kQu)
  std::array<std::int64_t, N> uq_fb_{}, uq_net_{}, uq_rob_{};
  std::array<std::uint32_t, L> sigma_{};  ///< sigma of the active neurons: sigma_[a] for active_[a]
  std::array<std::uint16_t, L> active_{};
  std::size_t n_active_ = 0;
  float sigma_scale_ = 1.0f;  ///< the cap's c in the last step (1: not capped)
  StepTerms<float, N> tm_{};
};

}  // namespace snarc::core::fast
