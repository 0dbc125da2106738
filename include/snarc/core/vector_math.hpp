// Branch-free maths the compiler vectorises (no libm call, no table, no branch): exp for the
// Gaussians of the RBF layer. Used by the vector controller step (vector_step.hpp); the scalar
// path (math.hpp, libm) stays the reference and the MCU path.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <type_traits>
#include <utility>

namespace snarc::core::vmath {

/// a * b + c: one fused multiply-add (one instruction, one rounding) where the target has FMA
/// (x86-64-v3 and up: __FMA__), a * b + c otherwise (SSE2 baseline). Used for exp's polynomial,
/// where it makes the double vector step 1.3x faster; in the accumulating loops it made the
/// step slower (longer dependency chains), so they keep a * b + c. The two builds' vector steps
/// differ in the last bits there: tests/core/test_vector_step.cpp runs in both builds.
template <class Scalar>
inline Scalar mul_add(Scalar a, Scalar b, Scalar c) {
#ifdef __FMA__
  return __builtin_fma(a, b, c);
#else
  return a * b + c;
#endif
}
#ifdef __FMA__
template <>
inline float mul_add(float a, float b, float c) {
  return __builtin_fmaf(a, b, c);
}
#endif

namespace detail {
template <class Scalar>
struct ExpConst;
template <>
struct ExpConst<double> {
  using Bits = std::uint64_t;
  static constexpr double lo = -708.0;  // 2^n stays a normal number
  static constexpr double shifter = 6755399441055744.0;  // 1.5 * 2^52: rounds to an integer in the low bits
  static constexpr double ln2_hi = 0.693147180369123816490;  // ln 2, first 32 bits (n * ln2_hi is exact)
  static constexpr double ln2_lo = 1.90821492927058770002e-10;
  static constexpr int mant = 52;
  static constexpr double taylor[] = {1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0,
                                      1.0 / 362880.0,     1.0 / 40320.0,     1.0 / 5040.0,       1.0 / 720.0,
                                      1.0 / 120.0,        1.0 / 24.0,        1.0 / 6.0,          0.5,
                                      1.0,                1.0};
  static constexpr Bits bias = 1023;
};
template <>
struct ExpConst<float> {
  using Bits = std::uint32_t;
  static constexpr float lo = -87.0f;
  static constexpr float shifter = 12582912.0f;  // 1.5 * 2^23
  static constexpr float ln2_hi = 0.693145751953125f;  // 12 bits (n * ln2_hi is exact)
  static constexpr float ln2_lo = 1.428606765330187045e-06f;
  static constexpr int mant = 23;
  static constexpr float taylor[] = {1.0f / 5040.0f, 1.0f / 720.0f, 1.0f / 120.0f, 1.0f / 24.0f,
                                     1.0f / 6.0f,    0.5f,          1.0f,          1.0f};
  static constexpr Bits bias = 127;
};

// Horner from the highest degree (C::taylor[k] = 1 / (degree - k)!), unrolled at compile time
// so the caller's loop has no inner loop and vectorises.
template <class C, class Scalar, std::size_t... K>
inline Scalar horner(Scalar r, std::index_sequence<K...>) {
  Scalar p = C::taylor[0];
  ((p = mul_add(p, r, C::taylor[K + 1])), ...);
  return p;
}
}  // namespace detail

/// exp(x) for x <= 0 without branches: x is clamped to [lo, 0] (lo = -708 for double, -87 for
/// float, where 2^n is still normal), n = round(x / ln 2) by the 1.5 * 2^m shifter,
/// r = x - n ln 2 in two parts (|r| <= ln2 / 2), exp(r) by its Taylor polynomial (degree 13 for
/// double, 7 for float, Horner with mul_add), times 2^n built in the exponent bits.
/// Accuracy (tests/core/test_vector_step.cpp, against libm over [-708, 0] / [-87, 0]):
/// relative error <= 2 ulp, double and float (1.0 ulp measured over 2e6 points each). Below
/// lo it returns exp(lo) (an absolute error < 3.4e-308 / 1.7e-38); x > 0 is treated as 0 (returns 1); NaN gives an
/// unspecified finite value in [exp(lo), 1] (the controller checks its inputs before).
template <class Scalar>
inline Scalar exp_neg(Scalar x);

/// Lower end of exp_neg_core()'s domain: -708 (double), -87 (float).
template <class Scalar>
constexpr Scalar exp_neg_lo() {
  return detail::ExpConst<Scalar>::lo;
}

/// exp_neg() without the clamp: x must be in [exp_neg_lo(), 0]. A loop that clamps in a loop
/// of its own and calls this in the next vectorises under GCC's default -ftrapping-math (a
/// compare followed by arithmetic in one loop body is kept as a branch).
template <class Scalar>
inline Scalar exp_neg_core(Scalar x) {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>);
  using C = detail::ExpConst<Scalar>;
  using detail::horner;
  using Bits = typename C::Bits;
  constexpr Scalar log2e = Scalar(1.4426950408889634073599);
  const Scalar t = x * log2e + C::shifter;
  const Scalar n = t - C::shifter;
  const Scalar r = (x - n * C::ln2_hi) - n * C::ln2_lo;
  const Scalar p = horner<C>(r, std::make_index_sequence<std::size(C::taylor) - 1>{});
  // The low bits of t hold n (two's complement); n + bias in the exponent field is 2^n.
  const Bits nb = std::bit_cast<Bits>(t) - std::bit_cast<Bits>(C::shifter);
  const Scalar scale = std::bit_cast<Scalar>(static_cast<Bits>((nb + C::bias) << C::mant));
  return p * scale;
}

template <class Scalar>
inline Scalar exp_neg(Scalar x) {
  x = x < exp_neg_lo<Scalar>() ? exp_neg_lo<Scalar>() : x;
  x = x > Scalar(0) ? Scalar(0) : x;
  return exp_neg_core(x);
}

}  // namespace snarc::core::vmath
