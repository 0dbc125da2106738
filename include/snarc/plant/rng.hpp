// Deterministic random numbers that give the same stream with every compiler and standard
// library: splitmix64 (seeding), xoshiro256** (stream), Box–Muller (normal deviates).
// std::mt19937_64 is portable but std::normal_distribution is not, hence this header.
#pragma once

#include <cmath>
#include <cstdint>

namespace snarc::plant {

/// splitmix64 (Steele, Lea, Flood 2014): one 64-bit output per call, advances `state`.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

/// xoshiro256** 1.0 (Blackman & Vigna 2018) seeded from splitmix64, plus uniform and normal
/// deviates. The integer and uniform streams are bit-identical on every platform. The normal
/// deviates use std::log / std::cos / std::sin (std::sqrt is exact per IEEE 754), so they are
/// bit-identical for a given libm; across libms they may differ in the last ulp.
class Rng {
 public:
  /// Seed the generator (any 64-bit value, including 0).
  constexpr explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  /// Restart the stream from `seed`; drops any cached normal deviate.
  constexpr void reseed(std::uint64_t seed) {
    std::uint64_t sm = seed;
    for (auto& w : s_) w = splitmix64(sm);
    has_spare_ = false;
    spare_ = 0.0;
  }

  /// Next raw 64-bit output.
  constexpr std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5U, 7) * 9U;
    const std::uint64_t t = s_[1] << 17U;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform double in [0, 1) with 53 random bits.
  constexpr double uniform() { return static_cast<double>(next_u64() >> 11U) * 0x1.0p-53; }

  /// Uniform double in (0, 1]: safe as the argument of log().
  constexpr double uniform_open0() {
    return static_cast<double>((next_u64() >> 11U) + 1U) * 0x1.0p-53;
  }

  /// Standard normal deviate (mean 0, std 1), Box–Muller: two uniforms give two deviates,
  /// r cos(2 pi u2) is returned now and r sin(2 pi u2) on the next call.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double two_pi = 6.283185307179586476925286766559;
    const double r = std::sqrt(-2.0 * std::log(uniform_open0()));
    const double th = two_pi * uniform();
    spare_ = r * std::sin(th);
    has_spare_ = true;
    return r * std::cos(th);
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << static_cast<unsigned>(k)) | (x >> static_cast<unsigned>(64 - k));
  }

  std::uint64_t s_[4]{};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace snarc::plant
