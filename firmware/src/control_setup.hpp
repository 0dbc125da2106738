// Controller parameters of the firmware run: those of the scenario's controller (for the
// shipped scenarios/paper_scara.yaml, eq29), generated on the host into generated/fw_scenario.hpp
// by firmware/tools/gen_fw_params, so the firmware follows the YAML.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include "fw_scenario.hpp"
#include "reference.hpp"
#include "snarc/core/controller.hpp"
#include "snarc/core/fast/controller.hpp"

namespace snarc::fw {

using Scalar = SNARC_FW_SCALAR;
constexpr std::size_t kN = 2;

/// The exact float controller.
template <std::size_t L>
using ExactController = core::Controller<Scalar, kN, L>;
/// The fast variant (fixed-point RBF layer and weights, see include/snarc/core/fast).
template <std::size_t L>
using FastController = core::fast::Controller<kN, L>;

#ifndef SNARC_FW_FAST
#define SNARC_FW_FAST 0
#endif
/// The controller of the loop images: -DSNARC_FW_FAST=1 selects the fast variant.
template <std::size_t L>
using FwController = std::conditional_t<SNARC_FW_FAST != 0, FastController<L>, ExactController<L>>;

/// The reference as the controller's scalar type.
struct ScalarReference {
  core::Vec<Scalar, kN> q{}, qd{}, qdd{};
  std::array<double, kN> q_exact{};  ///< q in double, for the tracking error of the indices
};

/// Samples `ref` at t and converts it; false outside the workspace.
inline bool reference_at(const Figure8& ref, double t, ScalarReference& out) {
  JointReference r;
  if (!ref.eval(t, r)) return false;
  for (std::size_t i = 0; i < kN; ++i) {
    out.q[i] = static_cast<Scalar>(r.q[i]);
    out.qd[i] = static_cast<Scalar>(r.qd[i]);
    out.qdd[i] = static_cast<Scalar>(r.qdd[i]);
    out.q_exact[i] = r.q[i];
  }
  return true;
}

/// The controller's parameters for L centres: those of the scenario's controller, generated
/// on the host from the YAML (generated/fw_scenario.hpp; for paper_scara.yaml: eq29 with its
/// arc-length centres, auto input scaling, width and sup ||sigma(x_d)||). `ref` is the path
/// the parameters were designed for (the same scenario); it is not evaluated here.
template <std::size_t L>
core::Status make_params(const Figure8& ref, core::ControllerParams<Scalar, kN, L>& p) {
  (void)ref;
  if (!scenario::controller_params<Scalar, L>(p)) return core::Status::InvalidNetwork;
  return p.validate();
}

}  // namespace snarc::fw
