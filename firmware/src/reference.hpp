// The desired joint trajectory of the experiment: the host's infinity path
// (snarc::sim::InfinityPath, header-only: x = cx + a sin wt, y = cy + a sin 2wt, analytic
// IK, qd = J^-1 pd, qdd = J^-1 (pdd - J' qd)) with the scenario's parameters
// (generated/fw_scenario.hpp), so the firmware and the host simulator track the very same
// reference, computed in double in both.
#pragma once

#include <array>

#include "fw_scenario.hpp"
#include "snarc/sim/trajectory.hpp"

namespace snarc::fw {

/// Joint-space sample of the reference: rad, rad/s, rad/s^2.
struct JointReference {
  std::array<double, 2> q{}, qd{}, qdd{};
};

/// The figure eight of the scenario (paper_scara: centre (0.63 m, 0), amplitude 0.25 m, 1 rad/s).
struct Figure8 {
  sim::InfinityPathParams params = scenario::path_params();

  /// Path period, s.
  double period() const { return 6.283185307179586 / params.omega; }

  /// The joint reference at t (s); false when the path leaves the workspace.
  bool eval(double t, JointReference& r) const;
};

}  // namespace snarc::fw
