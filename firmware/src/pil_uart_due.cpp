// PIL link on the Arduino Due: the UART of the programming port (PA8/PA9, 250,000 baud 8N1,
// set up by the platform's console, platform_due.cpp), polled.
#include "pil_uart.hpp"
#include "platform.hpp"
#include "sam3x8e.hpp"

namespace snarc::fw::pil_uart {

// The console's first use configures the UART (pins, divisor, enables); nothing is sent.
void init() { platform::write(""); }

bool read(std::uint8_t& b) {
  if ((sam3x::uart_sr() & sam3x::kUartRxRdy) == 0u) return false;
  b = static_cast<std::uint8_t>(sam3x::uart_rhr() & 0xFFu);
  return true;
}

void write(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    while ((sam3x::uart_sr() & sam3x::kUartTxRdy) == 0u) {
    }
    sam3x::uart_thr() = p[i];
  }
}

}  // namespace snarc::fw::pil_uart
