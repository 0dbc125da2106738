// Saturations of the fast controller (snarc::core::fast) in fixed point: the same functions as
// snarc::core::Saturation (identity, tanh type M tanh(x/M), and (29)), evaluated with integer
// arithmetic between one float -> fixed and one fixed -> float conversion.
//
// Method, for |x| > L (the tanh type is (29) with L = 0, w = M):
//   s(x) = sign(x) (L + w tanh((|x| - L) / w)),  w = M - L.
// |x| is taken to Q(f), f the largest with (L + 9 w) 2^f <= 2^30 (so every operand fits 32
// bits); (|x| - L) / w to Q26 by one multiply with a precomputed reciprocal; tanh by
// fx::tanh_q26; L + w tanh in Q(f), capped at floor(M 2^f); rounded to float. |x| >= L + 9 w
// gives +-M (1 - tanh 9 = 3.0e-8). |x| <= L gives x exactly; NaN passes through.
// Error against the exact s in double (tests/core/fast/test_fixed_saturation.cpp):
//   |s_fast(x) - s(x)| <= w (kTanhAbsError + 2^-26) + 2.5 2^-f + ulp(M)/2 <= kSaturationRelError M,
// and |s_fast(x)| <= M exactly.
#pragma once

#include <cmath>
#include <cstdint>

#include "snarc/core/fast/fixed.hpp"
#include "snarc/core/saturation.hpp"

namespace snarc::core::fast {

/// Documented (and tested) error of FastSaturation::value, relative to the level M.
inline constexpr double kSaturationRelError = 3e-7;

/// One joint's saturation with its fixed-point constants (see the file comment).
struct FastSaturation {
  SaturationKind kind = SaturationKind::Identity;
  float M = 1.0f;
  std::uint32_t l_bits = 0;    ///< bits of L: |x| <= L is an integer compare
  std::uint32_t top_bits = 0;  ///< bits of L + 9 w: above, s = +-M
  std::uint32_t m_bits = 0;    ///< bits of M
  int frac = 0;                ///< f: |x| in Q(f)
  std::int32_t Lq = 0, Wq = 0, Mq = 0;  ///< round(L 2^f), round(w 2^f), floor(M 2^f)
  std::uint32_t mul = 0;       ///< (|x| 2^f - Lq) mul >> shift = (|x| - L) / w in Q26
  int shift = 0;
  float Lf = 0.0f;             ///< L
  // value_q's input format Q(fin): frac - fin, and L (floor), L + 9 w (ceil, <= 2^31), M (floor).
  int fin_shift = 0;
  std::uint32_t l_in = 0, top_in = 0;
  std::int32_t m_in = 0;

  /// Constants for `s` (a validated saturation: M > 0, 0 <= L < M for (29)).
  static FastSaturation from(const Saturation<float>& s) {
    FastSaturation f;
    f.kind = s.kind;
    f.M = s.M;
    if (s.kind == SaturationKind::Identity) return f;
    const double M = static_cast<double>(s.M);
    const double L = s.kind == SaturationKind::LinearTanh ? static_cast<double>(s.L) : 0.0;
    f.Lf = static_cast<float>(L);
    const double w = M - L;
    f.l_bits = fx::bits(static_cast<float>(L));
    const double top = L + 9.0 * w;
    f.top_bits = fx::bits(static_cast<float>(top));
    f.m_bits = fx::bits(s.M);
    // The float top may round up: 2^-20 of headroom keeps |x| 2^f below 2^30 (1 + 2^-20).
    f.frac = static_cast<int>(std::floor(std::log2(0x1p30 / (top * (1.0 + 0x1p-20)))));
    f.Lq = static_cast<std::int32_t>(std::llround(std::ldexp(L, f.frac)));
    f.Wq = static_cast<std::int32_t>(std::llround(std::ldexp(w, f.frac)));
    f.Mq = static_cast<std::int32_t>(std::floor(std::ldexp(M, f.frac)));
    // mul in [2^31, 2^32): one 32 x 32 -> 64 multiply and a shift.
    const double g = std::ldexp(1.0, 26 - f.frac) / w;
    f.shift = 31 - std::ilogb(g);
    double m = std::round(std::ldexp(g, f.shift));
    if (m >= 0x1p32) {
      --f.shift;
      m = std::round(std::ldexp(g, f.shift));
    }
    f.mul = static_cast<std::uint32_t>(m);
    return f;
  }

  /// s(x); |s(x)| <= M.
  float value(float x) const {
    if (kind == SaturationKind::Identity) return x;
    const std::uint32_t b = fx::bits(x), ax = b & 0x7FFFFFFFu;
    if (ax <= l_bits) return x;
    if (ax >= top_bits) return ax > 0x7F800000u ? x : fx::from_bits((b & 0x80000000u) | m_bits);
    // |x| >= L rounds to at least Lq.
    const auto a = static_cast<std::uint32_t>(fx::to_fixed(fx::from_bits(ax), frac, 0x7FFFFFFF));
    return fx::from_bits((b & 0x80000000u) | fx::bits(fx::to_float(branch_q(a), frac)));
  }

  /// |s| in Q(frac) for a = |x| 2^frac in [Lq, Lq + 9 Wq] (L + w tanh((|x| - L)/w), capped).
  std::uint32_t branch_q(std::uint32_t a) const {
    const std::uint32_t d = a > static_cast<std::uint32_t>(Lq) ? a - static_cast<std::uint32_t>(Lq) : 0u;
    const auto t = static_cast<std::uint32_t>((static_cast<std::uint64_t>(d) * mul) >> shift);  // < 9.01 2^26
    const std::uint64_t r = static_cast<std::uint64_t>(Lq) + ((static_cast<std::uint64_t>(static_cast<std::uint32_t>(Wq)) * fx::tanh_q26(t)) >> 30);
    return r > static_cast<std::uint64_t>(Mq) ? static_cast<std::uint32_t>(Mq) : static_cast<std::uint32_t>(r);
  }

  /// Bound of the fixed input of value_frac: round((L + 9 w) 2^frac) (<= 2^30 + 10).
  std::int64_t top_q() const { return static_cast<std::int64_t>(Lq) + 9 * static_cast<std::int64_t>(Wq); }

  /// s(x) as a float for x given in Q(frac), |x| <= top_q() (a bounded kind): no float input.
  float value_frac(std::int64_t x) const {
    const std::uint64_t ax = x < 0 ? 0u - static_cast<std::uint64_t>(x) : static_cast<std::uint64_t>(x);
    float r = 0.0f;
    if (ax <= static_cast<std::uint64_t>(Lq)) return fx::to_float_signed(x, frac);
    if (ax >= static_cast<std::uint64_t>(top_q())) r = M;
    else r = fx::to_float(branch_q(static_cast<std::uint32_t>(ax)), frac);
    return x < 0 ? -r : r;
  }

  /// value_frac in Q(frac), without the float: x for |x| <= L, floor(M 2^frac) from L + 9 w
  /// on (value_frac: M itself, 2^-frac more at most).
  std::int64_t value_frac_q(std::int64_t x) const {
    const std::uint64_t ax = x < 0 ? 0u - static_cast<std::uint64_t>(x) : static_cast<std::uint64_t>(x);
    if (ax <= static_cast<std::uint64_t>(Lq)) return x;
    const std::int64_t r = ax >= static_cast<std::uint64_t>(top_q()) ? Mq : branch_q(static_cast<std::uint32_t>(ax));
    return x < 0 ? -r : r;
  }

  /// The constants of value_q for inputs in Q(fin); false (not supported) when M 2^fin >= 2^30
  /// or |frac - fin| > 30.
  bool set_input_format(int fin) {
    fin_shift = frac - fin;
    if (kind == SaturationKind::Identity) return true;
    const double md = static_cast<double>(M), ld = static_cast<double>(Lf);
    if (std::ldexp(md, fin) >= 0x1p30 || fin_shift > 30 || fin_shift < -30) return false;
    l_in = static_cast<std::uint32_t>(std::floor(std::ldexp(ld, fin)));
    const double top = std::ceil(std::ldexp(ld + 9.0 * (md - ld), fin));
    top_in = top >= 0x1p31 ? 0x80000000u : static_cast<std::uint32_t>(top);
    m_in = static_cast<std::int32_t>(std::floor(std::ldexp(md, fin)));
    return true;
  }

  /// s(x) for x in Q(fin) (|x| <= 2^30), the result in Q(fin); set_input_format(fin) first.
  std::int32_t value_q(std::int32_t x) const {
    if (kind == SaturationKind::Identity) return x;
    const std::uint32_t ax = x < 0 ? 0u - static_cast<std::uint32_t>(x) : static_cast<std::uint32_t>(x);
    if (ax <= l_in) return x;
    std::int32_t r = m_in;
    if (ax < top_in) {
      // |x| to Q(frac) (below L + 9 w, so < 2^30), the branch, back to Q(fin) rounded.
      const std::uint32_t a = fin_shift >= 0 ? ax << fin_shift : (ax + ((1u << -fin_shift) >> 1)) >> -fin_shift;
      const std::uint32_t s = branch_q(a);
      r = static_cast<std::int32_t>(fin_shift >= 0 ? (s + ((1u << fin_shift) >> 1)) >> fin_shift : s << -fin_shift);
    }
    return x < 0 ? -r : r;
  }
};

}  // namespace snarc::core::fast
