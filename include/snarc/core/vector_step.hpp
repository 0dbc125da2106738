// The vectorised controller step for host tools: the same control law as controller_step()
// (controller.hpp, the reference and MCU path) with the network and adaptation work in loops
// the compiler vectorises (SSE2 baseline; AVX2/FMA with -march=x86-64-v3):
//   - centres in structure-of-arrays (centre_t[j][k]), so the distance loop runs over k;
//   - exp by vmath::exp_neg (branch-free polynomial, <= 2 ulp of libm);
//   - sums (||sigma||^2, ||sigma||_1, W_i sigma, ||W_i||^2) with 8 partial sums (regrouped);
//   - the W update (11), the projection onto the weight set and the row norms in one pass.
// Tolerance against the scalar path: tests/core/test_vector_step.cpp (seeded random inputs).
// Header-only, no heap, no exceptions.
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include "snarc/core/controller.hpp"
#include "snarc/core/vector_math.hpp"

namespace snarc::core {

namespace vdetail {
constexpr std::size_t kLanes = 8;  // partial sums: two AVX registers of double, one of float

// Every loop below runs over all L entries, a compile-time bound: GCC then vectorises and
// unrolls it completely, where with a run-time bound (the network's count) the step took 1.8x
// as long (docs/performance.md, "The vector step's loops"). The entries from count to L-1 are
// zero in sigma and in every row of W, so the extra terms add exact zeros: the sums are those
// over the first count entries, bit for bit.

/// sum_k a[k] b[k] over all L entries, 8 partial sums (entry k in sum k mod 8).
template <class Scalar, std::size_t L>
inline Scalar dot_all(const Vec<Scalar, L>& a, const Vec<Scalar, L>& b) {
  Scalar acc[kLanes] = {};
  std::size_t k = 0;
  for (; k + kLanes <= L; k += kLanes)
    for (std::size_t j = 0; j < kLanes; ++j) acc[j] += a[k + j] * b[k + j];
  if constexpr (L % kLanes != 0)
    for (std::size_t j = 0; k < L; ++k, ++j) acc[j] += a[k] * b[k];
  Scalar s{0};
  for (Scalar v : acc) s += v;
  return s;
}

/// sum_k a[k] over all L entries, 8 partial sums.
template <class Scalar, std::size_t L>
inline Scalar sum_all(const Vec<Scalar, L>& a) {
  Scalar acc[kLanes] = {};
  std::size_t k = 0;
  for (; k + kLanes <= L; k += kLanes)
    for (std::size_t j = 0; j < kLanes; ++j) acc[j] += a[k + j];
  if constexpr (L % kLanes != 0)
    for (std::size_t j = 0; k < L; ++k, ++j) acc[j] += a[k];
  Scalar s{0};
  for (Scalar v : acc) s += v;
  return s;
}

/// Row update w += g sigma, non-finite entries to 0, optional clamp to [-b, b]; returns ||w||^2.
/// Entries with sigma_k = 0 and w_k = 0 stay 0 (a non-finite g gives NaN there, set to 0).
template <class Scalar, std::size_t L, bool Clamp>
inline Scalar update_row(Vec<Scalar, L>& w, Scalar g, const Vec<Scalar, L>& sigma, Scalar b) {
  Scalar acc[kLanes] = {};
  auto one = [&](std::size_t k, std::size_t j) {
    Scalar v = w[k] + g * sigma[k];
    v = (v - v) == Scalar(0) ? v : Scalar(0);  // NaN and inf fail the test: branch-free isfinite
    if constexpr (Clamp) {
      v = v < -b ? -b : v;
      v = v > b ? b : v;
    }
    w[k] = v;
    acc[j] += v * v;
  };
  std::size_t k = 0;
  for (; k + kLanes <= L; k += kLanes)
    for (std::size_t j = 0; j < kLanes; ++j) one(k + j, j);
  if constexpr (L % kLanes != 0)
    for (std::size_t j = 0; k < L; ++k, ++j) one(k, j);
  Scalar s{0};
  for (Scalar v : acc) s += v;
  return s;
}
}  // namespace vdetail

/// The network in structure-of-arrays form, made from an RbfNetwork by load().
template <class Scalar, std::size_t N, std::size_t L>
struct RbfSoa {
  static constexpr std::size_t kInputs = 3 * N;
  std::size_t count = 0;
  Vec<Scalar, kInputs> offset{}, gain{};
  std::array<Vec<Scalar, L>, kInputs> centre_t{};  ///< centre_t[j][k] = mu_k[j]; 0 from count on
  Vec<Scalar, L> neg_inv_w2{};                      ///< -1 / lambda_k^2; 0 from count on
  Vec<Scalar, L> live{};                            ///< 1 for k < count, 0 from count on

  void load(const RbfNetwork<Scalar, N, L>& net) {
    *this = RbfSoa{};
    count = net.count;
    offset = net.offset;
    gain = net.gain;
    for (std::size_t k = 0; k < count; ++k) {
      for (std::size_t j = 0; j < kInputs; ++j) centre_t[j][k] = net.centre[k][j];
      neg_inv_w2[k] = -(Scalar(1) / (net.width[k] * net.width[k]));
      live[k] = Scalar(1);
    }
  }

  /// (3) on the raw input x: sigma_k = exp(-||x~ - mu_k||^2 / lambda_k^2), exactly 0 from count
  /// to L-1 (the unused entries compute exp(0) and are multiplied by live_k = 0).
  void evaluate(const Vec<Scalar, kInputs>& x, Vec<Scalar, L>& sigma) const {
    Vec<Scalar, L> d2{};
    for (std::size_t j = 0; j < kInputs; ++j) {
      const Scalar xs = (x[j] - offset[j]) * gain[j];
      const Vec<Scalar, L>& c = centre_t[j];
      for (std::size_t k = 0; k < L; ++k) {
        const Scalar d = xs - c[k];
        d2[k] += d * d;
      }
    }
    // The exponent -d2 / lambda^2 <= 0, clamped to exp_neg's domain in a loop of its own.
    constexpr Scalar lo = vmath::exp_neg_lo<Scalar>();
    for (std::size_t k = 0; k < L; ++k) {
      const Scalar a = d2[k] * neg_inv_w2[k];
      d2[k] = a < lo ? lo : a;
    }
    for (std::size_t k = 0; k < L; ++k) sigma[k] = vmath::exp_neg_core(d2[k]);
    for (std::size_t k = 0; k < L; ++k) sigma[k] *= live[k];
  }
};

/// The vectorised kernel of controller_step_with() (see controller.hpp, detail::ScalarKernel).
template <class Scalar, std::size_t N, std::size_t L>
struct VectorKernel {
  const RbfSoa<Scalar, N, L>* soa = nullptr;

  void sigma(const ControllerParams<Scalar, N, L>&, const ControllerState<Scalar, N, L>&, const Vec<Scalar, 3 * N>& x,
             Vec<Scalar, L>& s) const {
    soa->evaluate(x, s);
  }
  static void sums(const Vec<Scalar, L>& s, std::size_t /*cols*/, Scalar& norm2, Scalar& norm1) {
    norm2 = vdetail::dot_all(s, s);
    norm1 = vdetail::sum_all(s);
  }
  static Scalar row_dot(const Vec<Scalar, L>& w, const Vec<Scalar, L>& s, std::size_t /*cols*/) {
    return vdetail::dot_all(w, s);
  }
  /// (11) + projection + row norms, one pass over W (a second only to scale rows back).
  static void adapt(const WeightSet<Scalar, N, L>& set, Mat<Scalar, N, L>& W, const Vec<Scalar, N>& g,
                    const Vec<Scalar, L>& s, std::size_t /*cols*/, Vec<Scalar, N>& row_norm) {
    const Scalar shrink = Scalar(1) - Scalar(4) * std::numeric_limits<Scalar>::epsilon();
    Vec<Scalar, N> n2{};
    for (std::size_t i = 0; i < N; ++i)
      n2[i] = set.kind == WeightSetKind::Box ? vdetail::update_row<Scalar, L, true>(W[i], g[i], s, set.bound[i])
                                             : vdetail::update_row<Scalar, L, false>(W[i], g[i], s, Scalar(0));
    switch (set.kind) {
      case WeightSetKind::Box:
        for (std::size_t i = 0; i < N; ++i) row_norm[i] = math::sqrt(n2[i]);
        return;
      case WeightSetKind::RowBall:
        for (std::size_t i = 0; i < N; ++i) {
          const Scalar n = math::sqrt(n2[i]), r = set.bound[i];
          row_norm[i] = n;
          if (!(n > r)) continue;
          const Scalar c = r / n * shrink;
          for (std::size_t k = 0; k < L; ++k) W[i][k] *= c;
          row_norm[i] = n * c;
        }
        return;
      case WeightSetKind::Frobenius: {
        Scalar f2{0};
        for (std::size_t i = 0; i < N; ++i) f2 += n2[i];
        const Scalar f = math::sqrt(f2);
        const Scalar c = f > set.bound[0] ? set.bound[0] / f * shrink : Scalar(1);
        for (std::size_t i = 0; i < N; ++i) {
          if (c < Scalar(1))
            for (std::size_t k = 0; k < L; ++k) W[i][k] *= c;
          row_norm[i] = math::sqrt(n2[i]) * c;
        }
        return;
      }
    }
  }
};

/// Controller with the vectorised step: Controller's interface (configure, reset, step, ...).
template <class Scalar, std::size_t N, std::size_t L>
class VectorController : public Controller<Scalar, N, L> {
  using Base = Controller<Scalar, N, L>;

 public:
  /// As Controller::configure(), and the structure-of-arrays copy of the network. The columns
  /// of W from the new count on are zeroed (a state kept from a larger network would otherwise
  /// enter the kernel's loops over L).
  [[nodiscard]] Status configure(const typename Base::Params& p, std::size_t* joint = nullptr) {
    const Status s = Base::configure(p, joint);
    if (!ok(s)) return s;
    soa_.load(this->params_.network);
    for (auto& row : this->state_.W)
      for (std::size_t k = this->params_.network.count; k < L; ++k) row[k] = Scalar(0);
    return s;
  }
  /// As controller_step(), with the vectorised kernel.
  [[nodiscard]] Status step(Scalar t, Scalar ts, const Vec<Scalar, N>& q, const Vec<Scalar, N>& q_d,
                            const Vec<Scalar, N>& qd_d, const Vec<Scalar, N>& qdd_d, Vec<Scalar, N>& u) {
    return controller_step_with(this->params_, this->state_, VectorKernel<Scalar, N, L>{&soa_}, t, ts, q, q_d, qd_d,
                                qdd_d, u);
  }

 private:
  RbfSoa<Scalar, N, L> soa_{};
};

}  // namespace snarc::core
