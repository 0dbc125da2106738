// The host side of processor-in-the-loop (`snarc pil`): the scenario's plant, encoders and PWM
// run here; the controller runs on the board, one protocol exchange per sample
// (include/snarc/pil/protocol.hpp). The same fixed-point controller (core::fast, float
// parameters, ell = 32: the board image's) runs here on the same inputs, and its output is
// compared with the board's sample by sample. Lost, corrupted and refused frames are detected,
// counted and retransmitted; a board that does not answer within the timeout ends the run with
// an error.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <set>
#include <string>
#include <vector>

#include "snarc/sim/scenario.hpp"

namespace snarc::pil {

struct HostOptions {
  std::string port;             ///< serial device, pty or Unix socket
  int baud = 250000;            ///< ttys only
  int timeout_ms = 500;         ///< per answer; then a retransmission
  int retries = 3;              ///< retransmissions per sample before giving up
  double duration = 0.0;        ///< s; 0 = the scenario's timing.duration
  std::string controller;       ///< the scenario's snarc controller; "" = the first
  double tolerance = 1e-4;      ///< max |u_board - u_host| allowed, V
  // Fault injection (tests): sample numbers whose first transmission is corrupted (one byte
  // changed), not sent at all, or whose first answer is corrupted on receipt.
  std::set<std::uint32_t> corrupt_tx, drop_tx, corrupt_rx;
};

/// What a run measured.
struct HostReport {
  std::uint32_t samples = 0;           ///< samples completed
  double max_du = 0.0;                 ///< max over samples and joints of |u_board - u_host|, V
  std::uint32_t duty_mismatches = 0;   ///< samples whose duties differ (board vs host)
  std::uint32_t timeouts = 0;          ///< answers not received in time
  std::uint32_t rx_crc = 0, rx_framing = 0, rx_other = 0;  ///< bad answers, by class
  std::uint32_t stale = 0;             ///< answers to an earlier sample (late or repeated), dropped
  std::uint32_t board_refused = 0;     ///< answers with kStatusBadFrame (the board saw a bad frame)
  std::uint32_t board_errors = 0;      ///< the board's own bad-frame count, from its last answer
  std::uint32_t retransmissions = 0;
  std::uint32_t rejected = 0;          ///< samples the board's controller rejected
  bool board_stopped = false;          ///< the board zeroed its outputs (kStatusStopped)
  bool cost_in_instructions = false;   ///< step cost unit: instructions (QEMU) or cycles (Due)
  double cost_mean = 0.0;
  std::uint32_t cost_max = 0;
  std::vector<double> rms_e, rms_u, e_M, e_f;  ///< per joint, rad and V
};

/// Runs the scenario's controller `o.controller` on the board at `o.port`. Writes a progress
/// line and the report to `out`. Returns 0 when every sample completed, the board answered and
/// max_du <= tolerance; 1 otherwise (why on `err`). Throws std::invalid_argument for a scenario
/// the PIL cannot run (message names the field) and std::runtime_error for the line.
int run_host(const sim::Scenario& s, const HostOptions& o, HostReport& rep, std::ostream& out, std::ostream& err);

}  // namespace snarc::pil
