// Joint-space trajectories for any arm, run-time sized (N = number of joints):
//  - WaypointPath: rest-to-rest minimum-jerk (quintic) segments between joint-space waypoints,
//    durations given or computed from per-joint velocity and acceleration limits; optionally
//    repeated (the path returns to the first waypoint and starts over).
//  - SampledPath: a table (t, q) interpolated by a cubic spline (natural, or periodic when
//    repeated), or (t, q, qd, qdd) interpolated by quintic Hermite segments matching all three.
// Both are C^2 with exact derivatives (no finite differences). Header-only; no I/O.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace snarc::sim {

namespace detail {
// Minimum-jerk shape s(u) = 10u^3 - 15u^4 + 6u^5 on u in [0, 1] and its first two derivatives
// (per unit u): rest-to-rest, zero velocity and acceleration at both ends.
inline void min_jerk(double u, double& s, double& ds, double& dds) {
  u = std::fmin(1.0, std::fmax(0.0, u));
  const double u2 = u * u, u3 = u2 * u;
  s = u3 * (10.0 - 15.0 * u + 6.0 * u2);
  ds = 30.0 * u2 * (1.0 - u) * (1.0 - u);
  dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
}
}  // namespace detail

/// Peak |ds/du| and |d2s/du2| of the minimum-jerk shape: 15/8 at u = 1/2, 10/sqrt(3) at
/// u = 1/2 -+ sqrt(3)/6. A segment of amplitude D (rad) and duration T (s) peaks at
/// kMinJerkVel D / T (rad/s) and kMinJerkAcc D / T^2 (rad/s^2).
inline constexpr double kMinJerkVel = 1.875;
inline constexpr double kMinJerkAcc = 5.773502691896258;

/// Joint-space waypoints (rad), one row of N per waypoint.
struct WaypointParams {
  std::vector<std::vector<double>> points;  ///< >= 2 waypoints of N joints (rad)
  std::vector<double> durations;            ///< s, one per segment; empty: from the limits
  std::vector<double> max_velocity;         ///< rad/s per joint (used when durations is empty)
  std::vector<double> max_acceleration;     ///< rad/s^2 per joint (used when durations is empty)
  bool repeat = false;                      ///< add a segment back to the first point, repeat

  bool operator==(const WaypointParams&) const = default;  ///< every field (construction cache key)
};

/// Segment durations (s) so that no joint exceeds max_velocity or max_acceleration on any
/// minimum-jerk segment: T = max_j max(15/8 |D_j| / v_j, sqrt(10/sqrt(3) |D_j| / a_j)),
/// at least `t_min`. Returns "" or what is wrong.
inline std::string waypoint_durations(const WaypointParams& p, std::vector<double>& out, double t_min = 1e-3) {
  const std::size_t n = p.points.empty() ? 0 : p.points.front().size();
  if (p.max_velocity.size() != n || p.max_acceleration.size() != n)
    return "max_velocity and max_acceleration need one entry per joint";
  const std::size_t segs = p.points.size() - 1 + (p.repeat ? 1 : 0);
  out.assign(segs, t_min);
  for (std::size_t k = 0; k < segs; ++k) {
    const auto& a = p.points[k];
    const auto& b = p.points[(k + 1) % p.points.size()];
    for (std::size_t j = 0; j < n; ++j) {
      const double d = std::fabs(b[j] - a[j]);
      out[k] = std::fmax(out[k], kMinJerkVel * d / p.max_velocity[j]);
      out[k] = std::fmax(out[k], std::sqrt(kMinJerkAcc * d / p.max_acceleration[j]));
    }
  }
  return "";
}

/// Rest-to-rest minimum-jerk path through the waypoints. Before t = 0 and after the last
/// segment (without repeat) it holds the first / last waypoint.
class WaypointPath {
 public:
  WaypointPath() = default;
  /// `p.durations` must hold one positive duration per segment (see waypoint_durations).
  explicit WaypointPath(const WaypointParams& p) : p_(p) {
    start_.assign(1, 0.0);
    for (double d : p_.durations) start_.push_back(start_.back() + d);
  }
  /// Points >= 2 of equal size >= 1, finite; durations one per segment, finite and > 0.
  static std::string validate(const WaypointParams& p) {
    if (p.points.size() < 2) return "points: at least 2 waypoints are needed";
    const std::size_t n = p.points.front().size();
    for (const auto& r : p.points) {
      if (r.size() != n || n == 0) return "points: every waypoint needs one entry per joint";
      for (double x : r)
        if (!std::isfinite(x)) return "points: entries must be finite";
    }
    if (p.durations.size() != p.points.size() - 1 + (p.repeat ? 1 : 0))
      return "durations: one per segment (" + std::to_string(p.points.size() - 1 + (p.repeat ? 1 : 0)) + ")";
    for (double d : p.durations)
      if (!(std::isfinite(d) && d > 0)) return "durations: must be finite and > 0";
    return "";
  }

  std::size_t joints() const { return p_.points.empty() ? 0 : p_.points.front().size(); }
  std::size_t segments() const { return p_.durations.size(); }
  /// Time (s) at which segment k starts (k = segments(): the end of one pass).
  double segment_start(std::size_t k) const { return start_[k]; }
  /// Duration of one pass (s): the period when repeating.
  double period() const { return start_.back(); }
  bool repeat() const { return p_.repeat; }
  const WaypointParams& params() const { return p_; }

  /// Position (rad), velocity (rad/s), acceleration (rad/s^2) at t (s), into arrays of joints().
  void eval(double t, double* q, double* qd, double* qdd) const {
    const std::size_t n = joints();
    const double T = period();
    if (p_.repeat && t > 0) t = std::fmod(t, T);
    if (t <= 0 || (!p_.repeat && t >= T)) {
      const auto& w = t <= 0 ? p_.points.front() : p_.points.back();
      for (std::size_t j = 0; j < n; ++j) {
        q[j] = w[j];
        qd[j] = qdd[j] = 0.0;
      }
      return;
    }
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(start_.begin(), start_.end(), t) - start_.begin()) - 1;
    const std::size_t kk = std::min(k, segments() - 1);
    const double d = p_.durations[kk];
    double s = 0, ds = 0, dds = 0;
    detail::min_jerk((t - start_[kk]) / d, s, ds, dds);
    const auto& a = p_.points[kk];
    const auto& b = p_.points[(kk + 1) % p_.points.size()];
    for (std::size_t j = 0; j < n; ++j) {
      const double D = b[j] - a[j];
      q[j] = a[j] + D * s;
      qd[j] = D * ds / d;
      qdd[j] = D * dds / (d * d);
    }
  }

 private:
  WaypointParams p_{};
  std::vector<double> start_{0.0};
};

/// A trajectory table: times t_k (s, t_0 = 0, strictly increasing), positions q (rad, row-major
/// rows x joints) and, optionally, velocities and accelerations in the same layout.
struct TrajectoryTable {
  std::size_t joints = 0;
  std::vector<double> t;
  std::vector<double> q, qd, qdd;  ///< qd, qdd empty: derived from the spline
  bool repeat = false;             ///< periodic with period t_last (q, qd, qdd at t_last = at 0)

  bool operator==(const TrajectoryTable&) const = default;  ///< every field (construction cache key)
};

/// C^2 interpolation of a TrajectoryTable with exact derivatives.
class SampledPath {
 public:
  SampledPath() = default;
  explicit SampledPath(const TrajectoryTable& tab) : tab_(tab) {
    if (tab_.qd.empty() && tab_.t.size() >= 2) spline_moments();
  }

  /// >= 2 rows, t_0 = 0, t strictly increasing, every entry finite, sizes consistent; with
  /// repeat, the last row equals the first (within 1e-9).
  static std::string validate(const TrajectoryTable& tab) {
    const std::size_t r = tab.t.size(), n = tab.joints;
    if (n == 0) return "no joint columns";
    if (r < 2) return "at least 2 rows are needed";
    if (tab.q.size() != r * n) return "position columns do not match the joint count";
    if (!(tab.qd.empty() && tab.qdd.empty()) && (tab.qd.size() != r * n || tab.qdd.size() != r * n))
      return "velocity/acceleration columns do not match the joint count";
    if (tab.t[0] != 0.0) return "the first time must be 0";
    for (std::size_t k = 1; k < r; ++k)
      if (!(tab.t[k] > tab.t[k - 1])) return "times must increase strictly (row " + std::to_string(k + 1) + ")";
    if (tab.repeat)
      for (std::size_t j = 0; j < n; ++j) {
        const auto same = [&](const std::vector<double>& v) {
          return v.empty() || std::fabs(v[(r - 1) * n + j] - v[j]) <= 1e-9;
        };
        if (!same(tab.q) || !same(tab.qd) || !same(tab.qdd))
          return "repeat: the last row must equal the first (joint " + std::to_string(j + 1) + ")";
      }
    return "";
  }

  std::size_t joints() const { return tab_.joints; }
  double period() const { return tab_.t.empty() ? 1.0 : tab_.t.back(); }
  bool repeat() const { return tab_.repeat; }
  const TrajectoryTable& table() const { return tab_; }

  /// Position, velocity, acceleration at t (s). Outside [0, t_last] (without repeat) the path
  /// holds the first / last position with zero velocity and acceleration.
  void eval(double t, double* q, double* qd, double* qdd) const {
    const std::size_t n = tab_.joints, r = tab_.t.size();
    const double T = period();
    if (tab_.repeat && t > 0) t = std::fmod(t, T);
    if (t <= 0 || (!tab_.repeat && t >= T)) {
      const std::size_t row = t <= 0 ? 0 : r - 1;
      for (std::size_t j = 0; j < n; ++j) {
        q[j] = tab_.q[row * n + j];
        qd[j] = qdd[j] = 0.0;
      }
      return;
    }
    const auto it = std::upper_bound(tab_.t.begin(), tab_.t.end(), t);
    const std::size_t k = std::min(static_cast<std::size_t>(it - tab_.t.begin()) - 1, r - 2);
    const double h = tab_.t[k + 1] - tab_.t[k];
    const double u = (t - tab_.t[k]) / h;
    for (std::size_t j = 0; j < n; ++j) {
      const double q0 = tab_.q[k * n + j], q1 = tab_.q[(k + 1) * n + j];
      if (tab_.qd.empty()) {
        // Cubic spline with moments m (second derivatives at the knots).
        const double m0 = m_[k * n + j], m1 = m_[(k + 1) * n + j];
        const double a = 1.0 - u, b = u;
        q[j] = a * q0 + b * q1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
        qd[j] = (q1 - q0) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
        qdd[j] = a * m0 + b * m1;
      } else {
        // Quintic Hermite: matches q, qd, qdd at both knots.
        const double v0 = tab_.qd[k * n + j] * h, v1 = tab_.qd[(k + 1) * n + j] * h;
        const double a0 = tab_.qdd[k * n + j] * h * h, a1 = tab_.qdd[(k + 1) * n + j] * h * h;
        const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
        const double h0 = 1 - 10 * u3 + 15 * u4 - 6 * u5, h1 = u - 6 * u3 + 8 * u4 - 3 * u5,
                     h2 = 0.5 * (u2 - 3 * u3 + 3 * u4 - u5), h3 = 0.5 * (u3 - 2 * u4 + u5),
                     h4 = -4 * u3 + 7 * u4 - 3 * u5, h5 = 10 * u3 - 15 * u4 + 6 * u5;
        const double d0 = -30 * u2 + 60 * u3 - 30 * u4, d1 = 1 - 18 * u2 + 32 * u3 - 15 * u4,
                     d2 = 0.5 * (2 * u - 9 * u2 + 12 * u3 - 5 * u4), d3 = 0.5 * (3 * u2 - 8 * u3 + 5 * u4),
                     d4 = -12 * u2 + 28 * u3 - 15 * u4, d5 = 30 * u2 - 60 * u3 + 30 * u4;
        const double s0 = -60 * u + 180 * u2 - 120 * u3, s1 = -36 * u + 96 * u2 - 60 * u3,
                     s2 = 0.5 * (2 - 18 * u + 36 * u2 - 20 * u3), s3 = 0.5 * (6 * u - 24 * u2 + 20 * u3),
                     s4 = -24 * u + 84 * u2 - 60 * u3, s5 = 60 * u - 180 * u2 + 120 * u3;
        q[j] = h0 * q0 + h1 * v0 + h2 * a0 + h3 * a1 + h4 * v1 + h5 * q1;
        qd[j] = (d0 * q0 + d1 * v0 + d2 * a0 + d3 * a1 + d4 * v1 + d5 * q1) / h;
        qdd[j] = (s0 * q0 + s1 * v0 + s2 * a0 + s3 * a1 + s4 * v1 + s5 * q1) / (h * h);
      }
    }
  }

 private:
  // Spline moments per joint: natural (m = 0 at both ends) or periodic (m_0 = m_last and the
  // slope continuous across t_last -> 0), by the Thomas algorithm (+ Sherman-Morrison when periodic).
  void spline_moments() {
    const std::size_t n = tab_.joints, r = tab_.t.size();
    m_.assign(r * n, 0.0);
    std::vector<double> h(r - 1);
    for (std::size_t k = 0; k + 1 < r; ++k) h[k] = tab_.t[k + 1] - tab_.t[k];
    const auto qv = [&](std::size_t k, std::size_t j) { return tab_.q[k * n + j]; };
    if (!tab_.repeat || r < 3) {
      if (r < 3) return;
      const std::size_t m = r - 2;  // unknowns m_1..m_{r-2}
      std::vector<double> a(m), b(m), c(m), d(m);
      for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t i = 0; i < m; ++i) {
          const std::size_t k = i + 1;
          a[i] = h[k - 1];
          b[i] = 2.0 * (h[k - 1] + h[k]);
          c[i] = h[k];
          d[i] = 6.0 * ((qv(k + 1, j) - qv(k, j)) / h[k] - (qv(k, j) - qv(k - 1, j)) / h[k - 1]);
        }
        std::vector<double> x = thomas(a, b, c, d);
        for (std::size_t i = 0; i < m; ++i) m_[(i + 1) * n + j] = x[i];
      }
      return;
    }
    // Periodic: unknowns m_0..m_{r-2} (m_{r-1} = m_0), cyclic tridiagonal.
    const std::size_t m = r - 1;
    std::vector<double> a(m), b(m), c(m), d(m);
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < m; ++i) {
        const double hp = h[(i + m - 1) % m], hn = h[i];
        const double qp = i == 0 ? qv(r - 2, j) : qv(i - 1, j);
        a[i] = hp;
        b[i] = 2.0 * (hp + hn);
        c[i] = hn;
        d[i] = 6.0 * ((qv(i + 1, j) - qv(i, j)) / hn - (qv(i, j) - qp) / hp);
      }
      std::vector<double> x = cyclic(a, b, c, d);
      for (std::size_t i = 0; i < m; ++i) m_[i * n + j] = x[i];
      m_[(r - 1) * n + j] = x[0];
    }
  }
  // Tridiagonal solve: a sub-, b main, c super-diagonal (a[0], c[m-1] unused). Diagonally dominant here.
  static std::vector<double> thomas(std::vector<double> a, std::vector<double> b, std::vector<double> c,
                                    std::vector<double> d) {
    const std::size_t m = b.size();
    for (std::size_t i = 1; i < m; ++i) {
      const double w = a[i] / b[i - 1];
      b[i] -= w * c[i - 1];
      d[i] -= w * d[i - 1];
    }
    std::vector<double> x(m);
    x[m - 1] = d[m - 1] / b[m - 1];
    for (std::size_t i = m - 1; i-- > 0;) x[i] = (d[i] - c[i] * x[i + 1]) / b[i];
    return x;
  }
  // Cyclic tridiagonal (a[0] couples to x[m-1], c[m-1] to x[0]) by Sherman-Morrison.
  static std::vector<double> cyclic(const std::vector<double>& a, std::vector<double> b, const std::vector<double>& c,
                                    const std::vector<double>& d) {
    const std::size_t m = b.size();
    if (m == 1) return {0.0};
    if (m == 2) {
      // [b0, a0 + c0; a1 + c1, b1] x = d
      const double p = a[0] + c[0], s = a[1] + c[1], det = b[0] * b[1] - p * s;
      return {(d[0] * b[1] - p * d[1]) / det, (b[0] * d[1] - s * d[0]) / det};
    }
    const double alpha = c[m - 1], beta = a[0], gamma = -b[0];
    b[0] -= gamma;
    b[m - 1] -= alpha * beta / gamma;
    std::vector<double> x = thomas(a, b, c, d);
    std::vector<double> u(m, 0.0);
    u[0] = gamma;
    u[m - 1] = alpha;
    std::vector<double> z = thomas(a, b, c, u);
    const double fact = (x[0] + beta * x[m - 1] / gamma) / (1.0 + z[0] + beta * z[m - 1] / gamma);
    for (std::size_t i = 0; i < m; ++i) x[i] -= fact * z[i];
    return x;
  }

  TrajectoryTable tab_{};
  std::vector<double> m_;
};

}  // namespace snarc::sim
