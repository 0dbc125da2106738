// The periodic reference as a table: one period of the figure eight in K quintic Hermite
// pieces, built once at start-up from the double reference (Figure8, K evaluations) and then
// evaluated per sample in float (Horner, about 70 soft-float operations for two joints,
// instead of the double IK and Jacobians). The sample index k gives the phase exactly:
// phase = k * round(Ts / T 2^64) mod 2^64, so there is no drift and no large float time.
//
// Each piece matches q, qd and qdd of the reference at both of its knots (C2 across knots);
// its error inside the piece is O(h^6 q^(6)), O(h^5), O(h^4) for q, qd, qdd (h = T / K),
// measured against the double reference by tests/firmware (FirmwareReferenceTable.*).
// Only for a periodic reference: a path with a ramp-in (t_ramp > 0) is refused.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "control_setup.hpp"
#include "reference.hpp"

namespace snarc::fw {

template <std::size_t K>
class ReferenceTable {
  static_assert(K >= 4 && (K & (K - 1)) == 0, "K is a power of two (the phase's top bits index it)");

 public:
  static constexpr int kIndexBits = std::countr_zero(K);

  /// Tabulates one period of `ref` for the sample period `ts` (s); false when the path is not
  /// periodic from t = 0 or leaves the workspace at a knot.
  bool build(const Figure8& ref, double ts) {
    if (ref.params.t_ramp != 0.0) return false;
    const double period = ref.period(), h = period / static_cast<double>(K);
    // Phase increment per sample in units of 2^-64 of a period: the double ts / period,
    // all 53 bits of it (x = m 2^(e - 53), m < 2^53; inc = m 2^(e + 11)).
    const double x = ts / period;
    if (!(x > 0.0 && x < 1.0)) return false;
    int e = 0;
    const auto m = static_cast<std::uint64_t>(std::ldexp(std::frexp(x, &e), 53));
    inc_ = e + 11 >= 0 ? m << (e + 11) : m >> -(e + 11);
    inv_h_ = static_cast<Scalar>(1.0 / h);
    inv_h2_ = static_cast<Scalar>(1.0 / (h * h));
    JointReference a, b;
    if (!ref.eval(0.0, a)) return false;
    for (std::size_t k = 0; k < K; ++k) {
      if (!ref.eval(static_cast<double>(k + 1) * h, b)) return false;
      for (std::size_t i = 0; i < kN; ++i) {
        // Quintic Hermite on tau in [0, 1]: values, h * slopes, h^2 * curvatures at both ends.
        const double p0 = a.q[i], v0 = h * a.qd[i], a0 = h * h * a.qdd[i];
        const double p1 = b.q[i], v1 = h * b.qd[i], a1 = h * h * b.qdd[i];
        const double dp = p1 - p0;
        auto& c = c_[k][i];
        c[0] = static_cast<Scalar>(p0);
        c[1] = static_cast<Scalar>(v0);
        c[2] = static_cast<Scalar>(0.5 * a0);
        c[3] = static_cast<Scalar>(10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1);
        c[4] = static_cast<Scalar>(-15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1);
        c[5] = static_cast<Scalar>(6.0 * dp - 3.0 * (v0 + v1) - 0.5 * (a0 - a1));
      }
      a = b;
    }
    return true;
  }

  /// The reference at sample k (t = k Ts): q, qd, qdd in float; q_exact = q in double.
  void at_sample(std::uint64_t k, ScalarReference& out) const {
    const std::uint64_t phase = k * inc_;  // mod 2^64: the fraction of the period
    const auto piece = static_cast<std::size_t>(phase >> (64 - kIndexBits));
    // tau: the next 24 bits, exact in float.
    const Scalar tau = static_cast<Scalar>(static_cast<std::uint32_t>((phase << kIndexBits) >> 40)) * Scalar(0x1p-24);
    for (std::size_t i = 0; i < kN; ++i) {
      const auto& c = c_[piece][i];
      out.q[i] = c[0] + tau * (c[1] + tau * (c[2] + tau * (c[3] + tau * (c[4] + tau * c[5]))));
      const Scalar d1 = c[1] + tau * (Scalar(2) * c[2] + tau * (Scalar(3) * c[3] + tau * (Scalar(4) * c[4] + tau * (Scalar(5) * c[5]))));
      const Scalar d2 = Scalar(2) * c[2] + tau * (Scalar(6) * c[3] + tau * (Scalar(12) * c[4] + tau * (Scalar(20) * c[5])));
      out.qd[i] = d1 * inv_h_;
      out.qdd[i] = d2 * inv_h2_;
      out.q_exact[i] = static_cast<double>(out.q[i]);
    }
  }

  /// Bytes of the coefficient table.
  static constexpr std::size_t table_bytes() { return sizeof(Scalar) * K * kN * 6; }

 private:
  std::array<std::array<std::array<Scalar, 6>, kN>, K> c_{};
  std::uint64_t inc_ = 0;
  Scalar inv_h_ = 0, inv_h2_ = 0;
};

}  // namespace snarc::fw
