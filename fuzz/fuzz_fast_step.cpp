// libFuzzer target for the fast (fixed-point) controller, snarc::core::fast::Controller::step():
// the fuzzer's bytes become a sequence of float samples (time, period, measurement, reference),
// any bit pattern included, for each saturation kind and weight set and with or without a sigma
// cap below the inputs' sup. Aborts if the output is ever non-finite or above the certificate,
// or if alpha_hat or a W_hat entry leaves its set.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "fuzz_input.hpp"
#include "snarc/core/fast/controller.hpp"

namespace {
using Params = snarc::core::ControllerParams<float, 2, 16>;

Params make_params(std::uint8_t variant) {
  Params p;
  const auto kind = static_cast<snarc::core::SaturationKind>(1 + variant % 2);  // bounded kinds
  p.error_sat = Params::filled_sat(0.3f, 0.1f, kind);
  p.control_sat = Params::filled_sat(10.0f, 6.0f, kind);
  p.K1 = snarc::core::diag(snarc::core::Vec<float, 2>{20.0f, 10.0f});
  p.Lambda = {20.0f, 20.0f};
  p.kd = {30.0f, 30.0f};
  p.Gamma_W = {50.0f, 50.0f};
  p.gamma_alpha = 0.5f;
  p.alpha_bar = 2.0f;
  if ((variant / 2) % 2 == 1) p.gamma_d = {150.0f, 30.0f, 5.0f};
  p.weight_set.kind = static_cast<snarc::core::WeightSetKind>((variant / 4) % 3);
  p.weight_set.bound = {1.5f, 1.5f};
  p.network.set_width(0.5f);
  for (std::size_t k = 0; k < 16; ++k)
    for (std::size_t j = 0; j < 6; ++j)
      p.network.centre[k][j] = 0.1f * static_cast<float>(k) - 0.2f * static_cast<float>(j);
  if ((variant / 12) % 2 == 1) {  // caps well below what these centres can give
    p.sigma_sup = 0.3f;
    p.sigma_sup1 = 0.5f;
  }
  p.output_limit = {1e3f, 1e3f};  // so that the safety clamp cannot hide a violation
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const Params p = make_params(data[0]);
  ++data;
  --size;
  static snarc::core::fast::Controller<2, 16> c;
  if (!snarc::core::ok(c.configure(p))) std::abort();  // the fixed configurations are valid
  const auto cert = c.certificate();
  if (!cert.bounded) std::abort();
  const float q0 = snarc::fuzz::take<float>(data, size);
  c.reset({q0, snarc::fuzz::take<float>(data, size)});
  snarc::core::Vec<float, 2> u{};
  snarc::fuzz::Sample<float> s;
  while (snarc::fuzz::next_sample(data, size, s)) {
    (void)c.step(s.t, s.ts, s.q, s.q_d, s.qd_d, s.qdd_d, u);
    for (int i = 0; i < 2; ++i)
      if (!std::isfinite(u[i]) || std::fabs(u[i]) > cert.bound[i]) std::abort();
    if (!(c.alpha_hat() >= 0.0f && c.alpha_hat() <= p.alpha_bar)) std::abort();
    // Every W_hat entry within its row's bound (box: entrywise; balls: a fortiori).
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t k = 0; k < 16; ++k)
        if (!(std::fabs(c.weight(i, k)) <= p.weight_set.bound[i] * (1.0f + 1e-6f))) std::abort();
  }
  return 0;
}
