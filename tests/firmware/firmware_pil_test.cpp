// Processor-in-the-loop tests: the firmware images under qemu-system-arm (instruction-counter
// calibration, soft-float costs, controller step per ell, the 10 s closed loop), and the same
// control loop compiled for the host, whose indices the QEMU run must reproduce.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control_loop.hpp"
#include "host_board.hpp"
#include "qemu_run.hpp"
#include "sim_world.hpp"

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

// The host run of the loop image's configuration (ell = 32, 10 s, T_L = 2 s).
ControlLoop<32> g_host_loop{Figure8{}, 10.0, 2.0};
void host_sample() { g_host_loop.on_sample(); }

const ControlLoop<32>& host_loop() {
  static const bool done = [] {
    if (!core::ok(g_host_loop.init())) return false;
    sim::set_initial_state(g_host_loop.home());
    board::start(hw::kSampleHz, host_sample);
    return host_board::run(20000) == 10000;
  }();
  EXPECT_TRUE(done);
  return g_host_loop;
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
}

}  // namespace
}  // namespace snarc::fw
