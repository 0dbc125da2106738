// Gain conditions of Theorem 1: (26) is checkable from the gains alone; (27)-(28) need bounds
// of the unknown model, which only a user who knows them can supply.
#pragma once

#include <array>
#include <cstddef>

#include "snarc/core/saturation.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core {

/// Model bounds for (27)-(28): lambda_d = lambda_min(D), lambda_m = lambda_min(M(q)) over q,
/// xi_1..xi_4 the constants of (19) and (25). lambda_M >= lambda_max(M(q)) over q is needed only
/// for unequal k_d,i (see check_conditions_27_28 with a vector k_d); 0: not known.
template <class Scalar>
struct ModelBounds {
  Scalar lambda_d = Scalar(0);
  Scalar lambda_m = Scalar(0);
  Scalar lambda_M = Scalar(0);
  Scalar xi1 = Scalar(0), xi2 = Scalar(0), xi3 = Scalar(0), xi4 = Scalar(0);
};

/// (26): lambda_min(Lambda) > 0.5, Lambda diagonal (1/s).
template <class Scalar, std::size_t N>
[[nodiscard]] Status check_condition_26(const Vec<Scalar, N>& lambda) {
  for (std::size_t i = 0; i < N; ++i)
    if (!(lambda[i] > Scalar(0.5))) return Status::GainCondition26Violated;
  return Status::Ok;
}

/// s'_MM of (27)-(28): the largest slope max_i s'_iM of the given saturations. Sat is any type
/// with `max_slope()` (core::Saturation, or a user's own member of the family).
template <class Scalar, std::size_t N, class Sat>
[[nodiscard]] Scalar largest_slope(const std::array<Sat, N>& sat) {
  Scalar s_mm{0};
  for (const auto& s : sat) s_mm = Scalar(s.max_slope()) > s_mm ? Scalar(s.max_slope()) : s_mm;
  return s_mm;
}

/// (27): lambda_d > s'_MM k_1M + 0.5 + 0.5 (xi1 + xi2), and
/// (28): k_d > (2 s'_MM k_1M + 0.5 + 0.5 (xi3 + xi4)) / lambda_m,
/// with k_1M = lambda_max(K1) (an upper bound k1_max is passed in; for diagonal K1 its largest
/// entry), kd in 1/s and s'_MM the largest slope (1/1) of the saturations given.
template <class Scalar>
[[nodiscard]] Status check_conditions_27_28(Scalar s_mm, Scalar k1_max, Scalar kd, const ModelBounds<Scalar>& b) {
  if (!(b.lambda_d > s_mm * k1_max + Scalar(0.5) + Scalar(0.5) * (b.xi1 + b.xi2)))
    return Status::GainCondition27Violated;
  if (!(b.lambda_m > Scalar(0)) ||
      !(kd > (Scalar(2) * s_mm * k1_max + Scalar(0.5) + Scalar(0.5) * (b.xi3 + b.xi4)) / b.lambda_m))
    return Status::GainCondition28Violated;
  return Status::Ok;
}

/// (27)-(28) with s'_MM taken from `control_sat`: the OUTER saturations of (10), those applied
/// to the feedback term s(K1 qd_o - K1 qd_r). In the proof (appendix, bound of E-dot) s'_MM
/// enters through |s(K1 r1) - s(K1 (r1 - r2))| <= s'_MM k_1M ||r2||, i.e. the slope of the
/// function applied to K1 (r1 - r2); the error saturation s(e), s(z) does not appear there.
/// Pass ControllerParams::control_sat, not error_sat.
template <class Scalar, std::size_t N, class Sat>
[[nodiscard]] Status check_conditions_27_28(const std::array<Sat, N>& control_sat, Scalar k1_max, Scalar kd,
                                            const ModelBounds<Scalar>& b) {
  return check_conditions_27_28(largest_slope<Scalar>(control_sat), k1_max, kd, b);
}

/// (27)-(28) with K_d = diag(kd). (28): in the proof K_d enters only through r2' = e'' - K_d r2
/// (derivative of (15)), i.e. the term -r2^T M(q) K_d r2 of E-dot where the paper has
/// -k_d r2^T M r2 <= -k_d lambda_m |r2|^2. M K_d is not symmetric, so k_d,m = min_i kd_i alone does
/// not bound it when M is not diagonal; with M = m I + E, K_d = k I + F about the midpoints,
/// r2^T M K_d r2 >= (k_d,m lambda_m - (k_d,M - k_d,m)(lambda_M - lambda_m) / 2) |r2|^2.
/// So (28) is checked with k_d,m - (k_d,M - k_d,m)(lambda_M - lambda_m) / (2 lambda_m): k_d,m when
/// lambda_M = lambda_m (M(q) = m I), exactly the paper's k_d when all kd_i are equal; unequal
/// kd_i without lambda_M >= lambda_m cannot be certified (GainCondition28Violated).
template <class Scalar, std::size_t N, class Sat>
[[nodiscard]] Status check_conditions_27_28(const std::array<Sat, N>& control_sat, Scalar k1_max,
                                            const Vec<Scalar, N>& kd, const ModelBounds<Scalar>& b) {
  Scalar lo = kd[0], hi = kd[0];
  for (std::size_t i = 1; i < N; ++i) {
    lo = kd[i] < lo ? kd[i] : lo;
    hi = kd[i] > hi ? kd[i] : hi;
  }
  if (!(hi > lo)) return check_conditions_27_28(control_sat, k1_max, lo, b);
  if (Status s = check_conditions_27_28(control_sat, k1_max, hi, b); !ok(s)) return s;
  if (!(b.lambda_m > Scalar(0)) || !(b.lambda_M >= b.lambda_m)) return Status::GainCondition28Violated;
  const Scalar k_eff = lo - (hi - lo) * (b.lambda_M - b.lambda_m) / (Scalar(2) * b.lambda_m);  // (28)
  return check_conditions_27_28(control_sat, k1_max, k_eff, b);
}

}  // namespace snarc::core
