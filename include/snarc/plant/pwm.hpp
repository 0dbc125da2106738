// Signed PWM quantizer of the H-bridge amplifier: a duty count in [-max_count, max_count]
// (13-bit signed: +/-4095) maps linearly to +/-u_max volts.
#pragma once

#include <cmath>
#include <cstdint>

#include "snarc/plant/validation.hpp"

namespace snarc::plant {

/// PWM resolution and supply. max_count = 2^(bits-1) - 1.
struct PwmParams {
  double u_max = 24.0;  ///< supply voltage = voltage at full duty, V
  int bits = 13;        ///< signed resolution incl. sign bit, 2..31

  /// u_max > 0 and finite, 2 <= bits <= 31.
  Validation validate() const {
    if (!(std::isfinite(u_max) && u_max > 0.0)) return invalid("u_max");
    if (bits < 2 || bits > 31) return invalid("bits");
    return {};
  }
  /// Largest duty count (4095 for 13 bits).
  constexpr std::int32_t max_count() const {
    return static_cast<std::int32_t>((std::int64_t{1} << (bits - 1)) - 1);
  }
};

/// One quantized command: duty count and the voltage it applies.
struct PwmOutput {
  std::int32_t duty = 0;  ///< signed duty count in [-max_count, max_count]
  double voltage = 0.0;   ///< applied voltage duty * u_max / max_count, V
};

/// Quantize the requested voltage u (V): round to the nearest count (halves away from zero),
/// saturate at +/-max_count. NaN gives duty 0.
inline PwmOutput pwm_quantize(const PwmParams& p, double u) {
  const std::int32_t mc = p.max_count();
  const double scaled = u / p.u_max * static_cast<double>(mc);
  PwmOutput out;
  if (!(scaled == scaled)) return out;
  const double r = std::round(scaled);
  const double lim = static_cast<double>(mc);
  out.duty = r >= lim ? mc : (r <= -lim ? -mc : static_cast<std::int32_t>(r));
  out.voltage = static_cast<double>(out.duty) * p.u_max / lim;
  return out;
}

}  // namespace snarc::plant
