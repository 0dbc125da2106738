// Generalized saturation functions (Definition 1, Lemma 1) and the linear-tanh function of
// eq. (29). One `Saturation` value describes the function of one joint.
#pragma once

#include "snarc/core/math.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core {

/// Which member of the generalized-saturation family a joint uses.
enum class SaturationKind : int {
  Identity = 0,  ///< s(x) = x. Not bounded: for comparison only, never certified.
  Tanh = 1,      ///< s(x) = M tanh(x / M): slope 1 at 0, bound M.
  LinearTanh = 2 ///< eq. (29): linear for |x| <= L, tanh outside, bound M, 0 < L < M.
};

/// Parameters of one joint's saturation function. Units are those of its argument.
template <class Scalar>
struct Saturation {
  SaturationKind kind = SaturationKind::LinearTanh;
  Scalar M = Scalar(1);    ///< bound, |s(x)| < M (Tanh, LinearTanh).
  Scalar L = Scalar(0.5);  ///< linear zone half-width (LinearTanh only), 0 < L < M.

  /// Ok, or which rule the parameters break.
  [[nodiscard]] Status validate() const {
    if (kind == SaturationKind::Identity) return Status::Ok;
    if (!math::isfinite(M) || !(M > Scalar(0))) return Status::InvalidSaturationBound;
    if (kind == SaturationKind::LinearTanh && (!math::isfinite(L) || !(L > Scalar(0)) || !(L < M)))
      return Status::InvalidSaturationKnee;
    return Status::Ok;
  }

  /// True when the function is bounded (so it may enter a torque certificate).
  constexpr bool bounded() const { return kind != SaturationKind::Identity; }

  /// Supremum of |s(x)|: M for the bounded kinds (never reached), +inf-like max for identity.
  constexpr Scalar bound() const { return M; }

  /// s'_M of Lemma 1 item 3: the largest slope. All three members have slope <= 1.
  constexpr Scalar max_slope() const { return Scalar(1); }

  /// s(x).
  Scalar value(Scalar x) const {
    switch (kind) {
      case SaturationKind::Identity: return x;
      case SaturationKind::Tanh: return M * math::tanh(x / M);
      case SaturationKind::LinearTanh: {
        // (29): identity inside [-L, L], shifted and scaled tanh outside; C1 at +-L.
        const Scalar w = M - L;
        if (x > L) return L + w * math::tanh((x - L) / w);
        if (x < -L) return -L + w * math::tanh((x + L) / w);
        return x;
      }
    }
    return x;
  }

  /// ds/dx at x, in (0, 1].
  Scalar derivative(Scalar x) const {
    switch (kind) {
      case SaturationKind::Identity: return Scalar(1);
      case SaturationKind::Tanh: return sech2(x / M);
      case SaturationKind::LinearTanh: {
        const Scalar w = M - L;
        if (x > L) return sech2((x - L) / w);
        if (x < -L) return sech2((x + L) / w);
        return Scalar(1);
      }
    }
    return Scalar(1);
  }

  /// sech^2(u) = 4 e^{-2|u|} / (1 + e^{-2|u|})^2: stays positive where 1 - tanh^2 rounds to 0.
  static Scalar sech2(Scalar u) {
    const Scalar e = math::exp(Scalar(-2) * math::abs(u));
    return Scalar(4) * e / ((Scalar(1) + e) * (Scalar(1) + e));
  }
};

/// Element-wise s(x) = [s_1(x_1) ... s_n(x_n)] with per-joint functions.
template <class Scalar, std::size_t N>
inline Vec<Scalar, N> saturate(const Vec<Scalar, N>& x,
                               const std::array<Saturation<Scalar>, N>& s) {
  Vec<Scalar, N> y{};
  for (std::size_t i = 0; i < N; ++i) y[i] = s[i].value(x[i]);
  return y;
}

}  // namespace snarc::core
