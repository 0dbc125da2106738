// Arm semihosting calls (BKPT 0xAB on M-profile), served by QEMU with -semihosting.
#pragma once

#include <cstdint>

namespace snarc::fw::semihosting {

// Operation numbers and the "application exit" reason of the Arm semihosting spec.
constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

// One semihosting call: r0 = operation, r1 = argument; returns r0.
inline std::uint32_t call(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

// Print a NUL-terminated string on the host's stdout.
inline void write0(const char* text) { call(kSysWrite0, text); }

// Stop the emulator with exit status `code` (SYS_EXIT_EXTENDED carries the code on AArch32).
[[noreturn]] inline void exit(int code) {
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(code)};
  call(kSysExitExtended, block);
  for (;;) {
  }
}

}  // namespace snarc::fw::semihosting
