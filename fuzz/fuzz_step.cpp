// libFuzzer target for Controller::step(): the fuzzer's bytes become a sequence of samples
// (time, period, measurement, reference), any bit pattern included. Aborts if the output is
// ever non-finite or above its bound, or if an estimate leaves its set.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "fuzz_input.hpp"
#include "snarc/core/snarc.hpp"

namespace {
using Params = snarc::core::ControllerParams<double, 2, 8>;

Params make_params(std::uint8_t variant) {
  Params p;
  const auto kind = static_cast<snarc::core::SaturationKind>(variant % 3);
  p.error_sat = Params::filled_sat(0.3, 0.1, kind);
  p.control_sat = Params::filled_sat(10, 6, kind);
  p.K1 = snarc::core::diag(snarc::core::Vec<double, 2>{20, 10});
  p.Lambda = {20, 20};
  p.kd = {30, 30};
  p.Gamma_W = {50, 50};
  p.gamma_alpha = 0.5;
  p.alpha_bar = 2;
  p.weight_set.kind = static_cast<snarc::core::WeightSetKind>((variant / 3) % 3);
  p.weight_set.bound = {1.5, 1.5};
  p.network.set_width(0.5);
  for (std::size_t k = 0; k < 8; ++k)
    for (std::size_t j = 0; j < 6; ++j) p.network.centre[k][j] = 0.1 * static_cast<double>(k) - 0.2 * static_cast<double>(j);
  p.allow_uncertified = kind == snarc::core::SaturationKind::Identity;
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const Params p = make_params(data[0]);
  ++data;
  --size;
  snarc::core::Controller<double, 2, 8> c;
  if (!snarc::core::ok(c.configure(p))) std::abort();  // the fixed configurations are valid
  const auto cert = c.certificate();
  const double q0 = snarc::fuzz::take<double>(data, size);
  c.reset({q0, snarc::fuzz::take<double>(data, size)});
  snarc::core::Vec<double, 2> u{};
  snarc::fuzz::Sample<double> s;
  while (snarc::fuzz::next_sample(data, size, s)) {
    (void)c.step(s.t, s.ts, s.q, s.q_d, s.qd_d, s.qdd_d, u);
    for (int i = 0; i < 2; ++i) {
      const double bound = cert.bounded ? cert.bound[i] : p.output_limit[i];
      if (!std::isfinite(u[i]) || std::fabs(u[i]) > bound) std::abort();
    }
    const auto& st = c.state();
    if (!p.weight_set.contains(st.W, p.network.count) || !(st.alpha >= 0 && st.alpha <= p.alpha_bar)) std::abort();
  }
  return 0;
}
