// The closed-loop simulator: for each sample, measure (encoder) -> control -> actuate (clamp,
// PWM) -> integrate the plant over Ts with the command held (zero-order hold). The paper's
// controller sees only the quantized positions and the reference; never the plant's state.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"
#include "snarc/sim/series_sink.hpp"

namespace snarc::sim {

struct RunOptions {
  bool record_series = true;  ///< keep the time series (indices are always computed)
  /// Called now and then with the fraction done (0..1); may be empty.
  std::function<void(double)> progress;
  /// When set and true, the run stops at the next sample boundary (completed = false,
  /// interrupted = true); simulate_all runs no further controller. May be null.
  const std::atomic<bool>* stop = nullptr;
  /// When set, receives every sample as the run goes (series_sink.hpp), whether or not
  /// record_series also keeps them in RunResult::series. May be null.
  SeriesSink* sink = nullptr;
  /// Run the paper's controller with the vectorised step (core/vector_step.hpp) instead of the
  /// reference scalar step: same law, results within the documented tolerance, not bit-equal.
  bool vector_step = false;
};

/// Checks that every part of the scenario can be built: plant, trajectory inside the
/// workspace, each controller's core parameters (including the torque-bound certificate).
/// Returns "" when it can, else one message naming the part, e.g.
/// "controllers[0] (eq29): certified bound 25.3 V exceeds the limit 24 V on joint 1".
std::string check_scenario(const Scenario& s);

/// Runs controller `index` of the scenario. Throws std::invalid_argument with the message of
/// check_scenario() when the scenario cannot be built. A run that diverges returns with
/// completed = false, the error, and the results up to that point.
RunResult simulate(const Scenario& s, std::size_t index, const RunOptions& opt = {});

/// Runs every controller of the scenario, in order, on identical plants and inputs.
std::vector<RunResult> simulate_all(const Scenario& s, const RunOptions& opt = {});

/// True when this build runs scenarios of n joints (the compiled joint counts, src/sim/dispatch.hpp).
bool joint_count_supported(std::size_t n);
/// The compiled joint counts as text, e.g. "1, 2, 3, 4, 5, 6, 7, 8".
std::string supported_joint_counts();

/// The desired-trajectory sample at t (for reports): q_d, qd_d, qdd_d per joint.
void reference_at(const Scenario& s, double t, std::vector<double>& q, std::vector<double>& qd,
                  std::vector<double>& qdd);

}  // namespace snarc::sim
