// Synthetic comparison data for the report tests: a two-joint planar scenario and runs with
// a decaying tracking error on an infinity path, no simulator involved.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::test {

/// Two joints with 24 V motors, T_L = 2 s.
inline sim::Scenario synthetic_scenario() {
  sim::Scenario s;
  s.name = "synthetic";
  s.plant.joints.resize(2);
  for (sim::JointSpec& j : s.plant.joints) j.motor.u_max = 24.0;
  s.final_window = 2.0;
  return s;
}

/// n samples at Ts = duration / (n - 1); the error amplitude scales with `gain`.
inline sim::RunResult synthetic_run(const std::string& name, std::size_t n, double duration, double gain) {
  sim::RunResult r;
  r.controller = name;
  r.type = "snarc";
  r.joints = {{0.0211701, 14.9235, 0.0530414, 0.0011607, 23.5, 23.9, 0.015, 120.0},
              {0.0101309, 7.2507, 0.0214433, 0.0014758, 12.25, 12.3, 0.0, 80.5}};
  r.has_task = true;
  r.task_rms_mm = 3.25;
  r.task_max_mm = 41.5;
  r.task_final_max_mm = 0.75;
  r.certified = true;
  r.certified_bound = {23.0, std::numeric_limits<double>::infinity()};
  r.clamp_count = 3;
  r.rejected_samples = 1;
  r.t_end = duration;
  sim::Series& s = r.series;
  s.joints = 2;
  s.has_task = true;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = duration * static_cast<double>(k) / static_cast<double>(n - 1);
    s.t.push_back(t);
    const double decay = gain * (0.05 * std::exp(-t) + 0.0008 * std::sin(7.0 * t));
    for (std::size_t j = 0; j < 2; ++j) {
      const double qd = 0.5 * std::sin(t + static_cast<double>(j)), e = decay * (j == 0 ? 1.0 : -0.6);
      s.q_d.push_back(qd);
      s.q.push_back(qd + e);
      s.e.push_back(e);
      s.q_meas.push_back(qd + e + 1e-5);
      s.q_hat.push_back(qd + e);
      s.q_hat_dot.push_back(std::cos(t));
      const double u = (j == 0 ? 14.0 : 7.0) * std::sin(t) + gain * 0.5 * std::sin(300.0 * t);
      s.u_cmd.push_back(u);
      s.u_applied.push_back(std::fmax(-24.0, std::fmin(24.0, u)));
      s.w_norm.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    s.alpha.push_back(0.1 * t);
    const double xd = 0.63 + 0.2 * std::sin(t), yd = 0.2 * std::sin(2.0 * t);
    s.p_d.insert(s.p_d.end(), {xd, yd});
    s.p.insert(s.p.end(), {xd + 0.4 * decay, yd - 0.3 * decay});
  }
  return r;
}

/// A fresh empty folder under the system temporary folder (per process: parallel runs of
/// several build folders do not collide).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("snarc_report_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace snarc::test
