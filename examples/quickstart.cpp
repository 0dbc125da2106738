// Quick start: the controller core in a 1 kHz loop against a toy 2-joint plant, printing the
// tracking error as the network learns. Shows the whole real-time API: configure, reset, step.
#include <cmath>
#include <cstdio>

#include "snarc/core/snarc.hpp"

int main() {
  using Params = snarc::core::ControllerParams<double, 2, 16>;
  Params p;
  p.error_sat = Params::filled_sat(0.3, 0.1);
  p.control_sat = Params::filled_sat(10, 6);
  p.K1 = snarc::core::diag(snarc::core::Vec<double, 2>{1, 1});
  p.Lambda = {5, 5};
  p.kd = {30, 30};
  p.Gamma_W = {200, 200};
  p.gamma_alpha = 0.5;
  p.alpha_bar = 2;
  p.weight_set.bound = {8, 8};
  // Reference q_d = (0.5 sin t, 0.5 cos t); centres placed along one period of x_d(t).
  auto xd = [](double t) {
    return Params::Network::input({0.5 * std::sin(t), 0.5 * std::cos(t)}, {0.5 * std::cos(t), -0.5 * std::sin(t)},
                                  {-0.5 * std::sin(t), -0.5 * std::cos(t)});
  };
  if (!snarc::core::ok(p.network.place_along(xd, 0.0, 2 * M_PI, 16))) return 1;
  p.network.set_width(0.5);
  p.sigma_sup = snarc::core::sigma_norm_sup(p.network, xd, 0.0, 2 * M_PI, 1e-3);

  snarc::core::Controller<double, 2, 16> c;
  std::size_t joint = 0;
  if (const auto s = c.configure(p, &joint); !snarc::core::ok(s)) {
    std::fprintf(stderr, "invalid parameters (joint %zu): %s\n", joint, snarc::core::to_string(s));
    return 1;
  }
  const auto cert = c.certificate();
  std::printf("certified |u| bound: %.2f V, %.2f V (limit 24 V)\n", cert.bound[0], cert.bound[1]);

  // Toy plant per joint: 0.6 q'' + 1.5 q' + 0.8 tanh(q'/0.01) + 3 sin q = 2 u.
  snarc::core::Vec<double, 2> q{0.3, 0.2}, v{0, 0}, u{};
  c.reset(q);
  const double ts = 1e-3;
  double emax[2] = {0, 0};
  for (long k = 0; k <= 60000; ++k) {
    const double t = static_cast<double>(k) * ts;
    const auto x = xd(t);
    if (c.step(t, ts, q, {x[0], x[1]}, {x[2], x[3]}, {x[4], x[5]}, u) != snarc::core::Status::Ok) return 2;
    for (int i = 0; i < 2; ++i) emax[i] = std::fmax(emax[i], std::fabs(c.terms().e[i]));
    if (k % 6283 == 0 && k > 0) {
      std::printf("t = %5.1f s   max|e| over the last period: %.4f %.4f rad   ||W1|| = %.3f  alpha = %.3f\n", t,
                  emax[0], emax[1], c.terms().w_row_norm[0], c.terms().alpha_hat);
      emax[0] = emax[1] = 0;
    }
    for (int sub = 0; sub < 20; ++sub)
      for (int i = 0; i < 2; ++i) {
        const double a = (2.0 * u[i] - 1.5 * v[i] - 0.8 * std::tanh(v[i] / 0.01) - 3.0 * std::sin(q[i])) / 0.6;
        q[i] += ts / 20 * v[i];
        v[i] += ts / 20 * a;
      }
  }
  std::printf("output clamps: %llu (0 expected: the configuration is certified)\n",
              static_cast<unsigned long long>(c.state().clamp_count));
  return 0;
}
