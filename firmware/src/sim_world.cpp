// The simulated robot: the host plant model with the scenario's parameters
// (generated/fw_scenario.hpp), RK4 with step SNARC_FW_PLANT_STEP (s).
#include "sim_world.hpp"

#include "board.hpp"
#include "fw_scenario.hpp"
#include "hw_config.hpp"
#include "snarc/plant/analytic_plant2.hpp"
#include "snarc/plant/encoder.hpp"
#include "snarc/plant/pwm.hpp"

namespace snarc::fw::sim {
namespace {

namespace pl = snarc::plant;

// The firmware's view of the hardware must match the host model's defaults.
static_assert(pl::EncoderParams{}.counts_per_rev == hw::kCountsPerRev);
static_assert(pl::PwmParams{}.u_max == hw::kSupplyVolts);
static_assert(pl::PwmParams{}.max_count() == board::kDutyMax);

// Plant RK4 step, s: 0.5 ms by default (2 steps per sample; the scenario's is 0.1 ms), set by
// -DSNARC_FW_PLANT_STEP=... (CMake SNARC_FW_PLANT_STEP). See docs/embedded.md.
#ifndef SNARC_FW_PLANT_STEP
#define SNARC_FW_PLANT_STEP 5e-4
#endif
constexpr double kPlantStep = SNARC_FW_PLANT_STEP;

pl::AnalyticPlant2Params plant_params() {
  pl::AnalyticPlant2Params p = scenario::plant_params();
  p.integrator = pl::Integrator::Rk4;  // fixed-step RK4 in the image, whatever the host's integrator
  p.h_int = kPlantStep;
  return p;
}

// The world's state and the latched outputs.
pl::AnalyticPlant2 g_plant{plant_params()};
pl::Encoder g_encoder[2] = {pl::Encoder{pl::EncoderParams{}}, pl::Encoder{pl::EncoderParams{}}};
std::int64_t g_count0[2] = {0, 0};
// The encoder counts of the current plant state, latched when the state changes (reset and
// advance): the sample handler reads them as the Due's handler reads its decoder registers,
// so the encoder model (a double division and floor per joint) is not in the handler's time.
std::int32_t g_counts[2] = {0, 0};
std::int16_t g_duty[2] = {0, 0};
double g_t = 0.0;
std::uint32_t g_plant_errors = 0;

void latch_counts() {
  const auto& q = g_plant.q();
  for (std::size_t i = 0; i < 2; ++i)
    g_counts[i] = static_cast<std::int32_t>(g_encoder[i].count(q[i]) - g_count0[i]);
}

}  // namespace

void set_initial_state(const std::array<double, 2>& q0, const std::array<double, 2>& qd0,
                       const std::array<double, 2>& q_zero) {
  g_plant.reset(q0, qd0);
  for (std::size_t i = 0; i < 2; ++i) g_count0[i] = g_encoder[i].count(q_zero[i]);
  latch_counts();
  g_duty[0] = g_duty[1] = 0;
  g_t = 0.0;
  g_plant_errors = 0;
}

void read_counts(std::int32_t* counts) {
  counts[0] = g_counts[0];
  counts[1] = g_counts[1];
}

std::array<std::int16_t, 2> current_duty() { return {g_duty[0], g_duty[1]}; }

void write_duty(const std::int16_t* duty) {
  constexpr std::int16_t m = board::kDutyMax;
  for (std::size_t i = 0; i < 2; ++i)
    g_duty[i] = duty[i] > m ? m : (duty[i] < -m ? static_cast<std::int16_t>(-m) : duty[i]);
}

// Duty to volts as the H-bridge does it, then one sample of the plant.
void advance() {
  const pl::PwmParams pwm{};
  pl::Vec<2> u{};
  for (std::size_t i = 0; i < 2; ++i)
    u[i] = static_cast<double>(g_duty[i]) * pwm.u_max / static_cast<double>(pwm.max_count());
  g_plant.advance(g_t, hw::kSamplePeriod, u);
  if (g_plant.last_status() != pl::PlantStatus::Ok) ++g_plant_errors;
  g_t += hw::kSamplePeriod;
  latch_counts();
}

std::array<double, 2> true_q() { return g_plant.q(); }
std::uint32_t plant_errors() { return g_plant_errors; }
double plant_step() { return kPlantStep; }

}  // namespace snarc::fw::sim
