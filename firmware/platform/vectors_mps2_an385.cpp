// Vector table of QEMU's mps2-an385 (Cortex-M3, 32 external interrupts), placed at 0x0.
// The firmware uses SysTick only, so every external interrupt goes to the default handler.
#include "vectors.hpp"

__attribute__((section(".isr_vector"), used))
constinit const snarc::fw::VectorTable<32> g_vectors = snarc::fw::make_vector_table<32>();
