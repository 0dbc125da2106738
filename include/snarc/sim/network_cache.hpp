// The construction cache: a snarc controller's network design (input scaling, centres, width,
// sup ||sigma(x_d)||) depends only on its NetworkSpec, sigma_sup mode and the reference, so it
// is computed once per process and reused by the scenario check, every run and every Monte
// Carlo draw that has the same ones. A hit returns the very numbers a fresh design computes
// (the same code made them), so results do not depend on what ran before.
#pragma once

#include <cstdint>

namespace snarc::sim {

/// Designs computed (misses) and reused (hits) since the start or the last clear.
struct NetworkCacheStats {
  std::uint64_t hits = 0;
  std::uint64_t misses = 0;
};

/// Counters of the construction cache (all joint counts and capacities together).
NetworkCacheStats network_cache_stats();

/// Forgets every cached design and zeroes the counters (benchmarks of cold construction, tests).
void clear_network_cache();

namespace detail {
/// Bumped by clear_network_cache(); entries of an older generation are never used.
std::uint64_t network_cache_generation();
/// Counts one hit or miss.
void network_cache_count(bool hit);
}  // namespace detail

}  // namespace snarc::sim
