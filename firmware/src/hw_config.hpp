// The robot hardware as the firmware sees it: encoder resolution, PWM full-scale voltage,
// sample rate and the CPU clock. The values are the host plant's defaults
// (snarc::plant::EncoderParams, PwmParams, DcMotorParams); board_qemu_sim.cpp checks that.
#pragma once

#include <cstdint>

namespace snarc::fw::hw {

/// Encoder counts per joint revolution: the host EncoderParams default.
constexpr double kCountsPerRev = 200000.0;

/// Voltage at full duty (H-bridge supply), V.
constexpr double kSupplyVolts = 24.0;

/// Controller sample rate, Hz, and its period, s.
constexpr std::uint32_t kSampleHz = 1000;
constexpr double kSamplePeriod = 1.0 / kSampleHz;

/// CPU clock of the Arduino Due, Hz (the sample budget in cycles is kCpuHz / kSampleHz).
constexpr std::uint32_t kCpuHz = 84000000;

}  // namespace snarc::fw::hw
