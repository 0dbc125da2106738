// The firmware's board interface on the host, over the same simulated world as the QEMU
// board, and a driver that plays the sample interrupt.
#pragma once

#include <cstdint>

namespace snarc::fw::host_board {

/// Calls the sample handler, then advances the world, until board::stop() or `max_samples`.
/// Returns the number of samples run.
std::uint32_t run(std::uint32_t max_samples);

}  // namespace snarc::fw::host_board
