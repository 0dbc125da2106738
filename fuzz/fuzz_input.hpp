// The fuzzer's bytes as a stream of controller samples, shared by the step() fuzz targets:
// each scalar is the next sizeof(T) bytes taken as they are (any bit pattern: NaN, inf,
// subnormals), so the targets see every input a broken sensor or caller could give.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "snarc/core/types.hpp"

namespace snarc::fuzz {

/// The next sizeof(T) bytes as a T (0 when fewer are left).
template <class T>
T take(const std::uint8_t*& d, std::size_t& n) {
  T v{};
  if (n >= sizeof v) {
    std::memcpy(&v, d, sizeof v);
    d += sizeof v;
    n -= sizeof v;
  }
  return v;
}

/// One call's inputs for N = 2: time, period, measurement, reference (the second joint's qd_d
/// and qdd_d are 0).
template <class T>
struct Sample {
  T t{}, ts{};
  core::Vec<T, 2> q{}, q_d{}, qd_d{}, qdd_d{};
};

/// Reads the next sample; false when fewer than 9 scalars are left.
template <class T>
bool next_sample(const std::uint8_t*& d, std::size_t& n, Sample<T>& s) {
  if (n < 9 * sizeof(T)) return false;
  s.t = take<T>(d, n);
  s.ts = take<T>(d, n);
  s.q = {take<T>(d, n), take<T>(d, n)};
  s.q_d = {take<T>(d, n), take<T>(d, n)};
  s.qd_d = {take<T>(d, n), T(0)};
  s.qdd_d = {take<T>(d, n), T(0)};
  return true;
}

}  // namespace snarc::fuzz
