// Host implementations of board.hpp and instr_count.hpp for the firmware's control loop:
// the world is sim_world.cpp (shared with the QEMU image); instruction counts are 0.
#include "host_board.hpp"

#include "board.hpp"
#include "instr_count.hpp"
#include "sim_world.hpp"

namespace snarc::fw {
namespace {

board::SampleHandler g_handler = nullptr;
bool g_running = false;

}  // namespace

namespace board {

void start(std::uint32_t, SampleHandler on_sample) {
  g_handler = on_sample;
  g_running = true;
}
void stop() {
  g_running = false;
  const std::int16_t zero[2] = {0, 0};
  sim::write_duty(zero);
}
void read_encoder_counts(std::int32_t* counts) { sim::read_counts(counts); }
void write_pwm_duty(const std::int16_t* duty) { sim::write_duty(duty); }
bool read_true_positions(double* q) {
  const auto t = sim::true_q();
  q[0] = t[0];
  q[1] = t[1];
  return true;
}

}  // namespace board

namespace icount {

// No instruction counter on the host: run the call, report 0.
std::uint32_t instructions(void (*fn)(void*), void* ctx) {
  fn(ctx);
  return 0;
}

}  // namespace icount

namespace host_board {

// Same order as SysTick_Handler on QEMU: the handler, then one sample of the world.
std::uint32_t run(std::uint32_t max_samples) {
  std::uint32_t n = 0;
  while (g_running && n < max_samples) {
    g_handler();
    sim::advance();
    ++n;
  }
  return n;
}

}  // namespace host_board
}  // namespace snarc::fw
