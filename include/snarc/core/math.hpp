// Scalar maths used by the core: the only place that calls <cmath>, so a port (e.g. to an
// approximated or fixed-point implementation) changes one file.
#pragma once

#include <cmath>

namespace snarc::core::math {

template <class Scalar> inline Scalar exp(Scalar x) { return std::exp(x); }
template <class Scalar> inline Scalar tanh(Scalar x) { return std::tanh(x); }
template <class Scalar> inline Scalar sqrt(Scalar x) { return std::sqrt(x); }
template <class Scalar> constexpr Scalar abs(Scalar x) { return x < Scalar(0) ? -x : x; }
template <class Scalar> inline bool isfinite(Scalar x) { return std::isfinite(x); }
template <class Scalar> constexpr Scalar min(Scalar a, Scalar b) { return b < a ? b : a; }
template <class Scalar> constexpr Scalar max(Scalar a, Scalar b) { return a < b ? b : a; }
template <class Scalar> constexpr Scalar clamp(Scalar x, Scalar lo, Scalar hi) {
  return x < lo ? lo : (hi < x ? hi : x);
}

}  // namespace snarc::core::math
