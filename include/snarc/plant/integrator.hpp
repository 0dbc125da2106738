// The integration methods of the analytic plants (AnalyticPlant2::advance).
#pragma once

namespace snarc::plant {

/// How advance() integrates between two inputs.
enum class Integrator {
  Rk4,     ///< classic RK4 at the fixed step h_int
  Dopri5,  ///< Dormand-Prince 5(4), error-controlled, steps <= h_int (Hairer, Norsett, Wanner,
           ///< "Solving ODEs I", II.4-II.5: coefficients, error norm and step-size rule)
};

}  // namespace snarc::plant
