// Parameters of the controller (10)-(13) with the observer (15)-(16): a plain struct with
// in-class defaults and validate(). Gains are those of the paper's symbols; output units are
// those of the actuator command (V in the paper's experiment, N m for a torque interface).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "snarc/core/certificate.hpp"
#include "snarc/core/gain_conditions.hpp"
#include "snarc/core/math.hpp"
#include "snarc/core/observer.hpp"
#include "snarc/core/projection.hpp"
#include "snarc/core/rbf.hpp"
#include "snarc/core/saturation.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core {

/// gamma_d(t) = gamma_inf + (gamma_0 - gamma_inf) exp(-t / tau); tau = 0 means constant gamma_0.
template <class Scalar>
struct GammaD {
  Scalar gamma0 = Scalar(150);
  Scalar gamma_inf = Scalar(150);
  Scalar tau = Scalar(0);  ///< s; 0: constant

  [[nodiscard]] Status validate() const {
    if (!math::isfinite(gamma0) || !(gamma0 > Scalar(0)) || !math::isfinite(gamma_inf) ||
        !(gamma_inf > Scalar(0)) || !math::isfinite(tau) || tau < Scalar(0))
      return Status::InvalidGammaD;
    return Status::Ok;
  }
  /// gamma_d at time t (s); t below 0 is treated as 0.
  Scalar value(Scalar t) const {
    if (!(tau > Scalar(0))) return gamma0;
    const Scalar tt = t > Scalar(0) ? t : Scalar(0);
    return gamma_inf + (gamma0 - gamma_inf) * math::exp(-tt / tau);
  }
};

/// How step() treats inputs it cannot trust (see Controller step()).
template <class Scalar>
struct SafetyLimits {
  Scalar input_limit = Scalar(1e4);        ///< |q|, |q_d|, |qd_d|, |qdd_d| above this: rejected
  Scalar jump_limit = Scalar(0.5);         ///< |q - qhat| above this (rad): encoder glitch
  Scalar max_sample_period = Scalar(0.1);  ///< Ts above this (s): rejected
  std::uint32_t hold_limit = 20;           ///< bad samples in a row that hold the last command;
                                           ///< after that the output is zero until a good sample

  [[nodiscard]] Status validate() const {
    if (!math::isfinite(input_limit) || !(input_limit > Scalar(0)) || !math::isfinite(jump_limit) ||
        !(jump_limit > Scalar(0)) || !math::isfinite(max_sample_period) || !(max_sample_period > Scalar(0)))
      return Status::InvalidSafetyLimit;
    return Status::Ok;
  }
};

/// Everything the controller needs, for N joints and a network of capacity L.
template <class Scalar, std::size_t N, std::size_t L>
struct ControllerParams {
  using Network = RbfNetwork<Scalar, N, L>;
  /// s in (5)-(8), (13), (15)-(16): saturation of tracking and observation errors (rad).
  std::array<Saturation<Scalar>, N> error_sat = filled_sat(Scalar(0.5), Scalar(0.25));
  /// Outer s of (10): saturation of the feedback term, bound M_i in output units.
  std::array<Saturation<Scalar>, N> control_sat = filled_sat(Scalar(12), Scalar(8));
  Mat<Scalar, N, N> K1 = diag(filled<Scalar, N>(Scalar(1)));  ///< symmetric positive definite
  Vec<Scalar, N> Lambda = filled<Scalar, N>(Scalar(40));      ///< diagonal of Lambda, 1/s
  Vec<Scalar, N> kd = filled<Scalar, N>(Scalar(18));         ///< diagonal of K_d (observer), 1/s
  Vec<Scalar, N> Gamma_W = filled<Scalar, N>(Scalar(2));      ///< diagonal of Gamma_W in (11)
  Scalar gamma_alpha = Scalar(0.1);                           ///< (12)
  GammaD<Scalar> gamma_d{};                                   ///< (10)
  Scalar nu = Scalar(0.2785);                                 ///< Lemma 2: nu = exp(-(nu + 1))
  RbfNetwork<Scalar, N, L> network{};                         ///< (3)-(4)
  WeightSet<Scalar, N, L> weight_set{};                       ///< projection set of W_hat (11)
  Scalar alpha_bar = Scalar(1);                               ///< alpha_hat in [0, alpha_bar] (12)
  Scalar alpha0 = Scalar(0);                                  ///< alpha_hat(0)
  /// How the observer integral (16) starts (see observer.hpp); used by reset(q0, qd_d0).
  ObserverStart observer_start = ObserverStart::IntegralZero;
  /// sup_t ||sigma(x_d(t))|| used by the certificate and enforced at run time (sigma is scaled
  /// down if ever larger). 0 means sqrt(count), the bound for any input.
  Scalar sigma_sup = Scalar(0);
  /// sup_t ||sigma(x_d(t))||_1, used likewise for the Box set. 0 means derived:
  /// sqrt(count) sigma_sup when sigma_sup is set (||s||_1 <= sqrt(l) ||s||_2), else count.
  Scalar sigma_sup1 = Scalar(0);
  Vec<Scalar, N> output_limit = filled<Scalar, N>(Scalar(24));  ///< actuator limit per joint
  bool allow_uncertified = false;  ///< accept a certificate above output_limit (or unbounded)
  SafetyLimits<Scalar> safety{};

  /// sigma_sup in effect.
  Scalar effective_sigma_sup() const {
    const Scalar all = math::sqrt(static_cast<Scalar>(network.count));
    return sigma_sup > Scalar(0) ? math::min(sigma_sup, all) : all;
  }

  /// sigma_sup1 in effect: the given value, else sqrt(count) sigma_sup, at most count.
  Scalar effective_sigma_sup1() const {
    const Scalar all = static_cast<Scalar>(network.count);
    if (sigma_sup1 > Scalar(0)) return math::min(sigma_sup1, all);
    if (sigma_sup > Scalar(0)) return math::min(math::sqrt(all) * sigma_sup, all);
    return all;
  }

  /// The a priori output bound of these parameters.
  Certificate<Scalar, N> certificate() const {
    return certify(control_sat, weight_set, effective_sigma_sup(), effective_sigma_sup1(), alpha_bar);
  }

  /// Ok, or the first rule broken; `joint` (if given) receives the offending joint index when
  /// the rule is per joint.
  [[nodiscard]] Status validate(std::size_t* joint = nullptr) const {
    for (std::size_t i = 0; i < N; ++i) {
      if (joint) *joint = i;
      if (Status s = error_sat[i].validate(); !ok(s)) return s;
      if (Status s = control_sat[i].validate(); !ok(s)) return s;
      if (!math::isfinite(Lambda[i]) || !(Lambda[i] > Scalar(0))) return Status::InvalidGain;
      if (!math::isfinite(kd[i]) || !(kd[i] > Scalar(0))) return Status::InvalidGain;
      if (!math::isfinite(Gamma_W[i]) || Gamma_W[i] < Scalar(0)) return Status::InvalidGain;
      if (!math::isfinite(output_limit[i]) || !(output_limit[i] > Scalar(0))) return Status::InvalidActuatorLimit;
    }
    if (joint) *joint = 0;
    if (!symmetric_positive_definite(K1)) return Status::InvalidGain;
    if (!math::isfinite(gamma_alpha) || gamma_alpha < Scalar(0)) return Status::InvalidGain;
    if (!math::isfinite(nu) || !(nu > Scalar(0))) return Status::InvalidGain;
    if (Status s = gamma_d.validate(); !ok(s)) return s;
    if (Status s = network.validate(); !ok(s)) return s;
    if (Status s = weight_set.validate(); !ok(s)) return s;
    if (!math::isfinite(alpha_bar) || !(alpha_bar > Scalar(0)) || !math::isfinite(alpha0) ||
        alpha0 < Scalar(0) || alpha0 > alpha_bar || !math::isfinite(sigma_sup) || sigma_sup < Scalar(0) ||
        !math::isfinite(sigma_sup1) || sigma_sup1 < Scalar(0))
      return Status::InvalidProjectionBound;
    if (Status s = safety.validate(); !ok(s)) return s;
    if (observer_start != ObserverStart::IntegralZero && observer_start != ObserverStart::EstimateAtRest)
      return Status::InvalidGain;
    if (Status s = check_condition_26(Lambda); !ok(s)) return s;
    // The certificate must fit the actuator unless the user explicitly allows otherwise.
    const Certificate<Scalar, N> c = certificate();
    std::size_t bad = 0;
    if (!allow_uncertified && (!c.bounded || !c.within(output_limit, &bad))) {
      if (joint) *joint = bad;
      return Status::CertificateExceedsLimit;
    }
    return Status::Ok;
  }

  /// Upper bound of k_1M = lambda_max(K1): the largest absolute row sum (Gershgorin), exact
  /// for diagonal K1.
  Scalar k1_max_bound() const {
    Scalar m{0};
    for (std::size_t i = 0; i < N; ++i) {
      Scalar r{0};
      for (std::size_t j = 0; j < N; ++j) r += math::abs(K1[i][j]);
      m = r > m ? r : m;
    }
    return m;
  }

  /// (27)-(28) for these gains and user-supplied model bounds: s'_MM from control_sat (the
  /// outer saturation of (10)), k_1M bounded by k1_max_bound(), K_d = diag(kd) (see
  /// check_conditions_27_28 for unequal kd_i).
  [[nodiscard]] Status check_gain_conditions_27_28(const ModelBounds<Scalar>& b) const {
    return check_conditions_27_28(control_sat, k1_max_bound(), kd, b);
  }

  /// Per-joint saturations of one kind with bound M and knee L (L used by LinearTanh only).
  static std::array<Saturation<Scalar>, N> filled_sat(Scalar m, Scalar l,
                                                      SaturationKind kind = SaturationKind::LinearTanh) {
    std::array<Saturation<Scalar>, N> s{};
    for (auto& e : s) e = Saturation<Scalar>{kind, m, l};
    return s;
  }

  /// Symmetric and positive definite, by a plain Cholesky factorisation.
  static bool symmetric_positive_definite(const Mat<Scalar, N, N>& a) {
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = 0; j < N; ++j)
        if (!math::isfinite(a[i][j]) || a[i][j] != a[j][i]) return false;
    Mat<Scalar, N, N> l{};
    for (std::size_t j = 0; j < N; ++j) {
      Scalar d = a[j][j];
      for (std::size_t k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
      if (!(d > Scalar(0))) return false;
      l[j][j] = math::sqrt(d);
      for (std::size_t i = j + 1; i < N; ++i) {
        Scalar s = a[i][j];
        for (std::size_t k = 0; k < j; ++k) s -= l[i][k] * l[j][k];
        l[i][j] = s / l[j][j];
      }
    }
    return true;
  }
};

}  // namespace snarc::core
