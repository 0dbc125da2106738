// Shared helpers of the fast-variant tests: float parameters converted to double, and a
// network of L centres along a periodic reference (as the firmware places them).
#pragma once

#include <cmath>
#include <cstddef>

#include "snarc/core/controller.hpp"

namespace snarc::test::fast {

namespace core = snarc::core;

/// The same parameters at Scalar = double (every field converted exactly).
template <std::size_t N, std::size_t L>
core::ControllerParams<double, N, L> to_double(const core::ControllerParams<float, N, L>& f) {
  core::ControllerParams<double, N, L> d;
  auto sat = [](const core::Saturation<float>& s) {
    return core::Saturation<double>{s.kind, static_cast<double>(s.M), static_cast<double>(s.L)};
  };
  for (std::size_t i = 0; i < N; ++i) {
    d.error_sat[i] = sat(f.error_sat[i]);
    d.control_sat[i] = sat(f.control_sat[i]);
    for (std::size_t j = 0; j < N; ++j) d.K1[i][j] = f.K1[i][j];
    d.Lambda[i] = f.Lambda[i];
    d.kd[i] = f.kd[i];
    d.Gamma_W[i] = f.Gamma_W[i];
    d.weight_set.bound[i] = f.weight_set.bound[i];
    d.output_limit[i] = f.output_limit[i];
  }
  d.gamma_alpha = f.gamma_alpha;
  d.gamma_d = {f.gamma_d.gamma0, f.gamma_d.gamma_inf, f.gamma_d.tau};
  d.nu = f.nu;
  d.network.count = f.network.count;
  for (std::size_t j = 0; j < 3 * N; ++j) {
    d.network.offset[j] = f.network.offset[j];
    d.network.gain[j] = f.network.gain[j];
  }
  for (std::size_t k = 0; k < L; ++k) {
    d.network.width[k] = f.network.width[k];
    for (std::size_t j = 0; j < 3 * N; ++j) d.network.centre[k][j] = f.network.centre[k][j];
  }
  d.weight_set.kind = f.weight_set.kind;
  d.alpha_bar = f.alpha_bar;
  d.alpha0 = f.alpha0;
  d.sigma_sup = f.sigma_sup;
  d.sigma_sup1 = f.sigma_sup1;
  d.allow_uncertified = f.allow_uncertified;
  d.safety = {f.safety.input_limit, f.safety.jump_limit, f.safety.max_sample_period, f.safety.hold_limit};
  return d;
}

/// Reference of the tests: q_d = (0.6 sin t + 0.2 sin 2t, 0.4 cos t + 0.3), period 2 pi.
struct Ref {
  core::Vec<double, 2> q, qd, qdd;
};
inline Ref ref(double t) {
  return {{0.6 * std::sin(t) + 0.2 * std::sin(2 * t), 0.4 * std::cos(t) + 0.3},
          {0.6 * std::cos(t) + 0.4 * std::cos(2 * t), -0.4 * std::sin(t)},
          {-0.6 * std::sin(t) - 0.8 * std::sin(2 * t), -0.4 * std::cos(t)}};
}

/// Float parameters with L centres along ref() (firmware-like: gains 1, 0.5, 0.25, widths
/// twice the spacing), paper's Lambda and k_d, certified within the output limit.
template <std::size_t L>
core::ControllerParams<float, 2, L> trajectory_params() {
  using P = core::ControllerParams<float, 2, L>;
  P p;
  p.Lambda = {46.0f, 42.0f};
  p.kd = {18.0f, 18.0f};
  p.K1 = core::diag(core::Vec<float, 2>{4.0f, 4.0f});
  p.Gamma_W = {20.0f, 20.0f};
  p.alpha_bar = 2.0f;
  p.gamma_alpha = 0.5f;
  p.network.gain = {1.0f, 1.0f, 0.5f, 0.5f, 0.25f, 0.25f};
  p.weight_set.bound = {1.5f, 1.5f};
  auto xd = [](float t) {
    const Ref r = ref(static_cast<double>(t));
    core::Vec<float, 2> a{}, b{}, c{};
    for (std::size_t i = 0; i < 2; ++i) {
      a[i] = static_cast<float>(r.q[i]);
      b[i] = static_cast<float>(r.qd[i]);
      c[i] = static_cast<float>(r.qdd[i]);
    }
    return core::RbfNetwork<float, 2, L>::input(a, b, c);
  };
  (void)p.network.place_along(xd, 0.0f, 6.2831853f, L);
  float total = 0.0f;
  for (std::size_t k = 0; k < L; ++k) {
    float d2 = 0.0f;
    for (std::size_t j = 0; j < 6; ++j) {
      const float d = p.network.centre[k][j] - p.network.centre[(k + 1) % L][j];
      d2 += d * d;
    }
    total += std::sqrt(d2);
  }
  p.network.set_width(2.0f * total / static_cast<float>(L));
  // Certificate: 12 + 1.5 sqrt(L) + 2 <= limit.
  p.output_limit = {14.0f + 1.5f * std::sqrt(static_cast<float>(L)) + 0.5f, 14.0f + 1.5f * std::sqrt(static_cast<float>(L)) + 0.5f};
  return p;
}

}  // namespace snarc::test::fast
