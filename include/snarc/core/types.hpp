// Fixed-size vector and matrix types of the core and the few loops over them it needs.
// Plain std::array with explicit loops: readable, no heap, compiles unchanged for a
// Cortex-M3. (Eigen would work too, but the core needs only a handful of dot products.)
#pragma once

#include <array>
#include <cstddef>

namespace snarc::core {

template <class Scalar, std::size_t N>
using Vec = std::array<Scalar, N>;

/// Row-major R x C matrix: m[row][col].
template <class Scalar, std::size_t R, std::size_t C>
using Mat = std::array<std::array<Scalar, C>, R>;

/// x . y
template <class Scalar, std::size_t N>
constexpr Scalar dot(const Vec<Scalar, N>& x, const Vec<Scalar, N>& y) {
  Scalar s{0};
  for (std::size_t i = 0; i < N; ++i) s += x[i] * y[i];
  return s;
}

/// y = A x
template <class Scalar, std::size_t R, std::size_t C>
constexpr Vec<Scalar, R> mul(const Mat<Scalar, R, C>& a, const Vec<Scalar, C>& x) {
  Vec<Scalar, R> y{};
  for (std::size_t i = 0; i < R; ++i) {
    Scalar s{0};
    for (std::size_t j = 0; j < C; ++j) s += a[i][j] * x[j];
    y[i] = s;
  }
  return y;
}

/// Diagonal matrix with `d` on the diagonal.
template <class Scalar, std::size_t N>
constexpr Mat<Scalar, N, N> diag(const Vec<Scalar, N>& d) {
  Mat<Scalar, N, N> m{};
  for (std::size_t i = 0; i < N; ++i) m[i][i] = d[i];
  return m;
}

/// Vector with every entry equal to v.
template <class Scalar, std::size_t N>
constexpr Vec<Scalar, N> filled(Scalar v) {
  Vec<Scalar, N> x{};
  for (auto& e : x) e = v;
  return x;
}

}  // namespace snarc::core
