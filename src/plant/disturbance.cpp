// Disturbance terms and their seeded random part.
#include "snarc/plant/disturbance.hpp"

#include <cmath>

#include "snarc/plant/rng.hpp"

namespace snarc::plant {

// Check every field, first failure wins.
Validation DisturbanceParams::validate() const {
  if (!std::isfinite(sin_amp)) return invalid("sin_amp");
  if (!(std::isfinite(sin_omega) && sin_omega >= 0.0)) return invalid("sin_omega");
  if (!std::isfinite(sin_phase)) return invalid("sin_phase");
  if (!std::isfinite(step_value)) return invalid("step_value");
  if (!std::isfinite(step_time)) return invalid("step_time");
  if (!(std::isfinite(rand_std) && rand_std >= 0.0)) return invalid("rand_std");
  if (!(std::isfinite(rand_cutoff) && rand_cutoff > 0.0)) return invalid("rand_cutoff");
  if (rand_terms < 1 || rand_terms > kMaxTerms) return invalid("rand_terms");
  return {};
}

// Stratified frequencies below the cut-off and uniform phases, drawn in a fixed order.
Disturbance::Disturbance(const DisturbanceParams& p) : p_(p) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  if (p.rand_std > 0.0 && p.rand_terms >= 1 && p.rand_terms <= DisturbanceParams::kMaxTerms) {
    terms_ = p.rand_terms;
    Rng rng(p.seed);
    const double df = p.rand_cutoff / static_cast<double>(terms_);
    for (int k = 0; k < terms_; ++k) {
      const auto j = static_cast<std::size_t>(k);
      omega_[j] = two_pi * df * (static_cast<double>(k) + rng.uniform());
      phase_[j] = two_pi * rng.uniform();
    }
    term_amp_ = p.rand_std * std::sqrt(2.0 / static_cast<double>(terms_));
  }
}

// Sum of the enabled terms.
double Disturbance::operator()(double t) const {
  double v = 0.0;
  if (p_.sin_amp != 0.0) v += p_.sin_amp * std::sin(p_.sin_omega * t + p_.sin_phase);
  if (p_.step_value != 0.0 && t >= p_.step_time) v += p_.step_value;
  for (int k = 0; k < terms_; ++k) {
    const auto j = static_cast<std::size_t>(k);
    v += term_amp_ * std::sin(omega_[j] * t + phase_[j]);
  }
  return v;
}

}  // namespace snarc::plant
