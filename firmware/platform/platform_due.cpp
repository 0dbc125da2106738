// Platform hooks on the Arduino Due: console on the UART (programming port, 115200 8N1),
// exit and fault stop the PWM outputs and park the CPU.
#include "board.hpp"
#include "platform.hpp"
#include "sam3x8e.hpp"

namespace snarc::fw::platform {
namespace {

using namespace sam3x;

// UART on PA8 (URXD) / PA9 (UTXD), peripheral A; CD = 84 MHz / (16 x 115200) = 46.
bool g_uart_ready = false;
void uart_init() {
  enable_clock(kIdPioA);
  enable_clock(kIdUart);
  pio_peripheral(kPioA, (1u << 8) | (1u << 9), false);
  uart_cr() = kUartRstTx;
  uart_mr() = kUartParNone;
  uart_brgr() = 46u;
  uart_cr() = kUartTxEn;
  g_uart_ready = true;
}

// Motors off, interrupts off, wait forever.
[[noreturn]] void park() {
  board::stop();
  cm3::irq_disable();
  for (;;) cm3::wait_for_interrupt();
}

}  // namespace

// Blocking write, converting "\n" to "\r\n" for terminals.
void write(const char* text) {
  if (!g_uart_ready) uart_init();
  for (; *text != '\0'; ++text) {
    if (*text == '\n') {
      while ((uart_sr() & kUartTxRdy) == 0u) {
      }
      uart_thr() = '\r';
    }
    while ((uart_sr() & kUartTxRdy) == 0u) {
    }
    uart_thr() = static_cast<std::uint32_t>(static_cast<unsigned char>(*text));
  }
}

[[noreturn]] void exit(int code) {
  write(code == 0 ? "exit 0\n" : "exit non-zero\n");
  park();
}

[[noreturn]] void fault(const char* what) {
  board::stop();
  write("FAULT: ");
  write(what);
  write("\n");
  park();
}

}  // namespace snarc::fw::platform
