// Extras of the simulated board on QEMU: the sample-handler statistics.
#pragma once

#include <cstdint>

#include "sim_world.hpp"

namespace snarc::fw::qemu_board {

/// Samples whose handler was still running when the next QEMU sample was due.
std::uint32_t overruns();

/// The Due's cycles per sample (CPU clock / sample rate): the per-sample budget.
std::uint32_t budget_instructions();

/// Largest instruction count of one sample handler (reading, reference, step, writing).
std::uint32_t handler_max_instructions();

}  // namespace snarc::fw::qemu_board
