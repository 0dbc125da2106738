// Processor-in-the-loop tests: the firmware images under qemu-system-arm (instruction-counter
// calibration, soft-float costs, controller step per ell, the 10 s closed loop), and the same
// control loop compiled for the host, whose indices the QEMU run must reproduce.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "control_loop.hpp"
#include "fw_params_gen.hpp"
#include "host_board.hpp"
#include "qemu_run.hpp"
#include "sim_world.hpp"
#include "snarc/io/scenario_io.hpp"
#include "snarc/sim/reference.hpp"
#include "snarc/sim/simulator.hpp"
#include "snarc/sim/snarc_builder.hpp"

namespace snarc::fw {
namespace {

using test::numbers;

// Skips the calling test when the cross toolchain or the emulator is missing.
#define SNARC_SKIP_WITHOUT_TOOLS()                                                        \
  do {                                                                                    \
    const std::string why = SNARC_FW_SKIP_REASON;                                         \
    if (!why.empty()) GTEST_SKIP() << "firmware PIL test skipped: " << why;              \
  } while (0)

std::string image(const char* name) { return std::string(SNARC_FW_IMAGE_DIR) + "/" + name; }

// First number of a parsed line; NaN when the key is missing.
double first(const std::map<std::string, std::string>& kv, const std::string& key, std::size_t index = 0) {
  const auto it = kv.find(key);
  if (it == kv.end()) return std::nan("");
  const auto v = numbers(it->second);
  return index < v.size() ? v[index] : std::nan("");
}

// The host runs of the loop images' configuration (ell = 32, 10 s, T_L = 2 s): exact and fast.
ControlLoop<32, ExactController<32>> g_host_loop{Figure8{}, 10.0, 2.0};
ControlLoop<32, FastController<32>> g_host_fast_loop{Figure8{}, 10.0, 2.0};
void host_sample() { g_host_loop.on_sample(); }
void host_fast_sample() { g_host_fast_loop.on_sample(); }

// Runs `loop` on the host world once (the world is reset by set_initial_state).
template <class Loop>
bool run_on_host(Loop& loop, board::SampleHandler handler) {
  if (!core::ok(loop.init())) return false;
  sim::set_initial_state(loop.initial_position(), {scenario::kInitialQd[0], scenario::kInitialQd[1]}, loop.home());
  board::start(hw::kSampleHz, handler);
  return host_board::run(20000) == 10000 && sim::plant_errors() == 0;
}

const ControlLoop<32, ExactController<32>>& host_loop() {
  static const bool done = run_on_host(g_host_loop, host_sample);
  EXPECT_TRUE(done);
  return g_host_loop;
}

const ControlLoop<32, FastController<32>>& host_fast_loop() {
  static const bool done = run_on_host(g_host_fast_loop, host_fast_sample);
  EXPECT_TRUE(done);
  return g_host_fast_loop;
}

// ---- The firmware against the host simulator (issue 4) ---------------------------------------

// The shipped scenario as the simulator runs it for the comparison: 10 s, T_L = 2 s.
snarc::sim::Scenario paper_scenario() {
  return snarc::io::load_scenario(SNARC_SCENARIO_YAML, {"timing.duration=10", "timing.final_window=2"});
}

std::size_t controller_index(const snarc::sim::Scenario& s, const std::string& name) {
  for (std::size_t i = 0; i < s.controllers.size(); ++i)
    if (s.controllers[i].name == name) return i;
  return s.controllers.size();
}

// The host simulation (double, plant step of the scenario, 0.1 ms) of controller eq29.
const snarc::sim::RunResult& host_sim() {
  static const snarc::sim::RunResult r = [] {
    const auto s = paper_scenario();
    snarc::sim::RunOptions opt;
    opt.record_series = false;
    return snarc::sim::simulate(s, controller_index(s, scenario::kController), opt);
  }();
  return r;
}

// Tolerance of the firmware's indices against the host simulation (docs/embedded.md,
// "Firmware against the simulator"): relative on rms(e), rms(u) and e_M, plus an absolute
// floor of a few encoder counts (2 pi / 200000 = 31.4 urad per count) on the error indices.
constexpr double kSimRelTol = 0.02;
constexpr double kSimAbsTolRad = 1e-4;

struct IndexSet {
  double v[2][4];  // [joint][rms_e, rms_u, e_M, e_f]
};

IndexSet of(const Indices<kN>& ix) {
  IndexSet o{};
  for (std::size_t j = 0; j < 2; ++j) {
    o.v[j][0] = ix.rms_e(j);
    o.v[j][1] = ix.rms_u(j);
    o.v[j][2] = ix.e_max(j);
    o.v[j][3] = ix.e_final(j);
  }
  return o;
}

IndexSet of(const snarc::sim::RunResult& r) {
  IndexSet o{};
  for (std::size_t j = 0; j < 2; ++j) {
    o.v[j][0] = r.joints[j].rms_e;
    o.v[j][1] = r.joints[j].rms_u;
    o.v[j][2] = r.joints[j].e_M;
    o.v[j][3] = r.joints[j].e_f;
  }
  return o;
}

IndexSet of_qemu(const std::map<std::string, std::string>& kv) {
  IndexSet o{};
  const char* keys[4] = {"loop.rms_e_rad", "loop.rms_u_V", "loop.e_M_rad", "loop.e_f_rad"};
  for (std::size_t j = 0; j < 2; ++j)
    for (int k = 0; k < 4; ++k) o.v[j][k] = first(kv, keys[k], j);
  return o;
}

// Prints the two sets and their differences, and checks the tolerance.
void expect_near_sim(const IndexSet& fw, const IndexSet& sim, const std::string& what) {
  const char* names[4] = {"rms_e", "rms_u", "e_M", "e_f"};
  for (std::size_t j = 0; j < 2; ++j)
    for (int k = 0; k < 4; ++k) {
      const double a = fw.v[j][k], b = sim.v[j][k];
      const bool err = k != 1;
      const double tol = k == 3 ? kSimAbsTolRad + kSimRelTol * std::fabs(b)
                                : kSimRelTol * std::fabs(b) + (err ? kSimAbsTolRad : 0.0);
      std::printf("%s joint %zu %-5s fw %.9f sim %.9f diff %+.3e (%+.3f %%)\n", what.c_str(), j + 1, names[k], a, b,
                  a - b, b != 0 ? 100.0 * (a - b) / b : 0.0);
      EXPECT_NEAR(a, b, tol) << what << " " << names[k] << " joint " << j + 1;
    }
}

// Instruction goals of issue 4 for the fast step (N = 2): 10 % and 20 % of the 84,000-cycle
// budget of a 1 kHz loop, asserted on the worst step of every measurement: the bench's 256
// steps, its whole-path sweeps with large errors (all neurons evaluated, every saturation in its
// tanh branch) without and with the sigma cap acting, and the 10 s closed loop
// (docs/embedded.md). Instruction counts are deterministic for a given image.
constexpr double kFastGoalL32 = 8400, kFastGoalL64 = 16800;

// Relative tolerance of the fast loop's indices against the exact loop's (docs/embedded.md):
// the fast step differs from the exact float step by ~1e-5 V, the indices by < 1e-5 relative.
constexpr double kFastVsExactIndexTolerance = 1e-3;

// The fast loop on the host: the same indices as the exact loop, to kFastVsExactIndexTolerance.
TEST(FirmwareHostLoop, FastLoopMatchesExactLoop) {
  const auto& ex = host_loop().indices();
  const auto& fa = host_fast_loop().indices();
  EXPECT_EQ(host_fast_loop().rejected(), 0u);
  EXPECT_EQ(host_fast_loop().controller().gain_clip_count(), 0u);
  for (std::size_t j = 0; j < 2; ++j) {
    const double e[4] = {ex.rms_e(j), ex.rms_u(j), ex.e_max(j), ex.e_final(j)};
    const double f[4] = {fa.rms_e(j), fa.rms_u(j), fa.e_max(j), fa.e_final(j)};
    // rms values relative; the maxima (e_M, e_f) also within 2 encoder counts (63 urad).
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(f[k], e[k], kFastVsExactIndexTolerance * std::fabs(e[k]) + (k >= 2 ? 6.3e-5 : 0.0)) << k << " joint " << j;
  }
}

// The loop tracks on the host: finite indices, no rejected sample, no plant failure.
TEST(FirmwareHostLoop, RunsTenSecondsCleanly) {
  const auto& loop = host_loop();
  EXPECT_EQ(loop.indices().samples(), 10000u);
  EXPECT_EQ(loop.rejected(), 0u);
  EXPECT_EQ(sim::plant_errors(), 0u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(std::isfinite(loop.indices().rms_e(i)));
    EXPECT_LT(loop.indices().e_max(i), 1.0);  // rad: no runaway
    EXPECT_LE(loop.indices().rms_u(i), hw::kSupplyVolts);
  }
}

// Start from the measured position (the Due images' 2 s blend): the arm starts 0.2 rad off
// q_d(0) as in the scenario, but the reference starts where the encoders say the arm is: the
// first sample's error is below one encoder count (the plain start: 0.2 rad), the largest
// error of the run stays under half the plain start's (measured 0.051 and 0.021 rad: the
// adaptive transient from W_hat = 0), and after the blend the loop tracks the real path as well
// as the plain start does (e_f).
ControlLoop<32, FastController<32>> g_host_blend_loop{Figure8{}, 10.0, 2.0};
ControlLoop<32, FastController<32>> g_host_blend_first{Figure8{}, 0.001, 0.001};
void host_blend_sample() { g_host_blend_loop.on_sample(); }
void host_blend_first_sample() { g_host_blend_first.on_sample(); }

TEST(FirmwareHostLoop, StartBlendFirstSampleIsAtTheMeasuredPosition) {
  g_host_blend_first.set_start_blend(2.0);
  ASSERT_TRUE(core::ok(g_host_blend_first.init()));
  sim::set_initial_state(g_host_blend_first.initial_position(), {scenario::kInitialQd[0], scenario::kInitialQd[1]},
                         g_host_blend_first.home());
  board::start(hw::kSampleHz, host_blend_first_sample);
  ASSERT_EQ(host_board::run(10), 1u);
  const double count = 2.0 * 3.14159265358979323846 / hw::kCountsPerRev;
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LE(g_host_blend_first.indices().e_max(i), count) << "joint " << i;
}

TEST(FirmwareHostLoop, StartBlendBeginsAtTheMeasuredPosition) {
  const auto& plain = host_fast_loop().indices();
  const double plain_e_max[2] = {plain.e_max(0), plain.e_max(1)};
  const double plain_e_f[2] = {plain.e_final(0), plain.e_final(1)};
  g_host_blend_loop.set_start_blend(2.0);
  ASSERT_TRUE(run_on_host(g_host_blend_loop, host_blend_sample));
  const auto& ix = g_host_blend_loop.indices();
  EXPECT_EQ(g_host_blend_loop.rejected(), 0u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(plain_e_max[i], 0.2, 1e-6) << "joint " << i;  // the plain start: the initial offset
    EXPECT_LT(ix.e_max(i), 0.5 * plain_e_max[i]) << "joint " << i;
    EXPECT_LT(ix.e_final(i), 1.5 * plain_e_f[i] + 1e-4) << "joint " << i;
  }
}

// The counter is exact on known blocks; the soft-float costs and step counts are plausible.
TEST(FirmwareQemu, BenchCalibratesAndMeasures) {
  SNARC_SKIP_WITHOUT_TOOLS();
  const auto r = test::run_qemu(SNARC_QEMU_ARM, image("snarc_fw_bench.elf"), "shift=10");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto kv = test::parse_lines(r.output);
  // Known counts: exact (the counter has 25.6 ticks per instruction).
  EXPECT_DOUBLE_EQ(first(kv, "calib.ticks_per_instruction"), 25.6) << r.output;
  for (const char* key : {"calib.nop1000", "calib.loop500", "calib.loop50000"})
    EXPECT_EQ(first(kv, key, 2), 0.0) << key << "\n" << r.output;
  // Soft-float library costs (newlib, Cortex-M3), mean instructions per call.
  EXPECT_NEAR(first(kv, "libm.expf"), 1150, 250) << r.output;
  EXPECT_NEAR(first(kv, "libm.tanhf"), 1940, 400) << r.output;
  EXPECT_NEAR(first(kv, "libm.exp"), 1950, 400) << r.output;
  EXPECT_NEAR(first(kv, "libm.fmul_fadd"), 90, 30) << r.output;
  // The step grows with ell, the RBF layer roughly linearly.
  const double s16 = first(kv, "step.l16"), s32 = first(kv, "step.l32"), s64 = first(kv, "step.l64");
  EXPECT_GT(s16, 1000.0);
  EXPECT_GT(s32, s16);
  EXPECT_GT(s64, s32);
  EXPECT_NEAR(first(kv, "rbf.l64") / first(kv, "rbf.l32"), 2.0, 0.2);
  // The fast variant meets issue 4's goals (mean and max over 256 steps along the reference).
  for (const char* key : {"fast.step.l16", "fast.step.l32", "fast.step.l64"}) EXPECT_GT(first(kv, key), 1000.0) << key;
  EXPECT_LE(first(kv, "fast.step.l32", 1), kFastGoalL32) << r.output;
  EXPECT_LE(first(kv, "fast.step.l64", 1), kFastGoalL64) << r.output;
  EXPECT_LT(first(kv, "fast.step.l32"), first(kv, "step.l32") / 10.0);
  // Whole path ("mean m max x active max a of L caps c steps n"): every neuron evaluated at
  // some sample; the cap sweep caps every step, the other never.
  for (const char* key : {"fast.path.l32", "fast.path.l64", "fast.cap.l32", "fast.cap.l64"}) {
    const bool l32 = std::string(key).find("l32") != std::string::npos;
    EXPECT_LE(first(kv, key, 1), l32 ? kFastGoalL32 : kFastGoalL64) << key << "\n" << r.output;
    EXPECT_EQ(first(kv, key, 2), l32 ? 32.0 : 64.0) << key;
    const bool cap = std::string(key).find("cap") != std::string::npos;
    EXPECT_EQ(first(kv, key, 4), cap ? first(kv, key, 5) : 0.0) << key;
  }
  // The tabulated reference: under a fifth of the double IK's cost (measured a tenth), within
  // the bounds of FirmwareReferenceTable (1e-6 rad, 1e-6 rad/s, 4e-6 rad/s^2; printed in 1e-9).
  EXPECT_LT(first(kv, "ref.table", 1), first(kv, "ref.double") / 5.0) << r.output;
  EXPECT_LE(first(kv, "ref.table_error_e9", 0), 1000.0) << r.output;
  EXPECT_LE(first(kv, "ref.table_error_e9", 1), 1000.0) << r.output;
  EXPECT_LE(first(kv, "ref.table_error_e9", 2), 4000.0) << r.output;
}

// The closed loop on the emulated M3 (float, soft-float libm) reproduces the host run.
TEST(FirmwareQemu, LoopMatchesHostRun) {
  SNARC_SKIP_WITHOUT_TOOLS();
  const auto r = test::run_qemu(SNARC_QEMU_ARM, image("snarc_fw_loop.elf"), "shift=10,sleep=off");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto kv = test::parse_lines(r.output);
  EXPECT_EQ(first(kv, "loop.samples"), 10000.0);
  EXPECT_EQ(first(kv, "loop.rejected"), 0.0);
  EXPECT_EQ(first(kv, "loop.overruns"), 0.0);
  EXPECT_GT(first(kv, "loop.step_instructions"), 1000.0);
  // Indices per joint against the host run: equal to 0.1 % (only libm differs, in the last bits).
  const auto& ix = host_loop().indices();
  for (std::size_t j = 0; j < 2; ++j) {
    const double host[4] = {ix.rms_e(j), ix.rms_u(j), ix.e_max(j), ix.e_final(j)};
    const char* keys[4] = {"loop.rms_e_rad", "loop.rms_u_V", "loop.e_M_rad", "loop.e_f_rad"};
    for (int k = 0; k < 4; ++k) {
      const double mcu = first(kv, keys[k], j);
      EXPECT_NEAR(mcu, host[k], 1e-3 * std::fabs(host[k]) + 2e-6) << keys[k] << " joint " << j;
    }
  }
  expect_near_sim(of_qemu(kv), of(host_sim()), "qemu-exact");
}

// The fast loop image: same checks against the host's fast run (0.1 %), and its step cost.
// The box set clamps W_hat entrywise (no sqrt, no rescale); the step cost follows the number
// of neurons evaluated along the path (14 to 32, mean 22.5; the bench's arc has 21.2).
TEST(FirmwareQemu, FastLoopMatchesHostRun) {
  SNARC_SKIP_WITHOUT_TOOLS();
  const auto r = test::run_qemu(SNARC_QEMU_ARM, image("snarc_fw_loop_fast.elf"), "shift=10,sleep=off");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto kv = test::parse_lines(r.output);
  EXPECT_EQ(first(kv, "loop.samples"), 10000.0);
  EXPECT_EQ(first(kv, "loop.rejected"), 0.0);
  EXPECT_EQ(first(kv, "loop.overruns"), 0.0);
  // No real-time overrun against the Due's 84,000 per sample, so the guard never stopped it.
  EXPECT_EQ(first(kv, "loop.rt_overruns", 0), 0.0) << r.output;
  EXPECT_EQ(first(kv, "loop.rt_overruns", 1), 0.0) << r.output;
  // The goal on the worst step of the 10,000 (the mean is below it too).
  EXPECT_LE(first(kv, "loop.step_instructions", 1), kFastGoalL32) << r.output;
  // Neurons evaluated ("mean m min a max b of 32"): the same as in the host's fast run.
  const auto& an = host_fast_loop().active_neurons();
  EXPECT_NEAR(first(kv, "loop.active_neurons"), an.mean(), 0.05) << r.output;
  EXPECT_EQ(first(kv, "loop.active_neurons", 1), an.min) << r.output;
  EXPECT_EQ(first(kv, "loop.active_neurons", 2), an.max) << r.output;
  const auto& ix = host_fast_loop().indices();
  for (std::size_t j = 0; j < 2; ++j) {
    const double host[4] = {ix.rms_e(j), ix.rms_u(j), ix.e_max(j), ix.e_final(j)};
    const char* keys[4] = {"loop.rms_e_rad", "loop.rms_u_V", "loop.e_M_rad", "loop.e_f_rad"};
    for (int k = 0; k < 4; ++k) {
      const double mcu = first(kv, keys[k], j);
      EXPECT_NEAR(mcu, host[k], 1e-3 * std::fabs(host[k]) + 2e-6) << keys[k] << " joint " << j;
    }
  }
  expect_near_sim(of_qemu(kv), of(host_sim()), "qemu-fast");
}

// Overrun detection: the image's handler is made slow from sample 100 on (90,000 instructions
// more than the Due's 84,000 cycles per sample). The guard must count 3 overruns, stop the loop
// right there (interrupt off) and leave both duties at 0; the image exits with 4.
TEST(FirmwareQemu, OverrunStopsTheLoopWithZeroDuty) {
  SNARC_SKIP_WITHOUT_TOOLS();
  const auto r = test::run_qemu(SNARC_QEMU_ARM, image("snarc_fw_loop_overrun.elf"), "shift=10,sleep=off");
  ASSERT_EQ(r.exit_code, 4) << r.output;
  const auto kv = test::parse_lines(r.output);
  EXPECT_EQ(first(kv, "loop.rt_overruns", 0), 3.0) << r.output;
  EXPECT_EQ(first(kv, "loop.rt_overruns", 1), 1.0) << r.output;  // stopped
  // samples 101, 102, 103 overran (the slow path starts after sample 100): stopped at 103
  EXPECT_EQ(first(kv, "loop.rt_overruns", 2), 103.0) << r.output;
  EXPECT_EQ(first(kv, "loop.duty_after_stop", 0), 0.0) << r.output;
  EXPECT_EQ(first(kv, "loop.duty_after_stop", 1), 0.0) << r.output;
  EXPECT_NE(r.output.find("STOPPED by overruns"), std::string::npos) << r.output;
}

// Watchdog: the image's handler hangs after sample 100. The CMSDK watchdog of mps2-an385, fed
// only by completed samples, must reset the system; the restarted image sees its run marker and
// refuses to start the loop (exit 5). The banner appears twice: before and after the reset.
TEST(FirmwareQemu, WatchdogResetsAHungLoopAndTheRestartIsSafe) {
  SNARC_SKIP_WITHOUT_TOOLS();
  const auto r = test::run_qemu(SNARC_QEMU_ARM, image("snarc_fw_loop_hang.elf"), "shift=10,sleep=off");
  ASSERT_EQ(r.exit_code, 5) << r.output;
  const std::string banner = "snarc-fw loop: fast";
  const auto first_banner = r.output.find(banner);
  ASSERT_NE(first_banner, std::string::npos) << r.output;
  EXPECT_NE(r.output.find(banner, first_banner + 1), std::string::npos) << "no restart:\n" << r.output;
  EXPECT_NE(r.output.find("watchdog reset, loop not started"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("loop.samples"), std::string::npos) << "the restarted loop ran:\n" << r.output;
}

// The checked-in header is what the generator gives for the shipped scenario (drift check).
TEST(FirmwareParams, CheckedInHeaderMatchesScenario) {
  const std::string fresh =
      gen::scenario_header(snarc::io::load_scenario(SNARC_SCENARIO_YAML), "eq29", "scenarios/paper_scara.yaml");
  std::ifstream in(SNARC_FW_CHECKED_IN_HEADER, std::ios::binary);
  std::ostringstream have;
  have << in.rdbuf();
  EXPECT_TRUE(have.str() == fresh)
      << SNARC_FW_CHECKED_IN_HEADER << " is out of date with scenarios/paper_scara.yaml; regenerate it with\n"
      << "  <build>/tests/firmware/gen_fw_params scenarios/paper_scara.yaml eq29 "
         "firmware/src/generated/fw_scenario.hpp scenarios/paper_scara.yaml";
}

// A start the firmware's controller does not build in is refused, not silently replaced.
TEST(FirmwareParams, RefusesAnObserverStartTheFirmwareLacks) {
  const auto s = snarc::io::load_scenario(SNARC_SCENARIO_YAML, {"controllers[0].observer_start=at_rest"});
  try {
    (void)gen::scenario_header(s, s.controllers.at(0).name, "x.yaml");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("observer_start: at_rest is not built into the firmware"), std::string::npos)
        << e.what();
  }
}

// The firmware's parameters (float) are the host builder's (double) rounded to float.
TEST(FirmwareParams, EqualHostBuilderInFloat) {
  const auto s = paper_scenario();
  const auto& cs = s.controllers.at(controller_index(s, "eq29"));
  std::string err;
  const snarc::sim::ReferenceFn<2> ref(s.trajectory, s.plant.arm, err);
  ASSERT_TRUE(err.empty()) << err;
  auto hp = std::make_unique<core::ControllerParams<double, 2, 32>>();
  const std::vector<double> limit{24.0, 24.0};
  const std::string built = snarc::sim::build_snarc_params<2, 32>(cs.snarc, ref, limit, *hp);
  ASSERT_EQ(built, "");
  core::ControllerParams<float, 2, 32> fp{};
  ASSERT_TRUE(core::ok(make_params<32>(Figure8{}, fp)));
  auto same = [](float f, double d) { return f == static_cast<float>(d); };
  EXPECT_EQ(fp.network.count, hp->network.count);
  for (std::size_t k = 0; k < 32; ++k) {
    EXPECT_TRUE(same(fp.network.width[k], hp->network.width[k])) << k;
    for (std::size_t j = 0; j < 6; ++j) EXPECT_TRUE(same(fp.network.centre[k][j], hp->network.centre[k][j])) << k << "," << j;
  }
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_TRUE(same(fp.network.gain[j], hp->network.gain[j])) << j;
    EXPECT_TRUE(same(fp.network.offset[j], hp->network.offset[j])) << j;
  }
  EXPECT_TRUE(same(fp.sigma_sup, hp->sigma_sup));
  EXPECT_TRUE(same(fp.sigma_sup1, hp->sigma_sup1));
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(same(fp.Lambda[i], hp->Lambda[i]));
    EXPECT_TRUE(same(fp.kd[i], hp->kd[i]));
    EXPECT_TRUE(same(fp.Gamma_W[i], hp->Gamma_W[i]));
    EXPECT_TRUE(same(fp.weight_set.bound[i], hp->weight_set.bound[i]));
    EXPECT_TRUE(same(fp.error_sat[i].M, hp->error_sat[i].M) && same(fp.error_sat[i].L, hp->error_sat[i].L));
    EXPECT_TRUE(same(fp.control_sat[i].M, hp->control_sat[i].M) && same(fp.control_sat[i].L, hp->control_sat[i].L));
    for (std::size_t j = 0; j < 2; ++j) EXPECT_TRUE(same(fp.K1[i][j], hp->K1[i][j]));
  }
  EXPECT_TRUE(same(fp.gamma_alpha, hp->gamma_alpha));
  EXPECT_TRUE(same(fp.gamma_d.gamma0, hp->gamma_d.gamma0));
  EXPECT_TRUE(same(fp.alpha_bar, hp->alpha_bar));
  EXPECT_EQ(fp.weight_set.kind, hp->weight_set.kind);
  // The path is the scenario's.
  const auto pp = Figure8{}.params;
  EXPECT_EQ(pp.cx, s.trajectory.infinity.cx);
  EXPECT_EQ(pp.a, s.trajectory.infinity.a);
  EXPECT_EQ(pp.omega, s.trajectory.infinity.omega);
  EXPECT_EQ(pp.l1, s.plant.arm.l1);
  EXPECT_EQ(pp.l2, s.plant.arm.l2);
}

// The host simulation itself: completes, certified, no rejected sample.
TEST(FirmwareVsSimulator, HostSimulationRuns) {
  const auto& r = host_sim();
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_TRUE(r.certified);
  EXPECT_EQ(r.rejected_samples, 0u);
  ASSERT_EQ(r.joints.size(), 2u);
}

// The firmware loop compiled for the host (float, exact and fast) against the simulator.
TEST(FirmwareVsSimulator, HostLoopMatchesSimulation) {
  const auto sim = of(host_sim());
  expect_near_sim(of(host_loop().indices()), sim, "host-exact");
  expect_near_sim(of(host_fast_loop().indices()), sim, "host-fast");
}

}  // namespace
}  // namespace snarc::fw
