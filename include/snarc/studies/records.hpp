// The record of one work item of a Monte Carlo draw or sweep cell: for each controller of the
// scenario, [status, flags, t_end, then per joint the 12 indices of JointIndices].
// status: 0 completed, 1 stopped early (diverged), 2 the scenario could not be built.
// flags: 1 a non-finite state or index; 2 completed and finite but with a failing verdict
// (sim::run_verdict: every sample rejected, an empty final window).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::studies {

/// Index order inside a joint's block (the members of sim::JointIndices).
enum JointField : std::size_t {
  kRmsE, kRmsU, kEM, kEF, kUPeakCmd, kUPeakApplied, kFracAtLimit, kTvPerS,
  kEMSettled, kRmsUFeedback, kRmsUNetwork, kRmsURobust, kJointFields
};

enum RunStatus : int { kCompleted = 0, kDiverged = 1, kUnbuildable = 2 };
enum RunFlag : int { kNonFinite = 1, kBadVerdict = 2 };

/// Layout of the record of nc controllers on nj joints.
struct RecordLayout {
  std::size_t controllers = 0, joints = 0;
  std::size_t per_controller() const { return 3 + kJointFields * joints; }
  std::size_t size() const { return controllers * per_controller(); }
  std::size_t at(std::size_t c) const { return c * per_controller(); }
  std::size_t joint_at(std::size_t c, std::size_t j) const { return at(c) + 3 + kJointFields * j; }
};

/// Writes controller c's result into its block.
void encode_run(const RecordLayout& L, std::size_t c, const sim::RunResult& r, double* rec);
/// Fills every controller's block with "could not be built" (status 2, NaN indices).
void encode_unbuildable(const RecordLayout& L, double* rec);
/// Status of controller c (RunStatus).
int status_of(const RecordLayout& L, std::size_t c, const double* rec);
/// The flags of controller c (RunFlag bits).
int flags_of(const RecordLayout& L, std::size_t c, const double* rec);
/// Controller c stopped early, produced a non-finite state or index, could not be built, or
/// completed with a failing verdict.
bool failed_run(const RecordLayout& L, std::size_t c, const double* rec);
/// Any controller failed.
bool failed_any(const RecordLayout& L, const double* rec);

/// Runs every controller of s into rec (the scenario is checked first: unbuildable -> status 2).
void simulate_into(const sim::Scenario& s, const RecordLayout& L, double* rec);

}  // namespace snarc::studies
