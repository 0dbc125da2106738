// The scenario's desired trajectory as a function of time, for N joints: the infinity path
// (N = 2, analytic inverse kinematics), per-joint sinusoids, joint-space waypoints (minimum-jerk
// segments) or a table (CSV file) interpolated C^2.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "snarc/sim/scenario.hpp"
#include "snarc/sim/trajectory.hpp"

namespace snarc::sim {

template <std::size_t N>
class ReferenceFn {
 public:
  /// Builds from the scenario; `error` receives a message when it cannot.
  ReferenceFn(const TrajectorySpec& spec, const plant::Arm2Params& arm, std::string& error)
      : kind_(spec.kind), spec_(spec), l1_(arm.l1), l2_(arm.l2) {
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
    } else if (kind_ == TrajectoryKind::Waypoints) {
      WaypointParams p = spec.waypoints;
      if (p.durations.empty() && !p.points.empty()) {
        if (std::string e = waypoint_durations(p, p.durations); !e.empty()) {
          error = "trajectory: " + e;
          return;
        }
      }
      if (std::string e = WaypointPath::validate(p); !e.empty()) {
        error = "trajectory: " + e;
        return;
      }
      if (p.points.front().size() != N) {
        error = "trajectory: waypoints need one entry per joint";
        return;
      }
      way_ = WaypointPath(p);
      period_ = way_.period();
    } else if (kind_ == TrajectoryKind::Csv) {
      if (std::string e = SampledPath::validate(spec.table); !e.empty()) {
        error = "trajectory: " + e;
        return;
      }
      if (spec.table.joints != N) {
        error = "trajectory: the table has " + std::to_string(spec.table.joints) + " joint columns, the plant " +
                std::to_string(N) + " joints";
        return;
      }
      table_ = SampledPath(spec.table);
      period_ = table_.period();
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
    if (kind_ == TrajectoryKind::Waypoints || kind_ == TrajectoryKind::Csv) {
      Reference<N> r;
      if (kind_ == TrajectoryKind::Waypoints) way_.eval(t, r.q.data(), r.qd.data(), r.qdd.data());
      else table_.eval(t, r.q.data(), r.qd.data(), r.qdd.data());
      return r;
    }
    return sin_(t);
  }

  /// Period of the reference (s): the path's, or that of the slowest sinusoid (exact when
  /// the joint frequencies are integer multiples of the slowest); for waypoints and tables one
  /// pass (after it the reference repeats, or holds the last point: x_d stays in the range seen).
  double period() const { return period_; }
  /// Start of the periodic part (s): after the smooth-start ramp, if any.
  double periodic_start() const { return t0_; }
  TrajectoryKind kind() const { return kind_; }
  /// True when `o` was built from an equal trajectory spec and arm lengths (then o(t) == (*this)(t)).
  bool same_source(const ReferenceFn& o) const { return l1_ == o.l1_ && l2_ == o.l2_ && spec_ == o.spec_; }
  /// Times (s) within one period where the reference has a knot (waypoint or table row), for checks.
  std::vector<double> knots() const {
    std::vector<double> k;
    if (kind_ == TrajectoryKind::Waypoints)
      for (std::size_t i = 0; i <= way_.segments(); ++i) k.push_back(way_.segment_start(i));
    if (kind_ == TrajectoryKind::Csv) k = table_.table().t;
    return k;
  }
  const WaypointPath& waypoints() const { return way_; }
  bool planar() const { return N == 2 && kind_ == TrajectoryKind::Infinity; }
  /// Desired end-effector position (m) for planar paths.
  std::array<double, 2> task_position(double t) const {
    if constexpr (N == 2) return path_.task(t).p;
    return {0.0, 0.0};
  }

 private:
  TrajectoryKind kind_;
  TrajectorySpec spec_;  ///< what it was built from (construction cache key)
  double l1_ = 0, l2_ = 0;
  InfinityPath path_{};
  JointSinusoid<N> sin_{};
  WaypointPath way_{};
  SampledPath table_{};
  double period_ = 1.0;
  double t0_ = 0.0;
};

}  // namespace snarc::sim
