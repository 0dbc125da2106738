// Host-side generator of the firmware's scenario header: loads a scenario (YAML), builds the
// paper controller's core parameters exactly as the simulator does (snarc::sim::build_snarc_params:
// arc-length centres, auto input scaling, width, sup ||sigma(x_d)||), and writes them, with the
// plant, encoder, PWM, trajectory, timing and initial state, as a C++ header the firmware
// includes (firmware/src/generated/fw_scenario.hpp). Built only on the host (tests/firmware).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "snarc/sim/scenario.hpp"

namespace snarc::fw::gen {

/// Network sizes the header carries tables for (the scenario's own count must be one of them).
inline const std::vector<std::size_t>& table_sizes() {
  static const std::vector<std::size_t> sizes{16, 32, 64};
  return sizes;
}

/// The header text for controller `controller` of scenario `s`; `source` names the YAML file
/// in the header's comment (a path relative to the repository). Throws std::runtime_error when
/// the scenario does not fit the firmware (2 analytic joints, infinity path, snarc controller).
std::string scenario_header(const sim::Scenario& s, const std::string& controller, const std::string& source);

}  // namespace snarc::fw::gen
