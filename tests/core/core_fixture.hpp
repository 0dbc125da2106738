// A valid, certified controller configuration shared by the core tests (N = 2, L = 16).
#pragma once

#include <cmath>

#include "snarc/core/controller.hpp"

namespace snarc::test {

template <class Scalar = double>
snarc::core::ControllerParams<Scalar, 2, 16> certified_params() {
  using P = snarc::core::ControllerParams<Scalar, 2, 16>;
  P p;
  p.error_sat = P::filled_sat(Scalar(0.3), Scalar(0.1));
  p.control_sat = P::filled_sat(Scalar(10), Scalar(6));
  p.K1 = snarc::core::diag(snarc::core::Vec<Scalar, 2>{Scalar(20), Scalar(10)});
  p.Lambda = {Scalar(20), Scalar(20)};
  p.kd = {Scalar(30), Scalar(30)};
  p.Gamma_W = {Scalar(50), Scalar(50)};
  p.gamma_alpha = Scalar(0.5);
  p.alpha_bar = Scalar(2);
  p.weight_set.bound = {Scalar(3), Scalar(3)};
  p.output_limit = {Scalar(24), Scalar(24)};
  // Centres on a circle of the (q_d, qd_d, qdd_d) space of q_d = 0.5 sin t per joint.
  for (std::size_t k = 0; k < 16; ++k) {
    const Scalar ph = Scalar(2 * M_PI) * static_cast<Scalar>(k) / Scalar(16);
    p.network.centre[k] = {std::sin(ph) / 2, std::cos(ph) / 2, std::cos(ph) / 2, -std::sin(ph) / 2,
                           -std::sin(ph) / 2, -std::cos(ph) / 2};
  }
  p.network.set_width(Scalar(0.5));
  return p;  // bound per joint: 10 + 3 * 4 + 2 = 24 (sigma_sup = sqrt(16))
}

}  // namespace snarc::test
