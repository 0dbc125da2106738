// Projection (2) onto the convex sets the adaptive laws (11)-(12) need: an interval for
// alpha_hat and, for W_hat, a Euclidean ball per row, a box, or a Frobenius ball.
// Two forms: the continuous-time operator of (2) (for continuous-time integration) and the
// sampled form used by the digital controller: apply the update, then project the result
// back onto the set (Euclidean projection), so the estimate is never outside it.
#pragma once

#include <cstddef>
#include <limits>

#include "snarc/core/math.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core {

/// Closed interval [lo, hi].
template <class Scalar>
struct Interval {
  Scalar lo = Scalar(0);
  Scalar hi = Scalar(1);

  [[nodiscard]] Status validate() const {
    if (!math::isfinite(lo) || !math::isfinite(hi) || !(lo <= hi)) return Status::InvalidProjectionBound;
    return Status::Ok;
  }
  bool contains(Scalar x) const { return x >= lo && x <= hi; }
  /// Euclidean projection onto [lo, hi]; a NaN goes to lo.
  Scalar project(Scalar x) const {
    if (!(x >= lo)) return lo;  // also catches NaN
    return x > hi ? hi : x;
  }
  /// Operator (2) in one dimension: the rate zeta, with its outward part removed on the boundary.
  Scalar rate(Scalar x, Scalar zeta) const {
    if (x >= hi && zeta > Scalar(0)) return Scalar(0);
    if (x <= lo && zeta < Scalar(0)) return Scalar(0);
    return zeta;
  }
};

/// Shape of the convex set that keeps W_hat (N x L) bounded.
enum class WeightSetKind : int {
  RowBall = 0,    ///< ||W_i|| <= bound[i] for every row i (the paper-notes' w_bar_i).
  Box = 1,        ///< |W_ik| <= bound[i] for every entry of row i.
  Frobenius = 2,  ///< ||W||_F <= bound[0].
};

/// Convex set for W_hat and its projections. Only the first `cols` columns are used.
template <class Scalar, std::size_t N, std::size_t L>
struct WeightSet {
  WeightSetKind kind = WeightSetKind::RowBall;
  Vec<Scalar, N> bound = filled<Scalar, N>(Scalar(1));

  [[nodiscard]] Status validate() const {
    const std::size_t n = kind == WeightSetKind::Frobenius ? 1 : N;
    for (std::size_t i = 0; i < n; ++i)
      if (!math::isfinite(bound[i]) || !(bound[i] > Scalar(0))) return Status::InvalidProjectionBound;
    return Status::Ok;
  }

  /// Bound on |(W sigma)_i| for any W in the set when ||sigma||_2 <= sup2 and
  /// ||sigma||_1 <= sup1: RowBall w_i sup2 (Cauchy-Schwarz); Box b_i sup1; Frobenius w_F sup2.
  Scalar output_bound(std::size_t i, Scalar sup2, Scalar sup1) const {
    switch (kind) {
      case WeightSetKind::RowBall: return bound[i] * sup2;
      case WeightSetKind::Box: return bound[i] * sup1;
      case WeightSetKind::Frobenius: return bound[0] * sup2;
    }
    return bound[i] * sup2;
  }

  /// True when W is inside the set (with relative tolerance tol on the norms).
  bool contains(const Mat<Scalar, N, L>& w, std::size_t cols, Scalar tol = Scalar(0)) const {
    switch (kind) {
      case WeightSetKind::RowBall:
        for (std::size_t i = 0; i < N; ++i)
          if (!(row_norm(w, i, cols) <= bound[i] * (Scalar(1) + tol))) return false;
        return true;
      case WeightSetKind::Box:
        for (std::size_t i = 0; i < N; ++i)
          for (std::size_t k = 0; k < cols; ++k)
            if (!(math::abs(w[i][k]) <= bound[i] * (Scalar(1) + tol))) return false;
        return true;
      case WeightSetKind::Frobenius:
        return frobenius(w, cols) <= bound[0] * (Scalar(1) + tol);
    }
    return false;
  }

  /// Sampled-time form: W <- nearest point of the set (Euclidean / Frobenius metric).
  /// Non-finite entries are first replaced by 0 so the result is always finite and inside.
  void project(Mat<Scalar, N, L>& w, std::size_t cols) const {
    for (auto& row : w)
      for (std::size_t k = 0; k < cols; ++k)
        if (!math::isfinite(row[k])) row[k] = Scalar(0);
    switch (kind) {
      case WeightSetKind::RowBall:
        for (std::size_t i = 0; i < N; ++i) shrink_row(w[i], cols, bound[i]);
        return;
      case WeightSetKind::Box:
        for (std::size_t i = 0; i < N; ++i)
          for (std::size_t k = 0; k < cols; ++k) w[i][k] = math::clamp(w[i][k], -bound[i], bound[i]);
        return;
      case WeightSetKind::Frobenius: {
        const Scalar f = frobenius(w, cols);
        if (f > bound[0]) {
          const Scalar c = bound[0] / f * (Scalar(1) - Scalar(4) * std::numeric_limits<Scalar>::epsilon());
          for (auto& row : w)
            for (std::size_t k = 0; k < cols; ++k) row[k] *= c;
        }
        return;
      }
    }
  }

  /// Continuous-time operator (2) with a per-row scalar gain (the Gamma_W of the controller):
  /// returns zeta unchanged inside the set or when it points inwards on the boundary,
  /// otherwise zeta with its component along the outward normal removed.
  /// A point within a relative 16 eps of the boundary counts as on it (so that a projected
  /// point, which is rounded slightly inwards, is treated as on the boundary).
  Mat<Scalar, N, L> rate(const Mat<Scalar, N, L>& w, const Mat<Scalar, N, L>& zeta, std::size_t cols) const {
    const Scalar on = Scalar(1) - Scalar(16) * std::numeric_limits<Scalar>::epsilon();
    Mat<Scalar, N, L> out = zeta;
    switch (kind) {
      case WeightSetKind::RowBall:
        for (std::size_t i = 0; i < N; ++i) {
          const Scalar n2 = row_dot(w[i], w[i], cols);
          const Scalar wz = row_dot(w[i], zeta[i], cols);
          if (n2 >= on * bound[i] * bound[i] && wz > Scalar(0) && n2 > Scalar(0))
            for (std::size_t k = 0; k < cols; ++k) out[i][k] -= wz / n2 * w[i][k];
        }
        return out;
      case WeightSetKind::Box:
        for (std::size_t i = 0; i < N; ++i)
          for (std::size_t k = 0; k < cols; ++k)
            if ((w[i][k] >= on * bound[i] && zeta[i][k] > Scalar(0)) || (w[i][k] <= -on * bound[i] && zeta[i][k] < Scalar(0)))
              out[i][k] = Scalar(0);
        return out;
      case WeightSetKind::Frobenius: {
        Scalar n2{0}, wz{0};
        for (std::size_t i = 0; i < N; ++i) {
          n2 += row_dot(w[i], w[i], cols);
          wz += row_dot(w[i], zeta[i], cols);
        }
        if (n2 >= on * bound[0] * bound[0] && wz > Scalar(0) && n2 > Scalar(0))
          for (std::size_t i = 0; i < N; ++i)
            for (std::size_t k = 0; k < cols; ++k) out[i][k] -= wz / n2 * w[i][k];
        return out;
      }
    }
    return out;
  }

  /// Euclidean norm of row i over the first cols entries.
  static Scalar row_norm(const Mat<Scalar, N, L>& w, std::size_t i, std::size_t cols) {
    return math::sqrt(row_dot(w[i], w[i], cols));
  }
  /// Frobenius norm over the first cols columns.
  static Scalar frobenius(const Mat<Scalar, N, L>& w, std::size_t cols) {
    Scalar s{0};
    for (std::size_t i = 0; i < N; ++i) s += row_dot(w[i], w[i], cols);
    return math::sqrt(s);
  }

 private:
  static Scalar row_dot(const Vec<Scalar, L>& a, const Vec<Scalar, L>& b, std::size_t cols) {
    Scalar s{0};
    for (std::size_t k = 0; k < cols; ++k) s += a[k] * b[k];
    return s;
  }
  // Scale a row back onto the ball of radius r; the factor is rounded down so that the
  // result's norm never exceeds r in floating point.
  static void shrink_row(Vec<Scalar, L>& row, std::size_t cols, Scalar r) {
    const Scalar n = math::sqrt(row_dot(row, row, cols));
    if (!(n > r)) return;
    const Scalar c = r / n * (Scalar(1) - Scalar(4) * std::numeric_limits<Scalar>::epsilon());
    for (std::size_t k = 0; k < cols; ++k) row[k] *= c;
  }
};

}  // namespace snarc::core
