// Gaussian radial-basis-function layer (3)-(4): sigma_k(x) = exp(-||x~ - mu_k||^2 / lambda_k^2)
// on the scaled network input x~ = (x - offset) .* gain, x = x_d = [q_d; qd_d; qdd_d] in R^{3N}.
#pragma once

#include <cstddef>

#include "snarc/core/math.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core {

/// RBF layer with capacity L centres, of which the first `count` are active.
///
/// The per-dimension input scaling is an interpretation: the paper's (3) uses one width per
/// centre on the raw input; scaling each input dimension first makes one width meaningful for
/// inputs in rad, rad/s and rad/s^2 at once. gain = 1, offset = 0 gives the paper's form.
template <class Scalar, std::size_t N, std::size_t L>
struct RbfNetwork {
  static constexpr std::size_t kInputs = 3 * N;  ///< dim of x_d
  static constexpr std::size_t kCapacity = L;

  std::size_t count = L;                                 ///< active centres, 1..L
  Vec<Scalar, kInputs> offset = filled<Scalar, kInputs>(Scalar(0));  ///< subtracted from x
  Vec<Scalar, kInputs> gain = filled<Scalar, kInputs>(Scalar(1));    ///< multiplies x - offset
  std::array<Vec<Scalar, kInputs>, L> centre{};          ///< mu_k, in scaled coordinates
  Vec<Scalar, L> width = filled<Scalar, L>(Scalar(1));   ///< lambda_k > 0, scaled coordinates

  /// Ok, or InvalidNetwork when count is 0 or above L, a width is not finite and > 0, a gain
  /// is not finite and > 0, or an offset/centre entry is not finite.
  [[nodiscard]] Status validate() const {
    if (count == 0 || count > L) return Status::InvalidNetwork;
    for (std::size_t j = 0; j < kInputs; ++j)
      if (!math::isfinite(gain[j]) || !(gain[j] > Scalar(0)) || !math::isfinite(offset[j]))
        return Status::InvalidNetwork;
    for (std::size_t k = 0; k < count; ++k) {
      if (!math::isfinite(width[k]) || !(width[k] > Scalar(0))) return Status::InvalidNetwork;
      for (std::size_t j = 0; j < kInputs; ++j)
        if (!math::isfinite(centre[k][j])) return Status::InvalidNetwork;
    }
    return Status::Ok;
  }

  /// Scaled input x~ = (x - offset) .* gain.
  Vec<Scalar, kInputs> scale(const Vec<Scalar, kInputs>& x) const {
    Vec<Scalar, kInputs> y{};
    for (std::size_t j = 0; j < kInputs; ++j) y[j] = (x[j] - offset[j]) * gain[j];
    return y;
  }

  /// Network input x_d = [q_d; qd_d; qdd_d] (rad, rad/s, rad/s^2).
  static Vec<Scalar, kInputs> input(const Vec<Scalar, N>& q_d, const Vec<Scalar, N>& qd_d,
                                    const Vec<Scalar, N>& qdd_d) {
    Vec<Scalar, kInputs> x{};
    for (std::size_t i = 0; i < N; ++i) {
      x[i] = q_d[i];
      x[N + i] = qd_d[i];
      x[2 * N + i] = qdd_d[i];
    }
    return x;
  }

  /// (3): sigma(x) in (0, 1]^count; entries from `count` to L-1 are set to 0.
  void evaluate(const Vec<Scalar, kInputs>& x, Vec<Scalar, L>& sigma) const {
    Vec<Scalar, L> inv_w2{};
    inverse_widths_squared(inv_w2);
    evaluate(x, inv_w2, sigma);
  }

  /// Same, with 1 / lambda_k^2 precomputed by inverse_widths_squared() (no division per neuron).
  void evaluate(const Vec<Scalar, kInputs>& x, const Vec<Scalar, L>& inv_w2, Vec<Scalar, L>& sigma) const {
    evaluate_scaled(scale(x), inv_w2, sigma);
  }

  /// Same, on the already scaled input xs = scale(x).
  void evaluate_scaled(const Vec<Scalar, kInputs>& xs, const Vec<Scalar, L>& inv_w2, Vec<Scalar, L>& sigma) const {
    for (std::size_t k = 0; k < count; ++k) {
      Scalar d2{0};
      for (std::size_t j = 0; j < kInputs; ++j) {
        const Scalar d = xs[j] - centre[k][j];
        d2 += d * d;
      }
      sigma[k] = math::exp(-d2 * inv_w2[k]);
    }
    for (std::size_t k = count; k < L; ++k) sigma[k] = Scalar(0);
  }

  /// inv_w2[k] = 1 / lambda_k^2 for the active centres.
  void inverse_widths_squared(Vec<Scalar, L>& inv_w2) const {
    for (std::size_t k = 0; k < L; ++k) inv_w2[k] = k < count ? Scalar(1) / (width[k] * width[k]) : Scalar(0);
  }

  /// Same width lambda for every active centre.
  void set_width(Scalar lambda) {
    for (auto& w : width) w = lambda;
  }

  /// Place centres on a regular grid over the box [lo, hi] (raw input units): `per_dim[j]`
  /// points along dimension j (1 means the box midpoint). Returns InvalidNetwork when the
  /// grid has more than L points or a count is 0; `count` becomes the number of points.
  [[nodiscard]] Status place_on_grid(const Vec<Scalar, kInputs>& lo, const Vec<Scalar, kInputs>& hi,
                                     const std::array<std::size_t, kInputs>& per_dim) {
    std::size_t total = 1;
    for (std::size_t j = 0; j < kInputs; ++j) {
      if (per_dim[j] == 0) return Status::InvalidNetwork;
      total *= per_dim[j];
      if (total > L) return Status::InvalidNetwork;
    }
    for (std::size_t k = 0; k < total; ++k) {
      // Mixed-radix digits of k give the grid index along each dimension.
      std::size_t rest = k;
      Vec<Scalar, kInputs> p{};
      for (std::size_t j = 0; j < kInputs; ++j) {
        const std::size_t idx = rest % per_dim[j];
        rest /= per_dim[j];
        const Scalar f = per_dim[j] == 1 ? Scalar(0.5)
                                         : static_cast<Scalar>(idx) / static_cast<Scalar>(per_dim[j] - 1);
        p[j] = lo[j] + f * (hi[j] - lo[j]);
      }
      centre[k] = scale(p);
    }
    count = total;
    return Status::Ok;
  }

  /// Place `n` centres (1..L) at x_d(t0 + k T / n), k = 0..n-1, along a desired trajectory of
  /// period T (s). `xd(t)` returns the raw network input at time t.
  template <class Fn>
  [[nodiscard]] Status place_along(Fn&& xd, Scalar t0, Scalar period, std::size_t n) {
    if (n == 0 || n > L || !(period > Scalar(0))) return Status::InvalidNetwork;
    for (std::size_t k = 0; k < n; ++k)
      centre[k] = scale(xd(t0 + period * static_cast<Scalar>(k) / static_cast<Scalar>(n)));
    count = n;
    return Status::Ok;
  }

  /// Place `n` centres (1..L) at equal arc length, in scaled coordinates, along one period T
  /// (s) of x_d(t): where x_d moves fast the centres are as dense as where it moves slowly, so
  /// sum_k sigma_k(x_d(t)) stays nearly constant along the path. The curve is walked in
  /// `samples` straight pieces (two passes, no storage).
  template <class Fn>
  [[nodiscard]] Status place_by_arc_length(Fn&& xd, Scalar t0, Scalar period, std::size_t n, std::size_t samples = 4000) {
    if (n == 0 || n > L || !(period > Scalar(0)) || samples < n) return Status::InvalidNetwork;
    const Scalar dt = period / static_cast<Scalar>(samples);
    // Piece k runs from a = x~(t0 + k dt) to b = x~(t0 + (k+1) dt); b becomes the next a
    // (the same time expression, so the same point: one evaluation per piece end).
    auto piece = [&](std::size_t k, Vec<Scalar, kInputs>& a, Vec<Scalar, kInputs>& b) {
      if (k == 0) a = scale(xd(t0 + dt * static_cast<Scalar>(k)));
      else a = b;
      b = scale(xd(t0 + dt * static_cast<Scalar>(k + 1)));
      Scalar d2{0};
      for (std::size_t j = 0; j < kInputs; ++j) d2 += (b[j] - a[j]) * (b[j] - a[j]);
      return math::sqrt(d2);
    };
    // First pass: the length of one period.
    Vec<Scalar, kInputs> a{}, b{};
    Scalar total{0};
    for (std::size_t k = 0; k < samples; ++k) total += piece(k, a, b);
    if (!(total > Scalar(0))) return place_along(xd, t0, period, n);
    // Second pass: a centre each total / n, interpolated within its piece.
    const Scalar step = total / static_cast<Scalar>(n);
    Scalar walked{0};
    std::size_t placed = 0;
    for (std::size_t k = 0; k < samples && placed < n; ++k) {
      const Scalar len = piece(k, a, b);
      while (placed < n && walked + len >= step * static_cast<Scalar>(placed)) {
        const Scalar f = len > Scalar(0) ? (step * static_cast<Scalar>(placed) - walked) / len : Scalar(0);
        for (std::size_t j = 0; j < kInputs; ++j) centre[placed][j] = a[j] + f * (b[j] - a[j]);
        ++placed;
      }
      walked += len;
    }
    count = placed;
    return placed == n ? Status::Ok : Status::InvalidNetwork;
  }

  /// Lipschitz constant of x~ -> ||sigma(x~)|| in scaled coordinates:
  /// ||grad sigma_k|| <= sqrt(2/e) / lambda_k, so Lip <= sqrt(sum_k 2 / (e lambda_k^2)).
  Scalar norm_lipschitz() const {
    Scalar s{0};
    for (std::size_t k = 0; k < count; ++k)
      s += Scalar(2) / (Scalar(2.718281828459045) * width[k] * width[k]);
    return math::sqrt(s);
  }

  /// Lipschitz constant of x~ -> ||sigma(x~)||_1 = sum_k sigma_k: sum_k sqrt(2/e) / lambda_k.
  Scalar norm1_lipschitz() const {
    Scalar s{0};
    for (std::size_t k = 0; k < count; ++k) s += Scalar(0.8577638849607068) / width[k];
    return s;
  }
};

/// Upper estimates of sup_t ||sigma(x_d(t))||_2 and ||.||_1 over [t0, t1].
template <class Scalar>
struct SigmaSup {
  Scalar two = Scalar(0);
  Scalar one = Scalar(0);
};

/// Upper estimate of sup_t ||sigma(x_d(t))|| over [t0, t1]: the largest sampled norm at step dt
/// plus the Lipschitz margin over half the largest scaled step between samples (the chord; it
/// equals the arc length to O(dt^2)). Never above sqrt(count) (2-norm) or count (1-norm).
/// `xd(t)` returns the raw input.
template <class Scalar, std::size_t N, std::size_t L, class Fn>
SigmaSup<Scalar> sigma_sups(const RbfNetwork<Scalar, N, L>& net, Fn&& xd, Scalar t0, Scalar t1, Scalar dt) {
  constexpr std::size_t D = RbfNetwork<Scalar, N, L>::kInputs;
  Vec<Scalar, L> sigma{}, inv_w2{};
  net.inverse_widths_squared(inv_w2);
  Scalar best{0}, best1{0};
  Scalar max_step{0};
  Vec<Scalar, D> prev = net.scale(xd(t0));
  for (Scalar t = t0; t <= t1; t += dt) {
    const Vec<Scalar, D> xs = net.scale(xd(t));
    net.evaluate_scaled(xs, inv_w2, sigma);
    best = math::max(best, math::sqrt(dot(sigma, sigma)));
    Scalar s1{0};
    for (std::size_t k = 0; k < net.count; ++k) s1 += sigma[k];
    best1 = math::max(best1, s1);
    Scalar d2{0};
    for (std::size_t j = 0; j < D; ++j) d2 += (xs[j] - prev[j]) * (xs[j] - prev[j]);
    max_step = math::max(max_step, math::sqrt(d2));
    prev = xs;
  }
  const Scalar half = max_step * Scalar(0.5);
  SigmaSup<Scalar> out;
  out.two = math::min(best + net.norm_lipschitz() * half, math::sqrt(static_cast<Scalar>(net.count)));
  out.one = math::min(best1 + net.norm1_lipschitz() * half, static_cast<Scalar>(net.count));
  return out;
}

/// The 2-norm part of sigma_sups().
template <class Scalar, std::size_t N, std::size_t L, class Fn>
Scalar sigma_norm_sup(const RbfNetwork<Scalar, N, L>& net, Fn&& xd, Scalar t0, Scalar t1, Scalar dt) {
  return sigma_sups(net, xd, t0, t1, dt).two;
}

}  // namespace snarc::core
