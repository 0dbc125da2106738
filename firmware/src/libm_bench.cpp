// Soft-float library timing: each function over 64 arguments in [-8, 2], mean and max.
#include "libm_bench.hpp"

#include <cmath>
#include <cstdint>

#include "instr_count.hpp"
#include "line.hpp"
#include "snarc/core/fast/fixed.hpp"
#include "snarc/core/fast/fixed_saturation.hpp"

namespace snarc::fw::libm_bench {
namespace {

// Inputs and outputs behind volatile, so nothing is folded or hoisted.
volatile float g_xf = 0.0f;
volatile float g_yf = 0.0f;
volatile double g_xd = 0.0;
volatile double g_yd = 0.0;
volatile float g_af = 1.25f;
volatile float g_bf = 0.75f;

__attribute__((noinline)) void call_expf(void*) { g_yf = expf(g_xf); }
__attribute__((noinline)) void call_tanhf(void*) { g_yf = tanhf(g_xf); }
__attribute__((noinline)) void call_exp(void*) { g_yd = std::exp(g_xd); }
__attribute__((noinline)) void call_tanh(void*) { g_yd = std::tanh(g_xd); }
__attribute__((noinline)) void call_fma(void*) { g_yf = g_af * g_bf + g_xf; }
__attribute__((noinline)) void call_load_store(void*) { g_yf = g_xf; }
// The fast variant's kernels (include/snarc/core/fast/fixed.hpp) and float sqrt / add.
__attribute__((noinline)) void call_sqrtf(void*) { g_yf = std::sqrt(g_xf * g_xf); }
__attribute__((noinline)) void call_fmul(void*) { g_yf = g_xf * g_xf; }
__attribute__((noinline)) void call_fadd(void*) { g_yf = g_xf + g_af; }
__attribute__((noinline)) void call_tanh_fast(void*) { g_yf = core::fast::tanh_fast(g_xf); }
// (29) with M = 2, L = 0.1: every argument of the sweep but |x| <= 0.1 is in its tanh branch.
const core::fast::FastSaturation g_sat = core::fast::FastSaturation::from({core::SaturationKind::LinearTanh, 2.0f, 0.1f});
__attribute__((noinline)) void call_sat_fast(void*) { g_yf = g_sat.value(g_xf); }

// Mean and max over the sweep, minus the volatile load/store measured by call_load_store.
void sweep(const char* name, void (*fn)(void*), std::uint32_t base) {
  constexpr int kCount = 64;
  std::uint64_t sum = 0;
  std::uint32_t worst = 0;
  for (int k = 0; k < kCount; ++k) {
    const float x = -8.0f + 10.0f * static_cast<float>(k) / static_cast<float>(kCount - 1);
    g_xf = x;
    g_xd = static_cast<double>(x);
    const std::uint32_t raw = icount::instructions(fn, nullptr);
    const std::uint32_t n = raw > base ? raw - base : 0u;
    sum += n;
    worst = n > worst ? n : worst;
  }
  Line{}.str("libm.").str(name).str(": mean ")
      .fixed(static_cast<double>(sum) / kCount, 1).str(" max ").num(worst).emit();
}

}  // namespace

void run_and_report() {
  // Instructions of the function call and the volatile argument load / result store.
  const std::uint32_t base = icount::instructions(call_load_store, nullptr);
  Line{}.str("libm.call_overhead: ").num(base).emit();
  sweep("expf", call_expf, base);
  sweep("tanhf", call_tanhf, base);
  sweep("exp", call_exp, base);
  sweep("tanh", call_tanh, base);
  sweep("fmul_fadd", call_fma, base);
  sweep("fmul", call_fmul, base);
  sweep("fadd", call_fadd, base);
  sweep("sqrtf_of_square", call_sqrtf, base);
  sweep("tanh_fast", call_tanh_fast, base);
  sweep("saturation_fast", call_sat_fast, base);
}

}  // namespace snarc::fw::libm_bench
