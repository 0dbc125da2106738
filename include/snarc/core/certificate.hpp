// Torque-bound certificate: the a priori bound on each output of (10), from the parameters
// alone (paper-notes, "Why the torque stays bounded"):
//   |tau_i| <= M_i + (bound of |(W_hat sigma)_i| over the weight set) + alpha_bar,
// since |s_i| < M_i, ||sigma(x_d)|| <= sigma_sup (<= sqrt(l)) and |alpha_hat s_h| <= alpha_bar.
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include "snarc/core/projection.hpp"
#include "snarc/core/saturation.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core {

/// Per-joint a priori bound on the controller output (output units, e.g. V or N m).
template <class Scalar, std::size_t N>
struct Certificate {
  Vec<Scalar, N> bound{};  ///< +inf for a joint whose control saturation is the identity
  Vec<Scalar, N> feedback{}, network{}, robust{};  ///< the three parts of each bound
  bool bounded = false;    ///< false when some joint is unbounded (identity saturation)

  /// True when every bound is <= limit[i]; `joint` receives the first offending joint.
  bool within(const Vec<Scalar, N>& limit, std::size_t* joint = nullptr) const {
    for (std::size_t i = 0; i < N; ++i)
      if (!(bound[i] <= limit[i])) {
        if (joint) *joint = i;
        return false;
      }
    return true;
  }
};

/// Certificate of (10) for control saturations `sat`, weight set `ws`, sup ||sigma(x_d(t))||_2
/// = sup2, sup ||sigma(x_d(t))||_1 = sup1, and alpha_hat in [0, alpha_bar].
template <class Scalar, std::size_t N, std::size_t L>
Certificate<Scalar, N> certify(const std::array<Saturation<Scalar>, N>& sat, const WeightSet<Scalar, N, L>& ws,
                               Scalar sup2, Scalar sup1, Scalar alpha_bar) {
  Certificate<Scalar, N> c{};
  c.bounded = true;
  for (std::size_t i = 0; i < N; ++i) {
    c.feedback[i] = sat[i].bounded() ? sat[i].bound() : std::numeric_limits<Scalar>::infinity();
    c.network[i] = ws.output_bound(i, sup2, sup1);
    c.robust[i] = alpha_bar;
    c.bound[i] = c.feedback[i] + c.network[i] + c.robust[i];
    if (!sat[i].bounded()) c.bounded = false;
  }
  return c;
}

}  // namespace snarc::core
