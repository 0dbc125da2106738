// PIL link on QEMU mps2-an385: CMSDK APB UART0 at 0x40004000 (QEMU's cmsdk-apb-uart, wired to
// the first -serial chardev). One-byte receive and transmit buffers: STATE bit 0 = TX full,
// bit 1 = RX full; reading DATA empties the receiver.
#include "cortex_m.hpp"
#include "pil_uart.hpp"

namespace snarc::fw::pil_uart {
namespace {
constexpr std::uintptr_t kUart0 = 0x40004000u;
inline volatile std::uint32_t& data() { return cm3::reg(kUart0 + 0x00u); }
inline volatile std::uint32_t& state() { return cm3::reg(kUart0 + 0x04u); }
inline volatile std::uint32_t& ctrl() { return cm3::reg(kUart0 + 0x08u); }
inline volatile std::uint32_t& bauddiv() { return cm3::reg(kUart0 + 0x10u); }
constexpr std::uint32_t kTxFull = 1u << 0, kRxFull = 1u << 1;
inline volatile std::uint32_t& intstatus() { return cm3::reg(kUart0 + 0x0Cu); }
constexpr std::uint32_t kTxEn = 1u << 0, kRxEn = 1u << 1, kRxIntEn = 1u << 3;
constexpr unsigned kRxIrq = 0;  // UART0 receive interrupt of mps2-an385
}  // namespace

// The receive interrupt is enabled in the UART and the NVIC but masked (PRIMASK): `wfi` then
// sleeps until a byte arrives, without a handler. Busy polling the UART instead slows QEMU's
// delivery of the bytes some 20 times (the I/O thread competes with the polling vCPU).
void init() {
  bauddiv() = 16u;  // the smallest divisor the CMSDK UART accepts; the chardev ignores the rate
  ctrl() = kTxEn | kRxEn | kRxIntEn;
  cm3::irq_disable();
  cm3::nvic_enable(kRxIrq);
}

bool read(std::uint8_t& b) {
  if ((state() & kRxFull) == 0u) {
    cm3::wait_for_interrupt();
    if ((state() & kRxFull) == 0u) return false;
  }
  b = static_cast<std::uint8_t>(data() & 0xFFu);
  intstatus() = 1u << 1;                 // RX interrupt clear
  cm3::reg(0xE000E280u) = 1u << kRxIrq;  // NVIC clear-pending
  return true;
}

void write(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    while ((state() & kTxFull) != 0u) {
    }
    data() = p[i];
  }
}

}  // namespace snarc::fw::pil_uart
