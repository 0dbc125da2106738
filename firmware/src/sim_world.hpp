// The simulated robot behind the simulated boards: the host plant model
// (snarc::plant::AnalyticPlant2 with its defaults, in double), quantizing encoders and the
// latched PWM duties. Plain C++ (no registers), so the QEMU board and the host-side test
// of the firmware loop run the very same code.
#pragma once

#include <array>
#include <cstdint>

namespace snarc::fw::sim {

/// Puts the simulated arm at rest at q0 (rad); encoder counts are relative to q0; duties 0.
void set_initial_state(const std::array<double, 2>& q0);

/// Signed counts since set_initial_state: floor(q cpr / 2 pi) relative to q0.
void read_counts(std::int32_t* counts);

/// Latches the duties (clamped to +/-4095) applied over the next advance().
void write_duty(const std::int16_t* duty);

/// Integrates the arm over one sample period with the latched duties (zero-order hold).
void advance();

/// True joint angles (rad) of the simulated arm.
std::array<double, 2> true_q();

/// Plant integration failures (AnalyticPlant2::last_status() not Ok).
std::uint32_t plant_errors();

}  // namespace snarc::fw::sim
