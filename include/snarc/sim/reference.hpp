// The scenario's desired trajectory as a function of time, for N joints: the infinity path
// (N = 2, analytic inverse kinematics) or per-joint sinusoids.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include "snarc/sim/scenario.hpp"
#include "snarc/sim/trajectory.hpp"

namespace snarc::sim {

template <std::size_t N>
class ReferenceFn {
 public:
  /// Builds from the scenario; `error` receives a message when it cannot.
  ReferenceFn(const TrajectorySpec& spec, const plant::Arm2Params& arm, std::string& error) : kind_(spec.kind) {
    if (kind_ == TrajectoryKind::Infinity) {
      if constexpr (N != 2) {
        error = "trajectory: the infinity path needs a 2-joint planar arm";
      } else {
        InfinityPathParams p = spec.infinity;
        p.l1 = arm.l1;
        p.l2 = arm.l2;
        path_ = InfinityPath(p);
        const PathCheck c = path_.check(1e-3);
        if (!c.ok)
          error = std::string("trajectory: infinity path leaves the workspace (") + c.why + ") at t = " +
                  std::to_string(c.t_fail) + " s";
        period_ = 2.0 * M_PI / p.omega;
        t0_ = p.t_ramp;
      }
    } else {
      JointSinusoidParams<N> p;
      if (spec.offset.size() != N || spec.amp.size() != N || spec.omega.size() != N || spec.phase.size() != N) {
        error = "trajectory: joint sinusoid needs offset, amp, omega, phase with one entry per joint";
        return;
      }
      double wmin = 0;
      for (std::size_t i = 0; i < N; ++i) {
        p.offset[i] = spec.offset[i];
        p.amp[i] = spec.amp[i];
        p.omega[i] = spec.omega[i];
        p.phase[i] = spec.phase[i];
        if (spec.omega[i] > 0 && (wmin == 0 || spec.omega[i] < wmin)) wmin = spec.omega[i];
      }
      sin_ = JointSinusoid<N>(p);
      period_ = wmin > 0 ? 2.0 * M_PI / wmin : 1.0;
    }
  }

  /// Reference at t (s). The infinity path was checked at construction, so IK succeeds.
  Reference<N> operator()(double t) const {
    if constexpr (N == 2) {
      if (kind_ == TrajectoryKind::Infinity) {
        Reference<2> r;
        (void)path_.joint(t, r);
        return r;
      }
    }
    return sin_(t);
  }

  /// Period of the reference (s): the path's, or that of the slowest sinusoid (exact when
  /// the joint frequencies are integer multiples of the slowest).
  double period() const { return period_; }
  /// Start of the periodic part (s): after the smooth-start ramp, if any.
  double periodic_start() const { return t0_; }
  bool planar() const { return N == 2 && kind_ == TrajectoryKind::Infinity; }
  /// Desired end-effector position (m) for planar paths.
  std::array<double, 2> task_position(double t) const {
    if constexpr (N == 2) return path_.task(t).p;
    return {0.0, 0.0};
  }

 private:
  TrajectoryKind kind_;
  InfinityPath path_{};
  JointSinusoid<N> sin_{};
  double period_ = 1.0;
  double t0_ = 0.0;
};

}  // namespace snarc::sim
