// A paper-like scenario built in C++ for the simulator tests: the default SCARA with its
// motors, the infinity path, the eq. (29) controller with the shipped tuning, 2 joints.
#pragma once

#include <cmath>

#include "snarc/sim/scenario.hpp"

namespace snarc::test {

inline sim::ControllerSpec eq29_controller() {
  using core::SaturationKind;
  sim::ControllerSpec c;
  c.name = "eq29";
  c.type = sim::ControllerType::Snarc;
  auto& s = c.snarc;
  s.error_sat = {{SaturationKind::LinearTanh, 0.1, 0.05}, {SaturationKind::LinearTanh, 0.1, 0.05}};
  s.control_sat = {{SaturationKind::LinearTanh, 6.0, 4.8}, {SaturationKind::LinearTanh, 6.0, 4.8}};
  s.K1 = {5, 0, 0, 5};
  s.Lambda = {20, 20};
  s.kd = {30, 30};
  s.Gamma_W = {200, 200};
  s.gamma_alpha = 0.1;
  s.network.count = 32;
  s.network.width = 0.5;
  s.weight_set = core::WeightSetKind::Box;
  s.w_bar = {8.4, 8.4};
  s.alpha_bar = 1.5;
  return c;
}

inline sim::Scenario paper_like(double duration = 30.0) {
  sim::Scenario s;
  s.name = "paper_like";
  s.plant.joints.resize(2);
  s.plant.joints[0].damping = 1.0;
  s.plant.joints[1].damping = 0.5;
  s.duration = duration;
  s.final_window = 2 * M_PI;
  s.q0 = {0.2, -0.2};
  s.controllers.push_back(eq29_controller());
  return s;
}

}  // namespace snarc::test
