// Controller parameters of the firmware run: the core's defaults with the paper's Lambda and
// k_d, and an RBF layer of L centres placed along one period of the reference x_d(t).
#pragma once

#include <cstddef>

#include "reference.hpp"
#include "snarc/core/controller.hpp"

namespace snarc::fw {

using Scalar = SNARC_FW_SCALAR;
constexpr std::size_t kN = 2;

template <std::size_t L>
using FwController = core::Controller<Scalar, kN, L>;

/// The reference as the controller's scalar type.
struct ScalarReference {
  core::Vec<Scalar, kN> q{}, qd{}, qdd{};
};

/// Samples `ref` at t and converts it; false outside the workspace.
inline bool reference_at(const Figure8& ref, double t, ScalarReference& out) {
  JointReference r;
  if (!ref.eval(t, r)) return false;
  for (std::size_t i = 0; i < kN; ++i) {
    out.q[i] = static_cast<Scalar>(r.q[i]);
    out.qd[i] = static_cast<Scalar>(r.qd[i]);
    out.qdd[i] = static_cast<Scalar>(r.qdd[i]);
  }
  return true;
}

/// Parameters for L centres along one period of `ref`; widths twice the mean spacing.
template <std::size_t L>
core::Status make_params(const Figure8& ref, core::ControllerParams<Scalar, kN, L>& p) {
  using Net = core::RbfNetwork<Scalar, kN, L>;
  p = core::ControllerParams<Scalar, kN, L>{};
  p.Lambda = {Scalar(46), Scalar(42)};
  p.kd = Scalar(18);
  // Input scaling: rad, rad/s, rad/s^2 brought to comparable ranges.
  p.network.gain = {Scalar(1), Scalar(1), Scalar(0.5), Scalar(0.5), Scalar(0.25), Scalar(0.25)};
  // Centres along the path (period 2 pi / omega).
  auto xd = [&ref](Scalar t) {
    ScalarReference r;
    (void)reference_at(ref, static_cast<double>(t), r);
    return Net::input(r.q, r.qd, r.qdd);
  };
  const Scalar period = static_cast<Scalar>(ref.period());
  if (core::Status s = p.network.place_along(xd, Scalar(0), period, L); !core::ok(s)) return s;
  // Width: twice the mean distance between consecutive centres (scaled coordinates).
  Scalar total{0};
  for (std::size_t k = 0; k < L; ++k) {
    const auto& a = p.network.centre[k];
    const auto& b = p.network.centre[(k + 1) % L];
    Scalar d2{0};
    for (std::size_t j = 0; j < Net::kInputs; ++j) d2 += (a[j] - b[j]) * (a[j] - b[j]);
    total += core::math::sqrt(d2);
  }
  p.network.set_width(Scalar(2) * total / static_cast<Scalar>(L));
  return p.validate();
}

}  // namespace snarc::fw
