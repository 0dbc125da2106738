// Turns a run-time SnarcSpec into compile-time core parameters: sizes checked, K1 expanded,
// the network designed from the desired trajectory (input scaling from the range of x_d,
// centres along one period or on a grid, width), sup ||sigma(x_d)|| for the certificate.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "snarc/core/controller_params.hpp"
#include "snarc/sim/network_cache.hpp"
#include "snarc/sim/reference.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::sim {

namespace detail {
inline std::string joint_msg(const char* what, std::size_t got, std::size_t want) {
  std::ostringstream o;
  o << what << ": " << got << " entries, expected " << want << " (one per joint)";
  return o.str();
}
}  // namespace detail

namespace detail {
/// The network part of build_snarc_params(): input scaling, centres and width of p.network and
/// p.sigma_sup / p.sigma_sup1, from the network spec, the sup mode and the reference only.
template <std::size_t N, std::size_t L>
std::string design_network(const NetworkSpec& ns, SigmaSupMode mode, double sup_value, const ReferenceFn<N>& ref,
                           core::ControllerParams<double, N, L>& p) {
  using Net = core::RbfNetwork<double, N, L>;
  constexpr std::size_t D = Net::kInputs;
  // The network input along one period of the reference (raw units), sampled every ~1 ms.
  const double t0 = ref.periodic_start(), T = ref.period();
  auto xd = [&ref](double t) {
    const Reference<N> r = ref(t);
    return Net::input(r.q, r.qd, r.qdd);
  };
  core::Vec<double, D> lo{}, hi{};
  for (std::size_t j = 0; j < D; ++j) {
    lo[j] = 1e300;
    hi[j] = -1e300;
  }
  const std::size_t samples = std::max<std::size_t>(1000, static_cast<std::size_t>(T / 1e-3));
  for (std::size_t k = 0; k <= samples; ++k) {
    const auto x = xd(t0 + T * static_cast<double>(k) / static_cast<double>(samples));
    for (std::size_t j = 0; j < D; ++j) {
      lo[j] = std::min(lo[j], x[j]);
      hi[j] = std::max(hi[j], x[j]);
    }
  }

  // Input scaling: map each dimension's range onto [-1, 1] (auto), or as given.
  if (ns.auto_scaling) {
    for (std::size_t j = 0; j < D; ++j) {
      const double half = 0.5 * (hi[j] - lo[j]);
      p.network.offset[j] = 0.5 * (hi[j] + lo[j]);
      p.network.gain[j] = half > 1e-9 ? 1.0 / half : 1.0;
    }
  } else {
    if (ns.gain.size() != D || ns.offset.size() != D) return "network: gain and offset need 3N entries each";
    for (std::size_t j = 0; j < D; ++j) {
      p.network.gain[j] = ns.gain[j];
      p.network.offset[j] = ns.offset[j];
    }
  }

  // Centres: along one period of x_d(t), or on a grid over the (enlarged) range of x_d.
  if (ns.placement == Placement::ArcLength) {
    if (!core::ok(p.network.place_by_arc_length(xd, t0, T, ns.count))) return "network: cannot place the centres";
  } else if (ns.placement == Placement::Trajectory) {
    if (!core::ok(p.network.place_along(xd, t0, T, ns.count))) return "network: cannot place the centres";
  } else {
    if (ns.grid.size() != D) return "network.grid: needs 3N counts (one per input dimension)";
    std::array<std::size_t, D> per{};
    core::Vec<double, D> glo{}, ghi{};
    std::size_t total = 1;
    for (std::size_t j = 0; j < D; ++j) {
      per[j] = ns.grid[j];
      total *= std::max<std::size_t>(per[j], 1);
      const double m = ns.grid_margin * (hi[j] - lo[j]);
      glo[j] = lo[j] - m;
      ghi[j] = hi[j] + m;
    }
    if (total != ns.count) return "network.grid: the product of the grid counts must equal network.count";
    if (!core::ok(p.network.place_on_grid(glo, ghi, per))) return "network.grid: too many points for the capacity";
  }
  p.network.set_width(ns.width);

  // sup ||sigma(x_d(t))|| for the certificate.
  switch (mode) {
    case SigmaSupMode::Trajectory:
    {
      // Sampled finely (20000 points a period): the Lipschitz margin shrinks with the step.
      const auto sup = core::sigma_sups(p.network, xd, t0, t0 + T, T / 20000.0);
      p.sigma_sup = sup.two;
      p.sigma_sup1 = sup.one;
      // Before the periodic part (a smooth-start ramp) x_d differs: take the global bound then.
      if (t0 > 0) p.sigma_sup = p.sigma_sup1 = 0;
      break;
    }
    case SigmaSupMode::Global: p.sigma_sup = p.sigma_sup1 = 0; break;
    case SigmaSupMode::Value:
      p.sigma_sup = sup_value;
      p.sigma_sup1 = 0;
      break;
  }
  return "";
}

/// One cached design: its key (reference, network spec, sup mode) and its result.
template <std::size_t N, std::size_t L>
struct NetworkDesign {
  ReferenceFn<N> ref;
  NetworkSpec spec;
  SigmaSupMode mode;
  double sup_value;
  std::uint64_t generation;
  core::RbfNetwork<double, N, L> network;
  double sigma_sup, sigma_sup1;
};

/// The designs of one (N, L): a few, the oldest replaced first; shared by all threads.
template <std::size_t N, std::size_t L>
struct NetworkDesignCache {
  static constexpr std::size_t kEntries = 8;
  std::mutex mutex;
  std::vector<std::unique_ptr<NetworkDesign<N, L>>> entries;
  std::size_t next = 0;
};

template <std::size_t N, std::size_t L>
NetworkDesignCache<N, L>& network_design_cache() {
  static NetworkDesignCache<N, L> cache;
  return cache;
}

/// design_network() through the construction cache (network_cache.hpp): a hit copies the
/// stored design, a miss designs (outside the lock) and stores it. Errors are not stored.
template <std::size_t N, std::size_t L>
std::string design_network_cached(const NetworkSpec& ns, SigmaSupMode mode, double sup_value, const ReferenceFn<N>& ref,
                                  core::ControllerParams<double, N, L>& p) {
  NetworkDesignCache<N, L>& cache = network_design_cache<N, L>();
  const std::uint64_t gen = network_cache_generation();
  // A NaN sup_value never equals itself: such a spec is designed every time (and fails validation).
  auto same = [&](const NetworkDesign<N, L>& d) {
    return d.generation == gen && d.mode == mode && d.sup_value == sup_value && d.spec == ns && d.ref.same_source(ref);
  };
  {
    const std::lock_guard<std::mutex> lock(cache.mutex);
    for (const auto& d : cache.entries)
      if (same(*d)) {
        p.network = d->network;
        p.sigma_sup = d->sigma_sup;
        p.sigma_sup1 = d->sigma_sup1;
        network_cache_count(true);
        return "";
      }
  }
  if (std::string e = design_network<N, L>(ns, mode, sup_value, ref, p); !e.empty()) return e;
  network_cache_count(false);
  auto d = std::make_unique<NetworkDesign<N, L>>(NetworkDesign<N, L>{ref, ns, mode, sup_value, gen, p.network, p.sigma_sup, p.sigma_sup1});
  const std::lock_guard<std::mutex> lock(cache.mutex);
  if (cache.entries.size() < NetworkDesignCache<N, L>::kEntries) {
    cache.entries.push_back(std::move(d));
  } else {
    cache.entries[cache.next] = std::move(d);
    cache.next = (cache.next + 1) % NetworkDesignCache<N, L>::kEntries;
  }
  return "";
}
}  // namespace detail

/// Fills `p` from `spec` for a reference `ref` and output limits `limit` (per joint).
/// Returns "" on success, else what is wrong (the caller prefixes the controller name).
template <std::size_t N, std::size_t L>
std::string build_snarc_params(const SnarcSpec& spec, const ReferenceFn<N>& ref, const std::vector<double>& limit,
                               core::ControllerParams<double, N, L>& p) {
  // Per-joint vectors must have N entries.
  const std::pair<const char*, std::size_t> sizes[] = {
      {"error_sat", spec.error_sat.size()}, {"control_sat", spec.control_sat.size()},
      {"Lambda", spec.Lambda.size()},       {"kd", spec.kd.size()},
      {"Gamma_W", spec.Gamma_W.size()}};
  for (const auto& [what, got] : sizes)
    if (got != N) return detail::joint_msg(what, got, N);
  if (spec.weight_set == core::WeightSetKind::Frobenius ? spec.w_bar.empty() : spec.w_bar.size() != N)
    return detail::joint_msg("w_bar", spec.w_bar.size(), N);
  if (spec.K1.size() != N * N) return "K1: expected an N x N matrix";
  if (spec.network.count == 0 || spec.network.count > L) return "network.count: must be 1..capacity";

  for (std::size_t i = 0; i < N; ++i) {
    p.error_sat[i] = {spec.error_sat[i].kind, spec.error_sat[i].M, spec.error_sat[i].L};
    p.control_sat[i] = {spec.control_sat[i].kind, spec.control_sat[i].M, spec.control_sat[i].L};
    p.Lambda[i] = spec.Lambda[i];
    p.kd[i] = spec.kd[i];
    p.Gamma_W[i] = spec.Gamma_W[i];
    p.output_limit[i] = limit[i];
    for (std::size_t j = 0; j < N; ++j) p.K1[i][j] = spec.K1[i * N + j];
  }
  p.gamma_alpha = spec.gamma_alpha;
  p.gamma_d = spec.gamma_d;
  p.nu = spec.nu;
  p.weight_set.kind = spec.weight_set;
  for (std::size_t i = 0; i < N; ++i) p.weight_set.bound[i] = spec.w_bar[std::min(i, spec.w_bar.size() - 1)];
  p.alpha_bar = spec.alpha_bar;
  p.alpha0 = spec.alpha0;
  p.observer_start = spec.observer_start;
  p.allow_uncertified = spec.allow_uncertified;
  p.safety = spec.safety;
  return detail::design_network_cached<N, L>(spec.network, spec.sigma_sup, spec.sigma_sup_value, ref, p);
}


}  // namespace snarc::sim
