// The sampled control loop: encoder counts -> q, reference, controller step, PWM duty, and
// the paper's indices. `on_sample` runs in the sample interrupt; it times the controller step
// and the reference with the instruction counter (meaningful under QEMU -icount only).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "board.hpp"
#include "control_setup.hpp"
#include "hw_config.hpp"
#include "indices.hpp"
#include "instr_count.hpp"

namespace snarc::fw {

/// Mean and maximum of a per-sample instruction count.
struct CountStats {
  std::uint64_t sum = 0;
  std::uint32_t max = 0;
  std::uint32_t n = 0;
  void add(std::uint32_t v) {
    sum += v;
    max = v > max ? v : max;
    ++n;
  }
  double mean() const { return n ? static_cast<double>(sum) / n : 0.0; }
};

template <std::size_t L>
class ControlLoop {
 public:
  /// Run of `duration` s along `ref`, indices' final window `final_window` s; the arm is
  /// assumed at rest at q_d(0) when the loop starts (encoder counts are relative to it).
  ControlLoop(const Figure8& ref, double duration, double final_window)
      : ref_(ref), samples_(static_cast<std::uint32_t>(std::lround(duration * hw::kSampleHz))),
        indices_(duration, final_window) {}

  /// Configures and resets the controller at the home position; Ok when ready to start.
  /// The parameters are built on the stack and copied into the controller (one copy in RAM).
  core::Status init() {
    core::ControllerParams<Scalar, kN, L> params{};
    if (core::Status s = make_params<L>(ref_, params); !core::ok(s)) return s;
    if (core::Status s = ctrl_.configure(params); !core::ok(s)) return s;
    ScalarReference r0;
    if (!reference_at(ref_, 0.0, r0)) return core::Status::InputOutOfRange;
    for (std::size_t i = 0; i < kN; ++i) home_[i] = static_cast<double>(r0.q[i]);
    ctrl_.reset(r0.q);
    return core::Status::Ok;
  }

  /// Joint angles (rad) at which the encoders read zero.
  const std::array<double, kN>& home() const { return home_; }

  /// One sample; stops the board after the last one.
  void on_sample() {
    if (k_ >= samples_) return;
    const double t = static_cast<double>(k_) * hw::kSamplePeriod;
    // Measurement: counts to rad about the home position.
    std::int32_t counts[kN];
    board::read_encoder_counts(counts);
    core::Vec<Scalar, kN> q{};
    for (std::size_t i = 0; i < kN; ++i)
      q[i] = static_cast<Scalar>(home_[i] + counts[i] * (6.283185307179586 / hw::kCountsPerRev));
    // Reference and controller step, each timed.
    ScalarReference r;
    bool ref_ok = true;
    auto do_ref = [&] { ref_ok = reference_at(ref_, t, r); };
    ref_instr_.add(icount::measure_instructions(do_ref));
    core::Vec<Scalar, kN> u{};
    core::Status st = core::Status::Ok;
    auto do_step = [&] { st = ctrl_.step(static_cast<Scalar>(t), static_cast<Scalar>(hw::kSamplePeriod), q, r.q, r.qd, r.qdd, u); };
    step_instr_.add(icount::measure_instructions(do_step));
    if (!core::ok(st) || !ref_ok) ++rejected_;
    // Command: volts to signed duty, rounded and clamped.
    std::int16_t duty[kN];
    double e[kN], v[kN];
    for (std::size_t i = 0; i < kN; ++i) {
      const double d = std::round(static_cast<double>(u[i]) / hw::kSupplyVolts * board::kDutyMax);
      const double dc = d > board::kDutyMax ? board::kDutyMax : (d < -board::kDutyMax ? -board::kDutyMax : d);
      duty[i] = static_cast<std::int16_t>(dc);
      e[i] = static_cast<double>(q[i] - r.q[i]);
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
  const Indices<kN>& indices() const { return indices_; }
  const CountStats& step_instructions() const { return step_instr_; }
  const CountStats& reference_instructions() const { return ref_instr_; }
  std::uint32_t rejected() const { return rejected_; }
  const FwController<L>& controller() const { return ctrl_; }

 private:
  Figure8 ref_;
  std::uint32_t samples_;
  Indices<kN> indices_;
  FwController<L> ctrl_{};
  std::array<double, kN> home_{};
  std::uint32_t k_ = 0;
  std::uint32_t rejected_ = 0;
  volatile bool done_ = false;
  CountStats step_instr_{}, ref_instr_{};
};

}  // namespace snarc::fw
