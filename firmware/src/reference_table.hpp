// The periodic reference as a table: one period of the figure eight in K quintic Hermite
// pieces, built once at start-up from the double reference (Figure8, K evaluations) and then
// evaluated per sample in fixed point (Horner with 32 x 32 -> 64 multiplies, about 500
// instructions for two joints on the M3 instead of about 2,800 for the float Horner of 70
// soft-float operations, and 28,000 for the double IK and Jacobians). The sample index k gives
// the phase exactly: phase = k * round(Ts / T 2^64) mod 2^64, so there is no drift and no
// large float time.
//
// Each piece matches q, qd and qdd of the reference at both of its knots (C2 across knots);
// its error inside the piece is O(h^6 q^(6)), O(h^5), O(h^4) for q, qd, qdd (h = T / K),
// measured against the double reference by tests/firmware (FirmwareReferenceTable.*).
// Only for a periodic reference: a path with a ramp-in (t_ramp > 0) is refused.
//
// Fixed point (formats chosen by build() from the table's own coefficients):
//   c0 (the value at the knot) in Q(F0), c1 in Q(F1), c2..c5 in Q(F2), each format the largest
//   with its bound times 2^F <= 2^30: for F2 the largest of sum_(k>=2) |c_k|, sum k |c_k| and
//   sum k (k - 1) |c_k| over the pieces (every Horner partial sum and every k c_k, k (k - 1) c_k
//   of c2..c5 is bounded by these, so nothing overflows 32 bits), for F1 |c1| plus the first
//   two, for F0 max |c0|; F0 <= F1 <= F2. tau in Q31 (exact: the phase's next 31 bits); each
//   product tau p rounded, Q(F2) sums moved to Q(F1) rounded. 1/h and 1/h^2 as 31-bit
//   mantissas (double precision) with one int64 product per derivative; each result rounded
//   once to float (ties to even).
// Error of the fixed-point evaluation against the same polynomial in exact arithmetic, before
// the final rounding to float (half an ulp), with u_F = 2^-(F+1):
//   q:   u_F0 + 3 u_F1 + 7 u_F2,   qd: (2 u_F1 + 17 u_F2) / h,   qdd: 43 u_F2 / h^2
// (coefficients, then products). At the scenario (K = 256): F0 = 28, F1 = 34, F2 = 39 and
// 1/h = 40.7 /s give 2.0e-9 rad, 3.0e-9 rad/s and 6.5e-8 rad/s^2 at most (every rounding
// aligned); the float Horner rounded each coefficient and operation to 24 bits instead. The
// tests keep the documented bounds on the whole table error (interpolation + evaluation +
// float output).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "control_setup.hpp"
#include "loop_convert.hpp"
#include "reference.hpp"
#include "snarc/core/fast/fixed.hpp"

namespace snarc::fw {

template <std::size_t K>
class ReferenceTable {
  static_assert(K >= 4 && (K & (K - 1)) == 0, "K is a power of two (the phase's top bits index it)");
  static_assert(std::is_same_v<Scalar, float>, "the table rounds its fixed-point results to float");

 public:
  static constexpr int kIndexBits = std::countr_zero(K);

  /// Tabulates one period of `ref` for the sample period `ts` (s); false when the path is not
  /// periodic from t = 0, leaves the workspace at a knot, or its coefficients have no format.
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
    // Two passes over the knots (no double table in RAM): the coefficients' formats, then
    // the fixed-point coefficients.
    double b0 = 0.0, b1 = 0.0, b2 = 0.0;
    const bool built = for_each_piece(ref, h, [&](std::size_t, std::size_t, const Coeffs& c) {
      double s0 = 0.0, s1 = 0.0, s2 = 0.0;
      for (int j = 2; j < 6; ++j) {
        const double ac = std::fabs(c[static_cast<std::size_t>(j)]);
        s0 += ac;
        s1 += j * ac;
        s2 += j * (j - 1) * ac;
      }
      b0 = std::fmax(b0, std::fabs(c[0]));
      b1 = std::fmax(b1, std::fabs(c[1]) + std::fmax(s0, s1));
      b2 = std::fmax(b2, std::fmax(s0, std::fmax(s1, s2)));
    });
    if (!built || !(b2 > 0.0 && b1 > 0.0)) return false;
    auto frac = [](double bound) { return static_cast<int>(std::floor(std::log2(0x1p30 / bound))); };
    f2_ = frac(b2);
    f1_ = std::min(frac(b1), f2_);
    f0_ = b0 > 0.0 ? std::min(frac(b0), f1_) : f1_;
    if (f0_ < 0 || f1_ - f0_ > 31 || f2_ - f1_ > 31 || f2_ > 90) return false;
    (void)for_each_piece(ref, h, [&](std::size_t k, std::size_t i, const Coeffs& c) {
      for (std::size_t j = 0; j < 6; ++j)
        c_[k][i][j] = static_cast<std::int32_t>(std::llround(std::ldexp(c[j], j == 0 ? f0_ : (j == 1 ? f1_ : f2_))));
    });
    inv_h_ = Mantissa31::of(1.0 / h);
    inv_h2_ = Mantissa31::of(1.0 / (h * h));
    return true;
  }

  /// The reference at sample k (t = k Ts): q, qd, qdd in float; q_exact = q in double.
  void at_sample(std::uint64_t k, ScalarReference& out) const {
    const std::uint64_t phase = k * inc_;  // mod 2^64: the fraction of the period
    const auto piece = static_cast<std::size_t>(phase >> (64 - kIndexBits));
    // tau in Q31: the next 31 bits of the phase.
    const auto tau = static_cast<std::int32_t>((phase << kIndexBits) >> 33);
    // tau p rounded, in the format of p.
    auto mul = [tau](std::int32_t p) {
      return static_cast<std::int32_t>((static_cast<std::int64_t>(p) * tau + (std::int64_t{1} << 30)) >> 31);
    };
    // Q(F2) -> Q(F1), rounded.
    const int s21 = f2_ - f1_;
    const std::int32_t half21 = (std::int32_t{1} << s21) >> 1;
    auto to_f1 = [s21, half21](std::int32_t v) { return (v + half21) >> s21; };
    for (std::size_t i = 0; i < kN; ++i) {
      const auto& c = c_[piece][i];
      const std::int32_t p2 = c[2] + mul(c[3] + mul(c[4] + mul(c[5])));                  // Q(F2)
      const std::int32_t pd = 2 * c[2] + mul(3 * c[3] + mul(4 * c[4] + mul(5 * c[5])));  // Q(F2)
      const std::int32_t d2 = 2 * c[2] + mul(6 * c[3] + mul(12 * c[4] + mul(20 * c[5])));
      const std::int32_t p1 = c[1] + to_f1(mul(p2));  // Q(F1)
      const std::int32_t d1 = c[1] + to_f1(mul(pd));
      const std::int64_t q = (static_cast<std::int64_t>(c[0]) << (f1_ - f0_)) + mul(p1);
      out.q[i] = core::fast::fx::to_float_even(q, f1_);
      out.qd[i] = core::fast::fx::to_float_even(static_cast<std::int64_t>(d1) * inv_h_.m, f1_ + inv_h_.e);
      out.qdd[i] = core::fast::fx::to_float_even(static_cast<std::int64_t>(d2) * inv_h2_.m, f2_ + inv_h2_.e);
      out.q_exact[i] = static_cast<double>(out.q[i]);
    }
  }

  /// Bytes of the coefficient table.
  static constexpr std::size_t table_bytes() { return sizeof(std::int32_t) * K * kN * 6; }
  /// Fractional bits of c0, c1 and c2..c5 (see the file comment).
  int frac(std::size_t j) const { return j == 0 ? f0_ : (j == 1 ? f1_ : f2_); }

 private:
  using Coeffs = std::array<double, 6>;

  // f(k, i, c) for piece k and joint i with the coefficients c of the quintic Hermite on tau in
  // [0, 1] (values, h * slopes, h^2 * curvatures at both ends); false when a knot fails.
  template <class F>
  static bool for_each_piece(const Figure8& ref, double h, F&& f) {
    JointReference a, b;
    if (!ref.eval(0.0, a)) return false;
    for (std::size_t k = 0; k < K; ++k) {
      if (!ref.eval(static_cast<double>(k + 1) * h, b)) return false;
      for (std::size_t i = 0; i < kN; ++i) {
        const double p0 = a.q[i], v0 = h * a.qd[i], a0 = h * h * a.qdd[i];
        const double p1 = b.q[i], v1 = h * b.qd[i], a1 = h * h * b.qdd[i];
        const double dp = p1 - p0;
        f(k, i, Coeffs{p0, v0, 0.5 * a0, 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1,
                       -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1, 6.0 * dp - 3.0 * (v0 + v1) - 0.5 * (a0 - a1)});
      }
      a = b;
    }
    return true;
  }

  std::array<std::array<std::array<std::int32_t, 6>, kN>, K> c_{};
  std::uint64_t inc_ = 0;
  int f0_ = 0, f1_ = 0, f2_ = 0;
  Mantissa31 inv_h_{}, inv_h2_{};  ///< 1/h, 1/h^2
};

}  // namespace snarc::fw
