// The sampled control loop: encoder counts -> q, reference, controller step, PWM duty, and
// the paper's indices. `on_sample` runs in the sample interrupt; it times the controller step
// and the reference with the instruction counter (meaningful under QEMU -icount only). The
// reference is the tabulated one (reference_table.hpp) unless built with SNARC_FW_REF_TABLE=0,
// which evaluates the double reference (IK and Jacobians) in every sample.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "board.hpp"
#include "control_setup.hpp"
#include "hw_config.hpp"
#include "indices.hpp"
#include "instr_count.hpp"
#include "loop_convert.hpp"
#include "reference_table.hpp"
#include "trace_marks.hpp"

#ifndef SNARC_FW_REF_TABLE
#define SNARC_FW_REF_TABLE 1
#endif

namespace snarc::fw {

/// True: the loop samples the tabulated reference; false: the double reference.
inline constexpr bool kUseReferenceTable = SNARC_FW_REF_TABLE != 0;
/// Pieces of the tabulated reference per period (12 KB of float coefficients for N = 2).
inline constexpr std::size_t kReferenceKnots = 256;
/// The loop's table, or nothing (no RAM) when the loop evaluates the double reference; the
/// stand-in's functions are never called (the loop tests kUseReferenceTable first).
struct NoReferenceTable {
  bool build(const Figure8&, double) { return false; }
  void at_sample(std::uint64_t, ScalarReference&) const {}
};
using LoopReferenceTable =
    std::conditional_t<kUseReferenceTable, ReferenceTable<kReferenceKnots>, NoReferenceTable>;

// The firmware's hardware constants must be the scenario's (generated/fw_scenario.hpp).
static_assert(hw::kCountsPerRev == scenario::kCountsPerRev[0] && hw::kCountsPerRev == scenario::kCountsPerRev[1],
              "encoder resolution differs from the scenario's");
static_assert(hw::kSupplyVolts == scenario::kVoltageLimit[0] && hw::kSupplyVolts == scenario::kVoltageLimit[1],
              "supply voltage differs from the scenario's voltage limit");
static_assert(scenario::kPwmBits == 13 && board::kDutyMax == 4095, "the board's PWM is 13-bit signed");
static_assert(hw::kSamplePeriod == scenario::kSamplePeriod, "sample period differs from the scenario's");

/// Mean and maximum of a per-sample instruction count.
struct CountStats {
  std::uint64_t sum = 0;
  std::uint32_t max = 0;
  std::uint32_t min = 0xFFFFFFFFu;
  std::uint32_t n = 0;
  void add(std::uint32_t v) {
    sum += v;
    max = v > max ? v : max;
    min = v < min ? v : min;
    ++n;
  }
  double mean() const { return n ? static_cast<double>(sum) / n : 0.0; }
};

/// The loop with controller C (ExactController<L> or FastController<L>; default FwController<L>).
template <std::size_t L, class C = FwController<L>>
class ControlLoop {
 public:
  /// Run of `duration` s along `ref`, indices' final window `final_window` s. The encoders
  /// count from the home pose q_d(0) (homing: its absolute count is known); the arm starts at
  /// rest at the scenario's initial position and the controller is reset at the first sample.
  ControlLoop(const Figure8& ref, double duration, double final_window)
      : ref_(ref), samples_(static_cast<std::uint32_t>(std::lround(duration * hw::kSampleHz))),
        indices_(duration, final_window) {}

  /// Configures the controller; Ok when ready to start. The parameters are built on the
  /// stack and copied into the controller (one copy in RAM).
  core::Status init() {
    core::ControllerParams<Scalar, kN, L> params{};
    if (core::Status s = make_params<L>(ref_, params); !core::ok(s)) return s;
    if (core::Status s = ctrl_.configure(params); !core::ok(s)) return s;
    if constexpr (kUseReferenceTable) {
      if (!table_.build(ref_, hw::kSamplePeriod)) return core::Status::InputOutOfRange;
    }
    ScalarReference r0;
    if (!reference_at(ref_, 0.0, r0)) return core::Status::InputOutOfRange;
    for (std::size_t i = 0; i < kN; ++i) {
      home_[i] = r0.q_exact[i];
      home_count_[i] = static_cast<std::int64_t>(std::floor(home_[i] * hw::kCountsPerRev / kTwoPi));
      initial_[i] = scenario::kInitialQ[i] + (scenario::kInitialRelative ? home_[i] : 0.0);
    }
    k_ = 0;
    return core::Status::Ok;
  }

  /// Start from the measured position: over the first `seconds` the reference is
  /// q_d(t) + (q(0) - q_d(0)) b(t/T) with b(s) = 1 - (10 s^3 - 15 s^4 + 6 s^5) (C2, b(0) = 1,
  /// b(1) = 0), its derivatives with it, so the command does not jump when the arm is not at
  /// q_d(0). 0 (the default, the QEMU and PIL images) = the plain reference, as the simulator.
  void set_start_blend(double seconds) {
    blend_s_ = seconds > 0.0 ? seconds : 0.0;
    blending_ = blend_s_ > 0.0;
  }

  /// Joint angles (rad) of the home pose, where the encoders read zero.
  const std::array<double, kN>& home() const { return home_; }
  /// The arm's initial position (rad), from the scenario.
  const std::array<double, kN>& initial_position() const { return initial_; }

  /// One sample; stops the board after the last one.
  void on_sample() {
    if (k_ >= samples_) return;
    const double t = static_cast<double>(k_) * hw::kSamplePeriod;
    // Measurement: the absolute count (home count + counts since home) to rad, as the
    // host's encoder model (count * 2 pi / cpr; here count * (2 pi / cpr), within 1 ulp).
    std::int32_t counts[kN];
    board::read_encoder_counts(counts);
    core::Vec<Scalar, kN> q{};
    for (std::size_t i = 0; i < kN; ++i) q[i] = to_rad_(home_count_[i] + counts[i]);
    if (k_ == 0) ctrl_.reset(q);  // the controller starts at the first measured position
    // Reference and controller step, each timed.
    ScalarReference r;
    bool ref_ok = true;
    auto do_ref = [&] {
      if constexpr (kUseReferenceTable) {
        table_.at_sample(k_, r);
      } else {
        ref_ok = reference_at(ref_, t, r);
      }
    };
    ref_instr_.add(icount::measure_instructions(do_ref));
    if (blending_) blend(t, q, r);
    core::Vec<Scalar, kN> u{};
    core::Status st = core::Status::Ok;
    auto do_step = [&] { st = ctrl_.step(static_cast<Scalar>(t), static_cast<Scalar>(hw::kSamplePeriod), q, r.q, r.qd, r.qdd, u); };
    snarc_mark_step_begin();
    step_instr_.add(icount::measure_instructions(do_step));
    snarc_mark_step_end();
    // The fast variant evaluates only the neurons with sigma >= 2^-31; its step cost follows.
    if constexpr (requires { ctrl_.active_count(); }) active_.add(static_cast<std::uint32_t>(ctrl_.active_count()));
    if (!core::ok(st) || !ref_ok) ++rejected_;
    // Command: volts to signed duty, rounded and clamped.
    std::int16_t duty[kN];
    double e[kN], v[kN], q_true[kN];
    const bool have_truth = board::read_true_positions(q_true);
    for (std::size_t i = 0; i < kN; ++i) {
      duty[i] = duty_of_volts<board::kDutyMax, kDutyShift, kDutyNum>(u[i]);
      // Tracking error as the host simulator's indices: true angle minus q_d (both double)
      // on a simulated board; the measured angle on a real one.
      e[i] = (have_truth ? q_true[i] : static_cast<double>(q[i])) - r.q_exact[i];
      v[i] = static_cast<double>(u[i]);  // rms(u) of the command, as snarc::sim::IndexAccumulator
    }
    board::write_pwm_duty(duty);
    indices_.add(t, e, v);
    if (++k_ >= samples_) {
      board::stop();
      done_ = true;
    }
  }

  bool done() const { return done_; }
  /// Samples run so far.
  std::uint32_t sample_index() const { return k_; }
  const Indices<kN>& indices() const { return indices_; }
  const CountStats& step_instructions() const { return step_instr_; }
  const CountStats& reference_instructions() const { return ref_instr_; }
  /// Neurons evaluated per step (fast variant only; empty for the exact controller).
  const CountStats& active_neurons() const { return active_; }
  std::uint32_t rejected() const { return rejected_; }
  const C& controller() const { return ctrl_; }

 private:
  Figure8 ref_;
  [[no_unique_address]] LoopReferenceTable table_{};
  std::uint32_t samples_;
  Indices<kN> indices_;
  C ctrl_{};
  static constexpr double kTwoPi = 6.283185307179586476925286766559;
  // Products instead of the two soft-float divisions per joint and sample (each ~800
  // instructions): rad per count, and duty counts per volt.
  static constexpr double kRadPerCount = kTwoPi / hw::kCountsPerRev;
  static constexpr double kDutyPerVolt = board::kDutyMax / hw::kSupplyVolts;
  // Both in integer arithmetic (loop_convert.hpp): duty per volt = kDutyNum 2^-kDutyShift.
  static constexpr int kDutyShift = dyadic_shift(kDutyPerVolt);
  static_assert(kDutyShift >= 0, "duty per volt is not a dyadic rational with a 24-bit numerator");
  static constexpr auto kDutyNum = static_cast<std::int64_t>(kDutyPerVolt * static_cast<double>(std::int64_t{1} << kDutyShift));
  CountsToRad to_rad_{kRadPerCount};
  std::array<double, kN> home_{}, initial_{};
  double blend_s_ = 0.0;
  bool blending_ = false;
  std::array<double, kN> blend_offset_{};

  // The start blend (set_start_blend); the offset is taken at the first sample.
  void blend(double t, const core::Vec<Scalar, kN>& q, ScalarReference& r) {
    if (k_ == 0)
      for (std::size_t i = 0; i < kN; ++i) blend_offset_[i] = static_cast<double>(q[i]) - r.q_exact[i];
    if (t >= blend_s_) return;
    const double s = t / blend_s_, s2 = s * s, s3 = s2 * s;
    const double b = 1.0 - s3 * (10.0 - 15.0 * s + 6.0 * s2);
    const double db = -30.0 * s2 * (1.0 - s) * (1.0 - s) / blend_s_;
    const double ddb = -60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (blend_s_ * blend_s_);
    for (std::size_t i = 0; i < kN; ++i) {
      r.q_exact[i] += blend_offset_[i] * b;
      r.q[i] = static_cast<Scalar>(r.q_exact[i]);
      r.qd[i] = static_cast<Scalar>(static_cast<double>(r.qd[i]) + blend_offset_[i] * db);
      r.qdd[i] = static_cast<Scalar>(static_cast<double>(r.qdd[i]) + blend_offset_[i] * ddb);
    }
  }
  std::array<std::int64_t, kN> home_count_{};
  std::uint32_t k_ = 0;
  std::uint32_t rejected_ = 0;
  volatile bool done_ = false;
  CountStats step_instr_{}, ref_instr_{}, active_{};
};

}  // namespace snarc::fw
