// The MCU side of the processor-in-the-loop protocol (include/snarc/pil/protocol.hpp): one
// received frame in, one answer out. No hardware access: the caller moves the bytes
// (pil_uart.hpp), times the step (`Timer`) and drives the outputs.
//
// Rules (docs/embedded.md, "Processor in the loop"):
// - the first measurement must carry sequence number 0 (the controller is reset with its q);
//   each further one the next number. The answer repeats the number.
// - a measurement with the number just answered is a retransmission (the host lost or refused
//   the answer): the stored answer is sent again, the controller does not step twice.
// - a frame that does not decode, fails its CRC or version, has the wrong type, or a number
//   that is neither the next nor a repeat, is a bad frame: counted by class, answered with
//   kStatusBadFrame (sequence number: the one expected), not used. At the kStopAfterBadFrames-th
//   the MCU zeroes its outputs for good: every later answer carries kStatusStopped and duty 0.
// - a stop frame ends the run: outputs 0, answer kStatusStopped, finished() true.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"
#include "snarc/pil/protocol.hpp"

namespace snarc::fw {

/// C: the controller (configured by the caller); Timer: callable `std::uint32_t(F&)` that runs
/// F and returns its cost; extra status bits (e.g. kStatusCostInstructions) set in every answer.
template <class C, class Timer>
class PilSession {
 public:
  PilSession(C& ctrl, Timer timer, double u_max, std::int16_t max_count, std::uint16_t extra_status)
      : ctrl_(ctrl), timer_(timer), u_max_(u_max), max_count_(max_count), extra_(extra_status) {}

  /// Handles frame `f` (`n` COBS bytes, without the 0x00); writes the answer into `out`
  /// (>= pil::kMaxEncoded bytes) and returns its length.
  std::size_t on_frame(const std::uint8_t* f, std::size_t n, std::uint8_t* out) {
    if (pil::frame_type(f, n) == pil::kTypeStop) {
      pil::Stop s;
      if (pil::decode(f, n, s) == pil::RxError::Ok) {
        ++stats_.ok;
        stopped_ = finished_ = true;
        return answer(s.seq, pil::kStatusStopped, out);
      }
    }
    pil::Measurement m;
    if (const pil::RxError e = pil::decode(f, n, m); e != pil::RxError::Ok) return bad(e, expected(), out);
    if (stopped_) return answer(m.seq, pil::kStatusStopped, out);
    if (started_ && m.seq == last_seq_) {
      ++resent_;
      std::memcpy(out, last_, last_n_);
      return last_n_;
    }
    if (m.seq != expected())
      return bad(static_cast<std::int32_t>(m.seq - expected()) > 0 ? pil::RxError::Gap : pil::RxError::OutOfOrder,
                 expected(), out);
    ++stats_.ok;
    // One controller step on the host's measurement and reference.
    core::Vec<float, 2> q{}, qd{}, qdv{}, qdd{}, u{};
    for (std::size_t i = 0; i < 2; ++i) q[i] = m.q[i], qd[i] = m.q_d[i], qdv[i] = m.qd_d[i], qdd[i] = m.qdd_d[i];
    if (m.seq == 0) ctrl_.reset(q);
    core::Status st = core::Status::Ok;
    const float t = pil::seconds(m.time_us), ts = kTs;
    auto step = [&] { st = ctrl_.step(t, ts, q, qd, qdv, qdd, u); };
    cost_ = timer_(step);
    for (std::size_t i = 0; i < 2; ++i) {
      u_[i] = u[i];
      duty_[i] = pil::duty_of(u[i], u_max_, max_count_);
    }
    if (!core::ok(st)) ++rejected_;
    started_ = true;
    last_seq_ = m.seq;
    last_n_ = answer(m.seq, core::ok(st) ? pil::kStatusOk : pil::kStatusRejected, last_);
    std::memcpy(out, last_, last_n_);
    return last_n_;
  }

  /// The duties to apply now (0 once stopped).
  const std::int16_t* duty() const { return duty_; }
  bool stopped() const { return stopped_; }
  bool finished() const { return finished_; }
  const pil::RxStats& stats() const { return stats_; }
  std::uint32_t bad_frames() const { return bad_; }
  std::uint32_t resent() const { return resent_; }
  std::uint32_t rejected() const { return rejected_; }
  std::uint32_t last_cost() const { return cost_; }

  /// Sample period the controller is stepped with, s.
  static constexpr float kTs = 0.001f;

 private:
  std::uint32_t expected() const { return started_ ? last_seq_ + 1u : 0u; }

  std::size_t bad(pil::RxError e, std::uint32_t seq, std::uint8_t* out) {
    stats_.count(e);
    if (++bad_ >= pil::kStopAfterBadFrames) stopped_ = true;
    return answer(seq, static_cast<std::uint16_t>(pil::kStatusBadFrame | (stopped_ ? pil::kStatusStopped : 0)), out);
  }

  std::size_t answer(std::uint32_t seq, std::uint16_t status, std::uint8_t* out) {
    if (stopped_) duty_[0] = duty_[1] = 0, u_[0] = u_[1] = 0.0f;
    pil::Command c;
    c.seq = seq;
    c.duty[0] = duty_[0];
    c.duty[1] = duty_[1];
    c.u[0] = u_[0];
    c.u[1] = u_[1];
    c.status = static_cast<std::uint16_t>(status | extra_);
    c.step_cycles = cost_;
    c.errors = static_cast<std::uint16_t>(bad_ > 0xFFFFu ? 0xFFFFu : bad_);
    return pil::encode(c, out);
  }

  C& ctrl_;
  Timer timer_;
  double u_max_;
  std::int16_t max_count_;
  std::uint16_t extra_;
  bool started_ = false, stopped_ = false, finished_ = false;
  std::uint32_t last_seq_ = 0, bad_ = 0, resent_ = 0, rejected_ = 0, cost_ = 0;
  std::int16_t duty_[2] = {0, 0};
  float u_[2] = {0.0f, 0.0f};
  std::uint8_t last_[pil::kMaxEncoded] = {};
  std::size_t last_n_ = 0;
  pil::RxStats stats_{};
};

}  // namespace snarc::fw
