// Vector table of the Atmel SAM3X8E (Arduino Due): 45 peripheral interrupts, placed at the
// start of flash (0x80000). Only TC2 (the sample timer: TC0 block, channel 2, id 29) is used.
#include "vectors.hpp"

// The sample-timer handler; the board implementation overrides this weak default.
extern "C" __attribute__((weak)) void TC2_Handler() { Default_Handler(); }

__attribute__((section(".isr_vector"), used))
constinit const snarc::fw::VectorTable<45> g_vectors =
    snarc::fw::make_vector_table<45>(29, TC2_Handler);
