// snarc_bench: controller step (float/double, N = 2/6, l = 16..256), one plant step
// (analytic RK4, MuJoCo 2- and 6-DOF in both stepping modes), and the whole 20 s closed loop.
// scripts/bench.sh runs it and turns the medians into the table of docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "snarc/plant/analytic_plant2.hpp"
#include "snarc/sim/network_cache.hpp"
#include "snarc/sim/simulator.hpp"
#include "support.hpp"
#ifdef SNARC_BENCH_HAS_MUJOCO
#include "snarc/mujoco/mujoco_plant.hpp"
#endif

namespace {

using namespace snarc;

// Controller: one step per iteration at t = k Ts over the precomputed periodic reference.
// Ctl: core::Controller (reference scalar step) or core::VectorController (vectorised step).
template <class S, std::size_t N, std::size_t L, class Ctl = core::Controller<S, N, L>>
void bm_controller(benchmark::State& state) {
  const auto ref = bench::make_ref_table<S, N>();
  Ctl ctl;
  if (!core::ok(ctl.configure(bench::make_params<S, N, L>()))) {
    state.SkipWithError("controller params rejected");
    return;
  }
  ctl.reset(ref.q[0]);
  core::Vec<S, N> u{};
  const S ts = static_cast<S>(bench::kTs);
  std::uint64_t k = 0, bad = 0;
  for (auto _ : state) {
    const std::size_t j = static_cast<std::size_t>(k) & (bench::kSamples - 1);
    const S t = static_cast<S>(static_cast<double>(k) * bench::kTs);
    const core::Status s = bench::step_once<S, N, L>(ctl, t, ts, ref.q[j], ref.q_d[j], ref.qd_d[j], ref.qdd_d[j], u);
    bad += core::ok(s) ? 0 : 1;
    benchmark::DoNotOptimize(u);
    benchmark::ClobberMemory();
    ++k;
  }
  if (bad > 0) state.SkipWithError("controller rejected samples");
  state.counters["alpha_hat"] = static_cast<double>(ctl.state().alpha);
}

// Holds a plant near q_ref with a voltage PD whose target toggles every 4096 steps, so the
// state stays bounded (no joint limits reached) and keeps moving.
template <std::size_t N>
void run_plant(benchmark::State& state, plant::Plant<N>& p, const plant::Vec<N>& q_ref) {
  constexpr double h = 1e-4, kp = 40.0, kd = 4.0;
  p.reset(q_ref, plant::Vec<N>{});
  plant::Vec<N> u{};
  std::uint64_t k = 0;
  for (auto _ : state) {
    const double off = (k >> 12) & 1u ? 0.2 : -0.2;
    for (std::size_t i = 0; i < N; ++i)
      u[i] = std::fmax(-24.0, std::fmin(24.0, kp * (q_ref[i] + off - p.q()[i]) - kd * p.qd()[i]));
    bench::advance_once<N>(p, static_cast<double>(k) * h, h, u);
    benchmark::DoNotOptimize(p.q().data());
    benchmark::ClobberMemory();
    ++k;
  }
  if (!std::isfinite(p.q()[0])) state.SkipWithError("plant state not finite");
}

// Analytic 2-link SCARA: one RK4 step of h_int = 1e-4 s.
void bm_plant_analytic2(benchmark::State& state) {
  plant::AnalyticPlant2Params pp;
  pp.h_int = 1e-4;
  plant::AnalyticPlant2 p(pp);
  run_plant<2>(state, p, {0.3, 1.2});
  if (p.last_status() != plant::PlantStatus::Ok) state.SkipWithError("analytic plant step failed");
}

#ifdef SNARC_BENCH_HAS_MUJOCO
// MuJoCo plant over `model` with the given joints and stepping; one 1e-4 s timestep.
template <std::size_t N>
void bm_plant_mujoco(benchmark::State& state, const char* model, mujoco::Stepping stepping, plant::Vec<N> q_ref,
                     std::array<double, N> damping) {
  mujoco::MujocoPlantParams mp;
  mp.model_path = std::string(SNARC_MODELS_DIR) + "/" + model;
  mp.stepping = stepping;
  mp.timestep = 1e-4;
  mp.integrator = mujoco::Integrator::Rk4;
  for (std::size_t i = 0; i < N; ++i) {
    mujoco::JointDrive d;
    d.joint = "joint" + std::to_string(i + 1);
    d.damping = damping[i];
    mp.joints.push_back(d);
  }
  mujoco::MujocoPlant<N> p(mp);
  run_plant<N>(state, p, q_ref);
  if (p.last_status() != plant::PlantStatus::Ok) state.SkipWithError("mujoco plant step failed");
}
#endif

// Closed loop: one whole simulate() call (construction included) per iteration. `h_int` > 0
// replaces the scenario's integration (dopri5) by fixed-step RK4 at that step; `duration` > 0 shortens the run (2 samples: construction only).
// `warm`: the construction cache (sim/network_cache.hpp) keeps the network design between
// iterations, as between the check and the run, or between Monte Carlo draws; otherwise it is
// cleared before each iteration (a cold design every run). `vector`: the vectorised step.
void bm_closed_loop(benchmark::State& state, bool mujoco, double h_int, double duration, bool warm,
                    bool vector) {
  std::string source;
  sim::Scenario sc = bench::paper_scenario(mujoco, &source);
  if (h_int > 0) {
    sc.plant.integrator = plant::Integrator::Rk4;
    sc.plant.h_int = h_int;
  }
  if (duration > 0) {
    sc.duration = duration;
    sc.final_window = duration / 2;
  }
  if (const std::string err = sim::check_scenario(sc); !err.empty()) {
    state.SkipWithError(err.c_str());
    return;
  }
  sim::RunOptions opt;
  opt.record_series = false;
  opt.vector_step = vector;
  double rms_mm = 0;
  bool completed = true;
  for (auto _ : state) {
    if (!warm) sim::clear_network_cache();
    const sim::RunResult r = sim::simulate(sc, 0, opt);
    benchmark::DoNotOptimize(r.task_rms_mm);
    rms_mm = r.task_rms_mm;
    completed = completed && r.completed;
  }
  if (!completed) state.SkipWithError("closed loop diverged");
  state.SetLabel(source);
  state.counters["task_rms_mm"] = rms_mm;
  state.counters["sim_s"] = sc.duration;
  state.counters["x_realtime"] = benchmark::Counter(sc.duration, benchmark::Counter::kIsIterationInvariantRate);
}

// Registers the controller benchmarks for one scalar type and joint count, all l.
template <class S, std::size_t N>
void register_controller(const char* type) {
  const std::string base = std::string("controller_step/") + type + "/N" + std::to_string(N) + "/L";
  benchmark::RegisterBenchmark((base + "16").c_str(), bm_controller<S, N, 16>);
  benchmark::RegisterBenchmark((base + "32").c_str(), bm_controller<S, N, 32>);
  benchmark::RegisterBenchmark((base + "64").c_str(), bm_controller<S, N, 64>);
  benchmark::RegisterBenchmark((base + "128").c_str(), bm_controller<S, N, 128>);
  benchmark::RegisterBenchmark((base + "256").c_str(), bm_controller<S, N, 256>);
  // The vectorised step (core/vector_step.hpp) at l = 32 and 64.
  const std::string vec = std::string("controller_step_vec/") + type + "/N" + std::to_string(N) + "/L";
  benchmark::RegisterBenchmark((vec + "32").c_str(), bm_controller<S, N, 32, core::VectorController<S, N, 32>>);
  benchmark::RegisterBenchmark((vec + "64").c_str(), bm_controller<S, N, 64, core::VectorController<S, N, 64>>);
}

// CPU model name from /proc/cpuinfo, for the report's context.
std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto c = line.find(':');
      return c == std::string::npos ? line : line.substr(c + 2);
    }
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  // Controllers.
  register_controller<float, 2>("float");
  register_controller<double, 2>("double");
  register_controller<float, 6>("float");
  register_controller<double, 6>("double");
  // Plants: one integration step of 1e-4 s each.
  benchmark::RegisterBenchmark("plant_step/analytic2_rk4", bm_plant_analytic2);
#ifdef SNARC_BENCH_HAS_MUJOCO
  using mujoco::Stepping;
  benchmark::RegisterBenchmark("plant_step/mujoco2_rk4stages", bm_plant_mujoco<2>, "scara2.xml",
                               Stepping::Rk4Stages, plant::Vec<2>{0.3, 1.2}, std::array<double, 2>{1.0, 0.5});
  benchmark::RegisterBenchmark("plant_step/mujoco2_mjstep_rk4", bm_plant_mujoco<2>, "scara2.xml",
                               Stepping::MjStep, plant::Vec<2>{0.3, 1.2}, std::array<double, 2>{1.0, 0.5});
  const plant::Vec<6> q6{0.0, 0.6, -0.6, 0.2, 0.4, 0.1};
  const double keep = std::nan("");
  const std::array<double, 6> d6{keep, keep, keep, keep, keep, keep};
  benchmark::RegisterBenchmark("plant_step/mujoco6_rk4stages", bm_plant_mujoco<6>, "arm6.xml", Stepping::Rk4Stages,
                               q6, d6);
  benchmark::RegisterBenchmark("plant_step/mujoco6_mjstep_rk4", bm_plant_mujoco<6>, "arm6.xml", Stepping::MjStep, q6,
                               d6);
#endif
  // Closed loop, 20 s of simulated time per iteration.
  benchmark::RegisterBenchmark("closed_loop_20s/analytic", bm_closed_loop, false, 0.0, 0.0, false, false)
      ->Unit(benchmark::kMillisecond);
#ifdef SNARC_BENCH_HAS_MUJOCO
  benchmark::RegisterBenchmark("closed_loop_20s/mujoco", bm_closed_loop, true, 0.0, 0.0, false, false)->Unit(benchmark::kMillisecond);
#endif
  // For the analysis: RK4 at 1e-4 s (the scenario files' integration before dopri5) and at one
  // step per 1 ms sample, and construction alone.
  benchmark::RegisterBenchmark("closed_loop_20s/analytic_rk4_h1e-4", bm_closed_loop, false, 1e-4, 0.0, false, false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop_20s/analytic_rk4_h1e-3", bm_closed_loop, false, 1e-3, 0.0, false, false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop_setup/analytic", bm_closed_loop, false, 0.0, 2e-3, false, false)
      ->Unit(benchmark::kMillisecond);
  // Issue 17: the construction cache warm (every run after the first of a process), the
  // vectorised step, and both with one RK4 step per sample.
  benchmark::RegisterBenchmark("closed_loop_20s/analytic_warm", bm_closed_loop, false, 0.0, 0.0, true, false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop_20s/analytic_warm_vector", bm_closed_loop, false, 0.0, 0.0, true, true)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop_20s/analytic_rk4_h1e-4_warm_vector", bm_closed_loop, false, 1e-4, 0.0, true,
                               true)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop_20s/analytic_rk4_h1e-3_warm_vector", bm_closed_loop, false, 1e-3, 0.0, true,
                               true)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop_setup/analytic_warm", bm_closed_loop, false, 0.0, 2e-3, true, false)
      ->Unit(benchmark::kMillisecond);

  // Machine and build context, written into the JSON as well.
  benchmark::AddCustomContext("cpu_model", cpu_model());
  benchmark::AddCustomContext("hardware_threads", std::to_string(std::thread::hardware_concurrency()));
  benchmark::AddCustomContext("mujoco", bench::have_mujoco() ? "yes" : "no");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
