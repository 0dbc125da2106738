// Incremental encoder at a joint: the count is floor(q cpr / 2 pi) (zero at reset, the
// count changes when an edge is crossed, in either direction), the measured angle is
// count * 2 pi / cpr, plus optional Gaussian noise (rad) from a seeded deterministic Rng.
#pragma once

#include <cmath>
#include <cstdint>

#include "snarc/plant/rng.hpp"
#include "snarc/plant/validation.hpp"

namespace snarc::plant {

/// Encoder resolution and noise. Default: 500 lines x4 quadrature on the motor shaft times
/// a 100:1 gear = 200000 counts per joint revolution.
struct EncoderParams {
  double counts_per_rev = 200000.0;  ///< counts per joint revolution (> 0, integer-valued)
  double noise_std = 0.0;            ///< additive Gaussian noise on the output, rad (>= 0)
  std::uint64_t seed = 1;            ///< noise generator seed

  /// counts_per_rev finite, > 0 and integer-valued; noise_std finite, >= 0.
  Validation validate() const {
    if (!(std::isfinite(counts_per_rev) && counts_per_rev > 0.0 &&
          std::floor(counts_per_rev) == counts_per_rev))
      return invalid("counts_per_rev");
    if (!(std::isfinite(noise_std) && noise_std >= 0.0)) return invalid("noise_std");
    return {};
  }
};

/// Joint counts per revolution for `lines` encoder lines on the motor shaft with x4
/// quadrature decoding and gear ratio n (integer-valued).
constexpr double encoder_cpr(double lines, double n) { return 4.0 * lines * n; }

/// One joint's encoder. Deterministic: same params and seed give the same outputs.
class Encoder {
 public:
  Encoder() = default;
  explicit Encoder(const EncoderParams& p) : p_(p), rng_(p.seed) {}

  const EncoderParams& params() const { return p_; }

  /// Restart the noise stream from params().seed.
  void reset() { rng_.reseed(p_.seed); }

  /// Raw count for true joint angle q (rad): floor(q cpr / 2 pi).
  std::int64_t count(double q) const {
    constexpr double two_pi = 6.283185307179586476925286766559;
    return static_cast<std::int64_t>(std::floor(q * p_.counts_per_rev / two_pi));
  }

  /// Angle of a count, rad: count * 2 pi / cpr.
  double angle(std::int64_t c) const {
    constexpr double two_pi = 6.283185307179586476925286766559;
    return static_cast<double>(c) * two_pi / p_.counts_per_rev;
  }

  /// Measured angle (rad) for true angle q (rad): quantized, then noise added (if any).
  /// Draws one normal deviate per call when noise_std > 0.
  double measure(double q) {
    const double qm = angle(count(q));
    return p_.noise_std > 0.0 ? qm + p_.noise_std * rng_.normal() : qm;
  }

 private:
  EncoderParams p_{};
  Rng rng_{1};
};

}  // namespace snarc::plant
