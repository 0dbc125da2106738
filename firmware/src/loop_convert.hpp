// The sample handler's two unit conversions in integer arithmetic (no soft-float double):
//   counts -> rad: count (2 pi / cpr) as count * m 2^-E (m the 31-bit mantissa of the double
//     2 pi / cpr, one int64 product), rounded once to float (nearest, ties to even). The double
//     form float(double(count) * (2 pi / cpr)) differs by at most 1 float ulp (only where the
//     exact product lies within 2^-31 relative of a rounding boundary); both are within 1 ulp
//     of the host encoder model (count * 2 pi / cpr).
//   volts -> duty: round(u * kDutyMax / V) (halves away from zero) clamped to +-kDutyMax, with
//     the factor a dyadic rational num 2^-k (4095 / 24 = 1365 / 8): u to Q40 is exact for
//     |u| >= 2^-17 (below, both forms give 0), so the duty equals the double formula's for every
//     float u (tests/firmware: FirmwareLoopConvert.*).
#pragma once

#include <cmath>
#include <cstdint>

#include "snarc/core/fast/fixed.hpp"

namespace snarc::fw {

/// A positive double as m 2^-e with m in [2^29, 2^31) (31 significant bits, rounded).
struct Mantissa31 {
  std::int32_t m = 0;
  int e = 0;
  static Mantissa31 of(double v) {
    int ex = 0;
    (void)std::frexp(v, &ex);  // v = f 2^ex, f in [0.5, 1)
    Mantissa31 r;
    r.e = 31 - ex;
    long long mm = std::llround(std::ldexp(v, r.e));
    if (mm >= (1ll << 31)) mm = std::llround(std::ldexp(v, --r.e));  // rounded up to 2^31
    r.m = static_cast<std::int32_t>(mm);
    return r;
  }
};

/// count * rad_per_count as float, by a 31-bit mantissa of rad_per_count.
class CountsToRad {
 public:
  explicit CountsToRad(double rad_per_count) : k_(Mantissa31::of(rad_per_count)) {}
  /// |count| < 2^31.
  float operator()(std::int64_t count) const { return core::fast::fx::to_float_even(count * k_.m, k_.e); }

 private:
  Mantissa31 k_;
};

/// The smallest k <= 40 with x 2^k an integer below 2^24, or -1.
constexpr int dyadic_shift(double x) {
  for (int k = 0; k <= 40; ++k) {
    const double y = x * static_cast<double>(std::int64_t{1} << k);
    if (y < 16777216.0 && y == static_cast<double>(static_cast<std::int64_t>(y))) return k;
  }
  return -1;
}

/// round(u * duty_per_volt) (halves away from zero) clamped to +-max_count; NaN gives 0.
template <std::int64_t kMaxCount, int kShift, std::int64_t kNum>
constexpr std::int16_t duty_of_volts(float u) {
  static_assert(kShift >= 0 && kNum > 0 && kNum < (std::int64_t{1} << 24), "duty per volt: num 2^-shift");
  constexpr int kF = 40;
  const std::uint32_t b = core::fast::fx::bits(u), ab = b & 0x7FFFFFFFu;
  if (ab > 0x7F800000u) return 0;
  // |u| * num 2^-shift >= max_count + 1: saturated (also keeps |u| 2^40 num below 2^62).
  constexpr double kSat = static_cast<double>(kMaxCount + 1) * static_cast<double>(std::int64_t{1} << kShift) /
                          static_cast<double>(kNum);
  static_assert(kSat * 0x1p40 * static_cast<double>(kNum) < 0x1p62, "duty range too large for Q40");
  std::int64_t d = kMaxCount;
  if (ab < core::fast::fx::bits(static_cast<float>(kSat))) {
    const std::int64_t p = core::fast::fx::to_fixed64(core::fast::fx::from_bits(ab), kF) * kNum;  // Q(40 + shift)
    const std::int64_t r = (p + (std::int64_t{1} << (kF + kShift - 1))) >> (kF + kShift);
    d = r > kMaxCount ? kMaxCount : r;
  }
  return static_cast<std::int16_t>((b >> 31) != 0u ? -d : d);
}

}  // namespace snarc::fw
