// Records of runs: encode the indices of each controller, decode the status.
#include "snarc/studies/records.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "snarc/sim/simulator.hpp"

namespace snarc::studies {

void encode_run(const RecordLayout& L, std::size_t c, const sim::RunResult& r, double* rec) {
  double* p = rec + L.at(c);
  bool finite = r.estimates_finite;
  p[0] = r.completed ? kCompleted : kDiverged;
  p[2] = r.t_end;
  for (std::size_t j = 0; j < L.joints; ++j) {
    const sim::JointIndices x = j < r.joints.size() ? r.joints[j] : sim::JointIndices{};
    double* q = rec + L.joint_at(c, j);
    const double v[kJointFields] = {x.rms_e,          x.rms_u,          x.e_M,          x.e_f,
                                    x.u_peak_cmd,     x.u_peak_applied, x.frac_at_limit, x.tv_per_s,
                                    x.e_M_settled,    x.rms_u_feedback, x.rms_u_network, x.rms_u_robust};
    for (std::size_t k = 0; k < kJointFields; ++k) {
      q[k] = v[k];
      // The last four (e_M_settled, the terms of (10)) are NaN by design for baselines and short
      // runs; only the first eight decide whether a run's indices overflowed.
      finite = finite && (k >= kEMSettled || std::isfinite(v[k]));
    }
  }
  p[1] = !finite ? kNonFinite : r.completed && !r.verdict.empty() ? kBadVerdict : 0;
}

void encode_unbuildable(const RecordLayout& L, double* rec) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < L.size(); ++i) rec[i] = nan;
  for (std::size_t c = 0; c < L.controllers; ++c) {
    rec[L.at(c)] = kUnbuildable;
    rec[L.at(c) + 1] = 0;
    rec[L.at(c) + 2] = 0;
  }
}

int status_of(const RecordLayout& L, std::size_t c, const double* rec) { return static_cast<int>(rec[L.at(c)]); }
int flags_of(const RecordLayout& L, std::size_t c, const double* rec) { return static_cast<int>(rec[L.at(c) + 1]); }

bool failed_run(const RecordLayout& L, std::size_t c, const double* rec) {
  return status_of(L, c, rec) != kCompleted || rec[L.at(c) + 1] != 0.0;
}

bool failed_any(const RecordLayout& L, const double* rec) {
  for (std::size_t c = 0; c < L.controllers; ++c)
    if (failed_run(L, c, rec)) return true;
  return false;
}

void simulate_into(const sim::Scenario& s, const RecordLayout& L, double* rec) {
  sim::RunOptions ro;
  ro.record_series = false;
  // simulate() checks the scenario (check_scenario) and throws std::invalid_argument when it
  // cannot be built: the whole item is then "unbuildable".
  try {
    for (std::size_t c = 0; c < L.controllers; ++c) encode_run(L, c, sim::simulate(s, c, ro), rec);
  } catch (const std::invalid_argument&) {
    encode_unbuildable(L, rec);
  }
}

}  // namespace snarc::studies
