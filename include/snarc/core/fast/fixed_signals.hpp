// The per-joint signals of the fast controller in fixed point: observer (15)-(16), tracking
// error, r_hat (13), the feedback term -s(K1 (qd_o - qd_r)) of (10), the W_hat gain
// Ts Gamma_W r_hat of (11), the robust term's tanh argument and the observer's next state.
// Integer arithmetic only, between one conversion of each float input and one of each output.
// The observer states q_hat and k_d Lambda int s(z) stay here in fixed point between steps
// (load / store convert them to and from the controller's floats when the controller enters
// or leaves the envelope), so z = q - q_hat is exact and no state is rounded to float per step.
//
// Formats and ranges (the envelope; a sample outside it takes the float path of the
// controller, which is the exact controller's arithmetic in float):
//   angles q, q_d, z = q - q_hat, e = q - q_d, s(z), s(e):  Q26, |q|, |q_d|, |z| < 8 rad
//     (so |e| < 16 rad < 2^30 units); z exact in Q(fv + 26) (q's float value minus the state),
//     then rounded to Q26;
//   states: q_hat in Q(fv + 26) and k_d Lambda int s(z) in Q(fv + 20), int64; inside the
//     envelope |q_hat| < 16, |k_d Lambda int s(z)| < 16, and one step adds at most
//     Ts 2^(31 - fv) <= 2^(31 - fv) rad to q_hat, so |q_hat| 2^(fv + 26) < 2^58;
//   rates qd_d, k_d Lambda int s(z), dq = qhat_dot - qd_d, qhat_dot, a, r_hat, v = qd_o - qd_r:
//     Q(fv), |qd_d|, |k_d,i Lambda_i int s(z)| < 16 rad/s, fv the largest with
//     Vb 2^fv <= 2^31 (1 - 2^-7), Vb = max_i (32 + k_d,i Z + Lambda_i (2 min(Z, M_e) + min(16, M_e))),
//     Z = min(jump_limit, 8): every rate of joint i is a sum of terms bounded by joint i's
//     value (plus a few units of rounding), so no sum can overflow 32 bits.
//   Products with constants: Gain (exact 24-bit mantissa, one 32x32 -> 64 multiply, rounded);
//     unclamped (apply_exact) where configure() has bounded the result, which needs the gain
//     not to be big: configure() checks Lambda, K_d, K1 and the Ts products at 2 max_sample_period.
//   Saturations: FastSaturation::value_q (Q26 -> Q26) and value_frac (the control saturation,
//     its input directly in its own Q(frac), clamped at L + 9 w, where s = +-M anyway).
// Error budget against the same expressions in exact arithmetic (each term at most):
//   angles 2^-27 rad per conversion (7.5e-9), rates 2^-(fv+1) per conversion or product plus
//   Lambda_i (2 2^-27 + 3e-7 M_e) from the saturations of e and z: at the scenario's gains
//   (Lambda = 20, fv = 22) |delta r_hat| <= 1e-6 rad/s, |delta u_feedback| <= K1 1e-6 V.
//   The states: per step 2^-(fv+27) rad on q_hat and 2^-(fv+21) rad/s on k_d Lambda int s(z)
//   (the rounded Ts products; at fv = 22, 1.8e-15 and 1.1e-13: over 10^6 steps below 2e-9 and
//   1.1e-7), in place of the float path's rounding of each state to 24 bits in every step
//   (1.2e-7 rad at |q_hat| = 2 rad); converted to float (nearest, ties to even) only when the
//   controller leaves the envelope and for terms(). The jump check on z is exact
//   (|q - q_hat| > jump_limit) where the float path tests the float-rounded difference.
//   tests/core/fast/test_fast_controller.cpp bounds the whole controller against
//   Controller<double>.
// Enabled by configure() only if every format fits: K1 diagonal, the control saturation
// bounded, M_e < 16, fv >= 12, no constant gain saturating, max_sample_period <= 1 s.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "snarc/core/controller_params.hpp"
#include "snarc/core/fast/fixed.hpp"
#include "snarc/core/fast/fixed_saturation.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core::fast {

template <std::size_t N>
struct FixedSignals {
  static_assert(N <= 8, "|r_hat|^2 / 4 is summed in 64 bits");
  static constexpr int kQa = 26;                              ///< angles in Q26
  static constexpr std::uint32_t kAngleEnv = 0x41000000u;     ///< bits of 8.0f: |angle| < 8
  static constexpr std::uint32_t kRateEnv = 0x41800000u;      ///< bits of 16.0f: |rate| < 16

  bool enabled = false;
  int fv = 0;  ///< rates in Q(fv)
  // The states q_hat in Q(fv + 26) and kd Lambda int s(z) in Q(fv + 20) (exact for a float
  // state loaded from the float path).
  static constexpr int kQhExtra = 26, kKiExtra = 20;
  std::array<std::int64_t, N> qhat_q{}, kint_q{};
  std::int64_t jump_q = 0;  ///< jump_limit in Q(fv + 26) (truncated; saturated at 2^62)
  std::array<fx::Gain, N> lambda{}, k1{};  ///< Q26 -> Q(fv); Q(fv) -> control saturation's Q(frac)
  std::array<fx::Gain, N> kd{};            ///< Q26 -> Q(fv)
  // Products with Ts (set_ts): q_hat step Q(fv) -> Q(fv + 26), integral step Q26 -> Q(fv + 20),
  // W_hat gain Q(fv) -> Q2 of the bound.
  fx::Gain ts{};
  std::array<fx::Gain, N> ts_kdl{}, ts_gw{};
  // Signals of the last run(): e and z (z_q; Q26), r_hat and qhat_dot (Q(fv)), the q_hat it used.
  std::array<std::int32_t, N> e{}, z_q{}, r{}, qhd{};
  std::array<std::int64_t, N> qhat_used{};

  /// Formats for the parameters (saturations already built); false: the float path only.
  template <std::size_t L>
  bool configure(const ControllerParams<float, N, L>& p, std::array<FastSaturation, N>& esat,
                 const std::array<FastSaturation, N>& csat, bool k1_diag) {
    enabled = false;
    if (!k1_diag || !(p.safety.max_sample_period <= 1.0f)) return false;
    const double Z = std::fmin(static_cast<double>(p.safety.jump_limit), 8.0);
    double vb = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      if (csat[i].kind == SaturationKind::Identity || !esat[i].set_input_format(kQa)) return false;
      const double me = esat[i].kind != SaturationKind::Identity ? static_cast<double>(esat[i].M) : 16.0;
      const double v = 32.0 + static_cast<double>(p.kd[i]) * Z +
                       static_cast<double>(p.Lambda[i]) * (2.0 * std::fmin(Z, me) + std::fmin(16.0, me));
      vb = std::fmax(vb, v);
    }
    fv = static_cast<int>(std::floor(std::log2(0x1p31 * (1.0 - 0x1p-7) / vb)));
    if (fv < 12) return false;
    bool big = false;
    for (std::size_t i = 0; i < N; ++i) {
      kd[i] = fx::Gain::from(p.kd[i], kQa, fv);
      lambda[i] = fx::Gain::from(p.Lambda[i], kQa, fv);
      k1[i] = fx::Gain::from(p.K1[i][i], fv, csat[i].frac);
      big = big || kd[i].big || lambda[i].big || k1[i].big;
      // The Ts products at the longest period (twice, for their float rounding) must not
      // saturate either.
      big = big || fx::Gain::from(2.0f * p.safety.max_sample_period * p.kd[i] * p.Lambda[i], kQa, fv + kKiExtra).big;
    }
    big = big || fx::Gain::from(2.0f * p.safety.max_sample_period, fv, fv + kQhExtra).big;
    const double jq = std::ldexp(static_cast<double>(p.safety.jump_limit), fv + kQhExtra);
    jump_q = jq < 0x1p62 ? static_cast<std::int64_t>(jq) : std::int64_t{1} << 62;
    enabled = !big;
    return enabled;
  }

  /// The Ts products; gw[i] = Gamma_W,i 2^kWq / bound_i (the float path's factor).
  void set_ts(float t, const Vec<float, N>& kd_lambda, const Vec<float, N>& gw) {
    ts = fx::Gain::from(t, fv, fv + kQhExtra);
    for (std::size_t i = 0; i < N; ++i) {
      ts_kdl[i] = fx::Gain::from(t * kd_lambda[i], kQa, fv + kKiExtra);
      ts_gw[i] = fx::Gain::from(t * gw[i], fv, 2);
    }
  }

  /// Whether a sample lies in the envelope (float bits; z = q - q_hat from the check).
  bool inside(const Vec<float, N>& q, const Vec<float, N>& q_d, const Vec<float, N>& qd_d, const Vec<float, N>& z,
              const Vec<float, N>& kint) const {
    std::uint32_t a = 0, v = 0;
    for (std::size_t i = 0; i < N; ++i) {
      const std::uint32_t m[3] = {fx::bits(q[i]), fx::bits(q_d[i]), fx::bits(z[i])};
      for (std::uint32_t b : m) a = (b & 0x7FFFFFFFu) > a ? (b & 0x7FFFFFFFu) : a;
      const std::uint32_t w[2] = {fx::bits(qd_d[i]), fx::bits(kint[i])};
      for (std::uint32_t b : w) v = (b & 0x7FFFFFFFu) > v ? (b & 0x7FFFFFFFu) : v;
    }
    return a < kAngleEnv && v < kRateEnv;
  }

  /// |q_i| < 8 for every joint (float bits): z of the fixed-point state can be formed.
  static bool angles_inside(const Vec<float, N>& q) {
    for (std::size_t i = 0; i < N; ++i)
      if ((fx::bits(q[i]) & 0x7FFFFFFFu) >= kAngleEnv) return false;
    return true;
  }

  /// z_i = q_i - q_hat_i exactly, Q(fv + 26), for |q_i| < 8 and the fixed-point state.
  std::int64_t z_of(std::size_t i, float q) const { return fx::to_fixed64(q, fv + kQhExtra) - qhat_q[i]; }

  /// inside() for the fixed-point state: q by angles_inside, z exact (z_of).
  bool inside_fixed(const Vec<float, N>& q_d, const Vec<float, N>& qd_d, const std::array<std::int64_t, N>& zx) const {
    std::uint32_t a = 0, v = 0;
    bool states = true;
    for (std::size_t i = 0; i < N; ++i) {
      const std::uint32_t bd = fx::bits(q_d[i]) & 0x7FFFFFFFu, bv = fx::bits(qd_d[i]) & 0x7FFFFFFFu;
      a = bd > a ? bd : a;
      v = bv > v ? bv : v;
      const std::int64_t az = zx[i] < 0 ? -zx[i] : zx[i], ak = kint_q[i] < 0 ? -kint_q[i] : kint_q[i];
      states = states && az < (std::int64_t{8} << (fv + kQhExtra)) && ak < (std::int64_t{16} << (fv + kKiExtra));
    }
    return states && a < kAngleEnv && v < kRateEnv;
  }

  /// The float states (inside the envelope: |q_hat| < 16, |kint| < 16) to the fixed-point ones.
  void load(const Vec<float, N>& q_hat, const Vec<float, N>& kint) {
    for (std::size_t i = 0; i < N; ++i) {
      qhat_q[i] = fx::to_fixed64(q_hat[i], fv + kQhExtra);
      kint_q[i] = fx::to_fixed64(kint[i], fv + kKiExtra);
    }
  }

  /// The fixed-point states rounded to float (nearest, ties to even), for the float path.
  void store(Vec<float, N>& q_hat, Vec<float, N>& kint) const {
    for (std::size_t i = 0; i < N; ++i) {
      q_hat[i] = fx::to_float_even(qhat_q[i], fv + kQhExtra);
      kint[i] = fx::to_float_even(kint_q[i], fv + kKiExtra);
    }
  }

  /// Joint i: the control saturation's input K1 v in its Q(frac) (the feedback term of (10) is
  /// -s(k1v)) and the W_hat gain G (clamped to +-glim <= 2^30); the observer's
  /// states advanced to the next sample in qhat_q, kint_q; e, z, r_hat, qhat_dot kept in e, z_q,
  /// r, qhd. Inputs inside the envelope, zx = z_of(i, q).
  struct Joint {
    std::int64_t k1v;
    std::int32_t G;
  };
  Joint run(std::size_t i, float q, float q_d, float qd_d, std::int64_t zx, const FastSaturation& es,
            const FastSaturation& cs, std::int32_t glim) {
    const auto zq = static_cast<std::int32_t>(fx::Gain::round_shift(zx, fv));  // |z| < 8: Q26
    const std::int32_t eq = fx::to_fixed(q, kQa, 1 << 30) - fx::to_fixed(q_d, kQa, 1 << 30);
    const std::int32_t sz = es.value_q(zq);
    const auto ls = static_cast<std::int32_t>(lambda[i].apply_exact(sz));
    // (15)-(16): dq = qhat_dot - qd_d = kd Lambda int s(z) + Lambda s(z) + kd z.
    const std::int64_t k64 = kint_q[i];  // |kint| < 16: < 2^(fv + 24)
    const auto kq = static_cast<std::int32_t>((k64 + (std::int64_t{1} << (kKiExtra - 1))) >> kKiExtra);
    const auto dq = static_cast<std::int32_t>(kq + ls + kd[i].apply_exact(zq));
    const std::int32_t qh = fx::to_fixed(qd_d, fv, 0x7FFFFFFF) + dq;
    // (13): r_hat = dq + Lambda s(e) + Lambda s(z); v = qd_o - qd_r = dq + Lambda s(e) - Lambda s(z).
    const auto a = static_cast<std::int32_t>(dq + lambda[i].apply_exact(es.value_q(eq)));
    const std::int32_t rr = a + ls, v = a - ls;
    e[i] = eq;
    z_q[i] = zq;
    r[i] = rr;
    qhd[i] = qh;
    Joint j{};
    j.k1v = k1[i].apply(v, cs.top_q());  // (10): u_feedback = -s(k1v)
    j.G = static_cast<std::int32_t>(ts_gw[i].apply(rr, glim));   // (11): Ts Gamma_i r_i
    // Next state: q_hat + Ts qhat_dot, kd Lambda int s(z) + Ts kd Lambda s(z), each product
    // rounded to nearest (a biased rounding would push both states one way every step).
    qhat_used[i] = qhat_q[i];
    qhat_q[i] += ts.apply_exact(qh);
    kint_q[i] = k64 + ts_kdl[i].apply_exact(sz);
    return j;
  }

  /// tanh(k |r_hat_i|) in Q30 for a float gain k >= 0 (Gain kr = from(k, fv, 26)).
  std::uint32_t tanh_abs_r(std::size_t i, const fx::Gain& kr) const {
    const std::int32_t ar = r[i] < 0 ? -r[i] : r[i];
    const std::int64_t t = kr.apply(ar, std::int64_t{9} << 26);
    return t >= (std::int64_t{9} << 26) ? 1u << 30 : fx::tanh_q26(static_cast<std::uint32_t>(t));
  }

  /// |r_hat|^2 in Q(2 fv - 2): N squares below 2^62, each divided by 4.
  std::uint64_t r_norm2() const {
    std::uint64_t s = 0;
    for (std::size_t i = 0; i < N; ++i) s += static_cast<std::uint64_t>(static_cast<std::int64_t>(r[i]) * r[i]) >> 2;
    return s;
  }
};

}  // namespace snarc::core::fast
