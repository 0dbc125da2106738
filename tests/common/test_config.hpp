// Run-time settings of the randomized tests: the number of cases and the seed come from the
// command line (--cases=N, --seed=S) so that CI can run millions; defaults keep a local run short.
#pragma once

#include <cstdint>
#include <random>

namespace snarc::test {

struct Config {
  std::uint64_t cases_scale = 1;  ///< multiplies every test's default case count
  std::uint64_t cases = 0;        ///< when > 0, overrides every test's case count
  std::uint64_t seed = 12345;
};

/// The settings parsed by the test main.
Config& config();

/// The case count for a test whose default is `default_cases`.
inline std::uint64_t cases(std::uint64_t default_cases) {
  const Config& c = config();
  return c.cases > 0 ? c.cases : default_cases * c.cases_scale;
}

/// Portable uniform double in [a, b) from a 64-bit engine (the std distributions differ
/// between standard libraries; this does not).
inline double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * static_cast<double>(g() >> 11) * 0x1.0p-53;
}

}  // namespace snarc::test
