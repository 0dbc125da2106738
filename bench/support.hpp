// Shared pieces of the benchmarks and the allocation check: controller parameters over a
// periodic joint sinusoid, the paper-like closed-loop scenario, and non-inlined wrappers
// (defined in support.cpp) so the optimizer cannot fold the measured work into the loop.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "snarc/core/controller.hpp"
#include "snarc/core/vector_step.hpp"
#include "snarc/plant/plant.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::bench {

/// Samples of the controller benchmark's reference: one period of kSamples at kTs.
inline constexpr std::size_t kSamples = 1024;  // power of two: index = k & (kSamples - 1)
inline constexpr double kTs = 1e-3;            // s
inline constexpr double kPeriod = static_cast<double>(kSamples) * kTs;

/// One period of q_d, qd_d, qdd_d (joint sinusoids) and a smooth measured q near q_d.
template <class S, std::size_t N>
struct RefTable {
  std::vector<core::Vec<S, N>> q, q_d, qd_d, qdd_d;
};

/// Fills the table for N joints (amplitude 0.5 rad, one period in kPeriod seconds).
template <class S, std::size_t N>
RefTable<S, N> make_ref_table();

/// Paper-like gains, Box weight set, `L` centres placed along the sinusoid, width 0.5.
template <class S, std::size_t N, std::size_t L>
core::ControllerParams<S, N, L> make_params();

/// One controller step, never inlined into the caller.
template <class S, std::size_t N, std::size_t L>
core::Status step_once(core::Controller<S, N, L>& c, S t, S ts, const core::Vec<S, N>& q,
                       const core::Vec<S, N>& q_d, const core::Vec<S, N>& qd_d,
                       const core::Vec<S, N>& qdd_d, core::Vec<S, N>& u);

/// Same for the vectorised controller (core/vector_step.hpp).
template <class S, std::size_t N, std::size_t L>
core::Status step_once(core::VectorController<S, N, L>& c, S t, S ts, const core::Vec<S, N>& q,
                       const core::Vec<S, N>& q_d, const core::Vec<S, N>& qd_d,
                       const core::Vec<S, N>& qdd_d, core::Vec<S, N>& u);

/// One plant advance by h from t with u held, never inlined into the caller.
template <std::size_t N>
void advance_once(plant::Plant<N>& p, double t, double h, const plant::Vec<N>& u);

/// The closed-loop scenario of the benchmarks: 20 s of the infinity path on the SCARA with
/// one snarc controller. `mujoco` selects the MuJoCo SCARA (models/scara2.xml) instead of
/// the analytic plant. `source` receives where it came from (YAML file or "built-in").
sim::Scenario paper_scenario(bool mujoco, std::string* source = nullptr);

/// True when this build has the MuJoCo backend.
bool have_mujoco();

// Explicit instantiations live in support.cpp.
#define SNARC_BENCH_CTRL(S, N, L)                                                              \
  extern template core::ControllerParams<S, N, L> make_params<S, N, L>();                     \
  extern template core::Status step_once<S, N, L>(                                            \
      core::Controller<S, N, L>&, S, S, const core::Vec<S, N>&, const core::Vec<S, N>&,        \
      const core::Vec<S, N>&, const core::Vec<S, N>&, core::Vec<S, N>&);                    \
  extern template core::Status step_once<S, N, L>(                                            \
      core::VectorController<S, N, L>&, S, S, const core::Vec<S, N>&, const core::Vec<S, N>&,  \
      const core::Vec<S, N>&, const core::Vec<S, N>&, core::Vec<S, N>&);
#define SNARC_BENCH_CTRL_ALL_L(S, N) \
  SNARC_BENCH_CTRL(S, N, 16)         \
  SNARC_BENCH_CTRL(S, N, 32)         \
  SNARC_BENCH_CTRL(S, N, 64)         \
  SNARC_BENCH_CTRL(S, N, 128)        \
  SNARC_BENCH_CTRL(S, N, 256)
SNARC_BENCH_CTRL_ALL_L(float, 2)
SNARC_BENCH_CTRL_ALL_L(float, 6)
SNARC_BENCH_CTRL_ALL_L(double, 2)
SNARC_BENCH_CTRL_ALL_L(double, 6)
#undef SNARC_BENCH_CTRL
#undef SNARC_BENCH_CTRL_ALL_L

extern template RefTable<float, 2> make_ref_table<float, 2>();
extern template RefTable<float, 6> make_ref_table<float, 6>();
extern template RefTable<double, 2> make_ref_table<double, 2>();
extern template RefTable<double, 6> make_ref_table<double, 6>();
extern template void advance_once<2>(plant::Plant<2>&, double, double, const plant::Vec<2>&);
extern template void advance_once<6>(plant::Plant<6>&, double, double, const plant::Vec<6>&);

}  // namespace snarc::bench
