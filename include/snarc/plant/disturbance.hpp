// External link torque tau_d(t) of one joint: the sum of an optional sinusoid, step and
// band-limited random signal. Deterministic and evaluable at any t (RK4 asks for stage
// times): the random part is a fixed sum of sinusoids drawn once from a seeded Rng.
#pragma once

#include <cstdint>

#include "snarc/plant/validation.hpp"

namespace snarc::plant {

/// Disturbance of one joint; each term is off when its amplitude is zero (the default).
struct DisturbanceParams {
  // Sinusoid: amp sin(omega t + phase).
  double sin_amp = 0.0;    ///< N m
  double sin_omega = 1.0;  ///< rad/s
  double sin_phase = 0.0;  ///< rad
  // Step: value for t >= step_time.
  double step_value = 0.0;  ///< N m
  double step_time = 0.0;   ///< s
  // Band-limited random: sum of K sinusoids, frequency k drawn uniformly in
  // [(k) fc/K, (k+1) fc/K), random phase, each amplitude rand_std sqrt(2/K) (rms = rand_std).
  double rand_std = 0.0;     ///< rms, N m
  double rand_cutoff = 2.0;  ///< cut-off frequency fc, Hz
  int rand_terms = 16;       ///< K, 1..kMaxTerms
  std::uint64_t seed = 7;    ///< random-part seed

  static constexpr int kMaxTerms = 64;

  /// Amplitudes finite, rand_std >= 0, omega/cutoff finite and >= 0 / > 0, 1 <= K <= 64.
  Validation validate() const;
};

/// Evaluator of one joint's tau_d(t); no heap, copyable.
class Disturbance {
 public:
  Disturbance() = default;
  /// Draw the random-part frequencies and phases from params.seed.
  explicit Disturbance(const DisturbanceParams& p);

  const DisturbanceParams& params() const { return p_; }

  /// tau_d(t), N m, at time t (s).
  double operator()(double t) const;
  /// False when every term is off (the value is 0 at every t).
  bool active() const { return p_.sin_amp != 0.0 || p_.step_value != 0.0 || terms_ > 0; }

 private:
  DisturbanceParams p_{};
  double omega_[DisturbanceParams::kMaxTerms]{};  ///< rad/s
  double phase_[DisturbanceParams::kMaxTerms]{};  ///< rad
  double term_amp_ = 0.0;                          ///< N m
  int terms_ = 0;
};

}  // namespace snarc::plant
