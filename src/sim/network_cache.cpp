// Counters and generation of the construction cache (the entries live in snarc_builder.hpp,
// one small table per joint count and network capacity).
#include "snarc/sim/network_cache.hpp"

#include <atomic>

namespace snarc::sim {
namespace {
std::atomic<std::uint64_t> g_generation{0};
std::atomic<std::uint64_t> g_hits{0};
std::atomic<std::uint64_t> g_misses{0};
}  // namespace

NetworkCacheStats network_cache_stats() {
  return {g_hits.load(std::memory_order_relaxed), g_misses.load(std::memory_order_relaxed)};
}

void clear_network_cache() {
  g_generation.fetch_add(1, std::memory_order_acq_rel);
  g_hits.store(0, std::memory_order_relaxed);
  g_misses.store(0, std::memory_order_relaxed);
}

namespace detail {
std::uint64_t network_cache_generation() { return g_generation.load(std::memory_order_acquire); }
void network_cache_count(bool hit) { (hit ? g_hits : g_misses).fetch_add(1, std::memory_order_relaxed); }
}  // namespace detail

}  // namespace snarc::sim
