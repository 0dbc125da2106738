// Definitions behind support.hpp, in their own translation unit so that the benchmark loops
// call them as opaque functions.
#include "support.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <numbers>

#ifdef SNARC_BENCH_HAS_IO
#include "snarc/io/scenario_io.hpp"
#endif

namespace snarc::bench {

namespace {
// Joint sinusoid of the controller benchmark: q_d_i = a sin(w t + phi_i), exact period kPeriod.
constexpr double kAmp = 0.5;
constexpr double kOmega = 2.0 * std::numbers::pi / kPeriod;
double phase(std::size_t i) { return 0.7 * static_cast<double>(i); }

// The raw network input x_d(t) = [q_d; qd_d; qdd_d] of that sinusoid.
template <class S, std::size_t N>
core::Vec<S, 3 * N> xd_at(double t) {
  core::Vec<S, 3 * N> x{};
  for (std::size_t i = 0; i < N; ++i) {
    const double a = kOmega * t + phase(i);
    x[i] = static_cast<S>(kAmp * std::sin(a));
    x[N + i] = static_cast<S>(kAmp * kOmega * std::cos(a));
    x[2 * N + i] = static_cast<S>(-kAmp * kOmega * kOmega * std::sin(a));
  }
  return x;
}
}  // namespace

template <class S, std::size_t N>
RefTable<S, N> make_ref_table() {
  RefTable<S, N> r;
  for (auto* v : {&r.q, &r.q_d, &r.qd_d, &r.qdd_d}) v->resize(kSamples);
  // The measured q wanders 0.02 rad around q_d at three times the reference frequency.
  for (std::size_t k = 0; k < kSamples; ++k) {
    const double t = static_cast<double>(k) * kTs;
    const auto x = xd_at<S, N>(t);
    for (std::size_t i = 0; i < N; ++i) {
      r.q_d[k][i] = x[i];
      r.qd_d[k][i] = x[N + i];
      r.qdd_d[k][i] = x[2 * N + i];
      r.q[k][i] = static_cast<S>(static_cast<double>(x[i]) + 0.02 * std::sin(3.0 * kOmega * t + 1.0 + phase(i)));
    }
  }
  return r;
}

template <class S, std::size_t N, std::size_t L>
core::ControllerParams<S, N, L> make_params() {
  using P = core::ControllerParams<S, N, L>;
  P p;
  // Gains of the paper-like scenario.
  p.error_sat = P::filled_sat(S(0.1), S(0.05));
  p.control_sat = P::filled_sat(S(6), S(4.8));
  p.K1 = core::diag(core::filled<S, N>(S(5)));
  p.Lambda = core::filled<S, N>(S(20));
  p.kd = core::filled<S, N>(S(30));
  p.Gamma_W = core::filled<S, N>(S(200));
  p.gamma_alpha = S(0.1);
  p.weight_set.kind = core::WeightSetKind::Box;
  p.weight_set.bound = core::filled<S, N>(S(5.2));
  p.alpha_bar = S(1.5);
  p.output_limit = core::filled<S, N>(S(24));
  // The certificate w_bar * count does not fit 24 V for large L; timing is what matters here.
  p.allow_uncertified = true;
  // Network: each input scaled by its amplitude, L centres along one period, width 0.5.
  for (std::size_t i = 0; i < N; ++i) {
    p.network.gain[i] = static_cast<S>(1.0 / kAmp);
    p.network.gain[N + i] = static_cast<S>(1.0 / (kAmp * kOmega));
    p.network.gain[2 * N + i] = static_cast<S>(1.0 / (kAmp * kOmega * kOmega));
  }
  const auto xd = [](S t) { return xd_at<S, N>(static_cast<double>(t)); };
  (void)p.network.place_along(xd, S(0), static_cast<S>(kPeriod), L);
  p.network.set_width(S(0.5));
  return p;
}

template <class S, std::size_t N, std::size_t L>
[[gnu::noinline]] core::Status step_once(core::Controller<S, N, L>& c, S t, S ts, const core::Vec<S, N>& q,
                                         const core::Vec<S, N>& q_d, const core::Vec<S, N>& qd_d,
                                         const core::Vec<S, N>& qdd_d, core::Vec<S, N>& u) {
  return c.step(t, ts, q, q_d, qd_d, qdd_d, u);
}

template <class S, std::size_t N, std::size_t L>
[[gnu::noinline]] core::Status step_once(core::VectorController<S, N, L>& c, S t, S ts, const core::Vec<S, N>& q,
                                         const core::Vec<S, N>& q_d, const core::Vec<S, N>& qd_d,
                                         const core::Vec<S, N>& qdd_d, core::Vec<S, N>& u) {
  return c.step(t, ts, q, q_d, qd_d, qdd_d, u);
}

template <std::size_t N>
[[gnu::noinline]] void advance_once(plant::Plant<N>& p, double t, double h, const plant::Vec<N>& u) {
  p.advance(t, h, u);
}

bool have_mujoco() {
#ifdef SNARC_BENCH_HAS_MUJOCO
  return true;
#else
  return false;
#endif
}

sim::Scenario paper_scenario(bool mujoco, std::string* source) {
  sim::Scenario s;
  bool loaded = false;
#ifdef SNARC_BENCH_HAS_IO
  // Prefer the project's scenario file when there is one.
  const std::string file = SNARC_BENCH_SOURCE_DIR "/scenarios/paper_scara.yaml";
  if (std::filesystem::exists(file)) {
    // A file that does not load (e.g. mid-edit) falls back to the built-in scenario.
    try {
      s = io::load_scenario(file);
      loaded = true;
      if (source) *source = "scenarios/paper_scara.yaml";
    } catch (const std::exception& e) {
      std::fprintf(stderr, "snarc bench: %s does not load (%s); using the built-in scenario\n", file.c_str(), e.what());
      s = sim::Scenario{};
    }
  }
#endif
  if (!loaded) {
    if (source) *source = "built-in";
    // Built in: SCARA, default motors and encoders, infinity path, one snarc controller.
    s.name = "paper_scara_bench";
    s.plant.joints.resize(2);
    s.plant.joints[0].damping = 1.0;
    s.plant.joints[1].damping = 0.5;
    s.q0 = {0.2, -0.2};
    s.q0_relative = true;
    sim::ControllerSpec c;
    c.name = "snarc";
    c.type = sim::ControllerType::Snarc;
    sim::SnarcSpec& n = c.snarc;
    n.error_sat.assign(2, {core::SaturationKind::LinearTanh, 0.1, 0.05});
    n.control_sat.assign(2, {core::SaturationKind::LinearTanh, 6.0, 4.8});
    n.K1 = {5.0, 0.0, 0.0, 5.0};
    n.Lambda = {20.0, 20.0};
    n.kd = {30.0, 30.0};
    n.Gamma_W = {200.0, 200.0};
    n.gamma_alpha = 0.1;
    n.network.count = 32;
    n.network.width = 0.5;
    n.weight_set = core::WeightSetKind::Box;
    n.w_bar = {8.4, 8.4};
    n.alpha_bar = 1.5;
    s.controllers.push_back(c);
  }
  // Timing of the benchmark regardless of the file: 20 s, final window one period.
  s.duration = 20.0;
  s.final_window = 2.0 * std::numbers::pi;
  if (mujoco) {
    // Same arm through MuJoCo: models/scara2.xml has the analytic SCARA's numbers.
    s.plant.kind = sim::PlantKind::Mujoco;
    s.plant.model = SNARC_BENCH_SOURCE_DIR "/models/scara2.xml";
    s.plant.joints[0].mujoco_joint = "joint1";
    s.plant.joints[1].mujoco_joint = "joint2";
    // MuJoCo's RK4 at 0.1 ms (the loader's mujoco default), not the file's dopri5.
    s.plant.integrator = plant::Integrator::Rk4;
    s.plant.h_int = 1e-4;
  }
  return s;
}

// Explicit instantiations declared in support.hpp.
#define SNARC_BENCH_CTRL(S, N, L)                                                              \
  template core::ControllerParams<S, N, L> make_params<S, N, L>();                            \
  template core::Status step_once<S, N, L>(core::Controller<S, N, L>&, S, S,                   \
                                           const core::Vec<S, N>&, const core::Vec<S, N>&,     \
                                           const core::Vec<S, N>&, const core::Vec<S, N>&,     \
                                           core::Vec<S, N>&);                                  \
  template core::Status step_once<S, N, L>(core::VectorController<S, N, L>&, S, S,             \
                                           const core::Vec<S, N>&, const core::Vec<S, N>&,     \
                                           const core::Vec<S, N>&, const core::Vec<S, N>&,     \
                                           core::Vec<S, N>&);
#define SNARC_BENCH_CTRL_ALL_L(S, N) \
  SNARC_BENCH_CTRL(S, N, 16)         \
  SNARC_BENCH_CTRL(S, N, 32)         \
  SNARC_BENCH_CTRL(S, N, 64)         \
  SNARC_BENCH_CTRL(S, N, 128)        \
  SNARC_BENCH_CTRL(S, N, 256)
SNARC_BENCH_CTRL_ALL_L(float, 2)
SNARC_BENCH_CTRL_ALL_L(float, 6)
SNARC_BENCH_CTRL_ALL_L(double, 2)
SNARC_BENCH_CTRL_ALL_L(double, 6)

template RefTable<float, 2> make_ref_table<float, 2>();
template RefTable<float, 6> make_ref_table<float, 6>();
template RefTable<double, 2> make_ref_table<double, 2>();
template RefTable<double, 6> make_ref_table<double, 6>();
template void advance_once<2>(plant::Plant<2>&, double, double, const plant::Vec<2>&);
template void advance_once<6>(plant::Plant<6>&, double, double, const plant::Vec<6>&);

}  // namespace snarc::bench
