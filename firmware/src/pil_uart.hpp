// The byte link of the processor-in-the-loop image (main_pil.cpp): polled, no interrupts.
// QEMU mps2-an385: CMSDK APB UART0 (the first -serial chardev); Arduino Due: the UART of the
// programming port at 250,000 baud. Exactly one implementation is linked.
#pragma once

#include <cstddef>
#include <cstdint>

namespace snarc::fw::pil_uart {

/// Enables receive and transmit.
void init();

/// A received byte in `b` and true, or false when none is waiting (does not block).
bool read(std::uint8_t& b);

/// Sends `n` bytes (blocks until each is accepted by the transmitter).
void write(const std::uint8_t* p, std::size_t n);

}  // namespace snarc::fw::pil_uart
