// The host side of processor-in-the-loop (include/snarc/pil/host.hpp).
#include "snarc/pil/host.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "make_plant.hpp"
#include "snarc/core/fast/controller.hpp"
#include "snarc/pil/link.hpp"
#include "snarc/pil/protocol.hpp"
#include "snarc/sim/indices.hpp"
#include "snarc/sim/reference.hpp"
#include "snarc/sim/snarc_builder.hpp"

namespace snarc::pil {
namespace {

// The board image's controller: the fast variant at ell = 32, 13-bit PWM on 24 V, 1 kHz
// (firmware/src/main_pil.cpp, hw_config.hpp).
constexpr std::size_t kN = 2, kL = 32;
constexpr int kBoardPwmBits = 13;
constexpr std::int16_t kBoardMaxCount = 4095;
constexpr double kBoardVolts = 24.0, kBoardTs = 1e-3;
using HostController = core::fast::Controller<kN, kL>;

// The double parameters rounded to float, field by field (as the firmware's generated header).
template <class T, std::size_t M>
void round_vec(const core::Vec<double, M>& d, core::Vec<T, M>& f) {
  for (std::size_t i = 0; i < M; ++i) f[i] = static_cast<T>(d[i]);
}
void to_float(const core::ControllerParams<double, kN, kL>& d, core::ControllerParams<float, kN, kL>& f) {
  for (std::size_t i = 0; i < kN; ++i) {
    f.error_sat[i] = {d.error_sat[i].kind, static_cast<float>(d.error_sat[i].M), static_cast<float>(d.error_sat[i].L)};
    f.control_sat[i] = {d.control_sat[i].kind, static_cast<float>(d.control_sat[i].M), static_cast<float>(d.control_sat[i].L)};
    for (std::size_t j = 0; j < kN; ++j) f.K1[i][j] = static_cast<float>(d.K1[i][j]);
  }
  round_vec(d.Lambda, f.Lambda);
  round_vec(d.kd, f.kd);
  round_vec(d.Gamma_W, f.Gamma_W);
  round_vec(d.output_limit, f.output_limit);
  f.gamma_alpha = static_cast<float>(d.gamma_alpha);
  f.gamma_d = {static_cast<float>(d.gamma_d.gamma0), static_cast<float>(d.gamma_d.gamma_inf), static_cast<float>(d.gamma_d.tau)};
  f.nu = static_cast<float>(d.nu);
  f.network.count = d.network.count;
  round_vec(d.network.offset, f.network.offset);
  round_vec(d.network.gain, f.network.gain);
  for (std::size_t k = 0; k < kL; ++k) round_vec(d.network.centre[k], f.network.centre[k]);
  round_vec(d.network.width, f.network.width);
  f.weight_set.kind = d.weight_set.kind;
  round_vec(d.weight_set.bound, f.weight_set.bound);
  f.alpha_bar = static_cast<float>(d.alpha_bar);
  f.alpha0 = static_cast<float>(d.alpha0);
  f.observer_start = d.observer_start;
  f.sigma_sup = static_cast<float>(d.sigma_sup);
  f.sigma_sup1 = static_cast<float>(d.sigma_sup1);
  f.allow_uncertified = d.allow_uncertified;
  f.safety.input_limit = static_cast<float>(d.safety.input_limit);
  f.safety.jump_limit = static_cast<float>(d.safety.jump_limit);
  f.safety.max_sample_period = static_cast<float>(d.safety.max_sample_period);
  f.safety.hold_limit = d.safety.hold_limit;
}

// What the scenario must be for the board image; throws std::invalid_argument naming the field.
std::size_t check_scenario(const sim::Scenario& s, const HostOptions& o) {
  auto bad = [](const std::string& m) { throw std::invalid_argument("pil: " + m); };
  if (s.joints() != kN) bad("plant.joints: " + std::to_string(s.joints()) + " joints; the board image drives 2");
  if (s.plant.kind == sim::PlantKind::Mujoco) bad("plant.kind: mujoco; the PIL host runs the analytic arms only");
  if (!s.plant.motors_enabled) bad("plant.motors: off; the board commands voltages (motors on)");
  if (s.pwm_bits != kBoardPwmBits) bad("plant.pwm_bits: " + std::to_string(s.pwm_bits) + "; the board's PWM has 13 bits");
  for (std::size_t i = 0; i < kN; ++i)
    if (s.plant.joints[i].motor.u_max != kBoardVolts)
      bad("plant.joints[" + std::to_string(i) + "].motor.u_max: the board's supply is 24 V");
  if (std::fabs(s.sample_period - kBoardTs) > 1e-15) bad("timing.sample_period: the board image samples at 1 ms");
  std::size_t idx = s.controllers.size();
  for (std::size_t i = 0; i < s.controllers.size(); ++i)
    if (s.controllers[i].type == sim::ControllerType::Snarc && (o.controller.empty() || s.controllers[i].name == o.controller)) {
      idx = i;
      break;
    }
  if (idx == s.controllers.size())
    bad(o.controller.empty() ? std::string("controllers: no snarc controller in the scenario")
                             : "--controller " + o.controller + ": no snarc controller of that name in the scenario");
  if (s.controllers[idx].snarc.network.count > kL)
    bad("controllers[" + std::to_string(idx) + "].network.count: the board image has 32 centres at most");
  const double dur = o.duration > 0 ? o.duration : s.duration;
  if (!(dur >= kBoardTs && dur <= 4000.0)) bad("--duration: must be in [0.001, 4000] s (32-bit microseconds)");
  return idx;
}

// Fault injection: changes the middle byte of a frame, keeping it non-zero (a zero would split
// the frame in two instead of corrupting it).
void corrupt_byte(std::uint8_t* f, std::size_t n) {
  if (n > 0) f[n / 2] = static_cast<std::uint8_t>(f[n / 2] == 1 ? 3 : f[n / 2] ^ 1u);
}

// One answer for sample `seq`, or why there is none.
enum class Answer { Got, Timeout, Bad, Refused };

class Exchange {
 public:
  Exchange(SerialLink& link, const HostOptions& o, HostReport& rep) : link_(link), o_(o), rep_(rep) {}

  // Reads until an answer to `seq` (or a bad frame, or the deadline). `corrupt` changes one byte
  // of the first complete frame before it is decoded (fault injection).
  Answer await(std::uint32_t seq, bool corrupt, Command& c) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(o_.timeout_ms);
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
      std::uint8_t b = 0;
      if (left < 0 || !link_.read(b, static_cast<int>(left))) {
        ++rep_.timeouts;
        return Answer::Timeout;
      }
      if (!reader_.push(b, framing_)) continue;
      std::uint8_t f[kMaxEncoded];
      const std::size_t n = reader_.size();
      for (std::size_t i = 0; i < n; ++i) f[i] = reader_.frame()[i];
      if (corrupt) corrupt_byte(f, n);
      corrupt = false;
      const RxError e = decode(f, n, c);
      if (e == RxError::Crc) ++rep_.rx_crc;
      if (e == RxError::Framing) ++rep_.rx_framing;
      if (e != RxError::Ok && e != RxError::Crc && e != RxError::Framing) ++rep_.rx_other;
      if (e != RxError::Ok) return Answer::Bad;
      const auto ahead = static_cast<std::int32_t>(c.seq - seq);
      if (ahead < 0) {  // an earlier sample's answer (a late original or a resend): dropped
        ++rep_.stale;
        continue;
      }
      if (ahead > 0) {
        ++rep_.rx_other;
        return Answer::Bad;
      }
      rep_.board_errors = c.errors;
      if ((c.status & kStatusStopped) != 0) rep_.board_stopped = true;
      if ((c.status & kStatusBadFrame) != 0) {
        ++rep_.board_refused;
        return Answer::Refused;
      }
      return Answer::Got;
    }
  }

  // Sends frame `f` (n bytes) and waits for the answer to `seq`, retransmitting after a timeout,
  // a bad answer or a refusal. True with `c` on success; false with `why`.
  template <class Frame>
  bool transact(const Frame& frame, std::uint32_t seq, Command& c, std::string& why) {
    std::uint8_t buf[kMaxEncoded];
    const std::size_t n = encode(frame, buf);
    for (int attempt = 0; attempt <= o_.retries; ++attempt) {
      if (attempt > 0) ++rep_.retransmissions;
      const bool first = attempt == 0;
      if (first && o_.drop_tx.count(seq) != 0) {
        // not sent: the board never sees it
      } else if (first && o_.corrupt_tx.count(seq) != 0) {
        std::uint8_t g[kMaxEncoded];
        for (std::size_t i = 0; i < n; ++i) g[i] = buf[i];
        corrupt_byte(g, n);
        link_.write(g, n);
      } else {
        link_.write(buf, n);
      }
      const Answer a = await(seq, first && o_.corrupt_rx.count(seq) != 0, c);
      if (a == Answer::Got) return true;
      if (rep_.board_stopped) {
        why = "the board stopped its outputs after " + std::to_string(rep_.board_errors) +
              " bad frames (it stops at " + std::to_string(kStopAfterBadFrames) + ")";
        return false;
      }
    }
    std::ostringstream w;
    w << "no valid answer from the board for sample " << seq << " after " << o_.retries + 1 << " tries of "
      << o_.timeout_ms << " ms: the board stopped answering or the line is down";
    why = w.str();
    return false;
  }

 private:
  SerialLink& link_;
  const HostOptions& o_;
  HostReport& rep_;
  FrameReader reader_;
  RxStats framing_;
};

}  // namespace

int run_host(const sim::Scenario& s, const HostOptions& o, HostReport& rep, std::ostream& out, std::ostream& err) {
  const std::size_t idx = check_scenario(s, o);
  const sim::ControllerSpec& cs = s.controllers[idx];
  std::string e;
  auto plant = sim::detail::make_plant<kN>(s, e);
  if (!plant) throw std::invalid_argument("pil: " + e);
  const sim::ReferenceFn<kN> ref(s.trajectory, s.plant.arm, e);
  if (!e.empty()) throw std::invalid_argument("pil: " + e);
  // The host's copy of the board's controller.
  auto pd = std::make_unique<core::ControllerParams<double, kN, kL>>();
  const std::vector<double> lim = sim::detail::output_limits(s);
  if (e = sim::build_snarc_params<kN, kL>(cs.snarc, ref, lim, *pd); !e.empty())
    throw std::invalid_argument("pil: controllers[" + std::to_string(idx) + "] (" + cs.name + "): " + e);
  auto pf = std::make_unique<core::ControllerParams<float, kN, kL>>();
  to_float(*pd, *pf);
  auto host = std::make_unique<HostController>();
  if (const core::Status st = host->configure(*pf); !core::ok(st))
    throw std::invalid_argument(std::string("pil: the controller's float parameters are refused: ") + core::to_string(st));
  // Encoders as the simulator's (same seeds).
  std::array<plant::Encoder, kN> enc{};
  for (std::size_t i = 0; i < kN; ++i) {
    plant::EncoderParams ep = s.plant.joints[i].encoder;
    ep.seed = sim::detail::joint_seed(s.seed, i, 1, ep.seed);
    enc[i] = plant::Encoder(ep);
  }
  const sim::Reference<kN> r0 = ref(0.0);
  std::array<double, kN> q0{}, qd0{};
  for (std::size_t i = 0; i < kN; ++i) {
    const double dq = s.q0.empty() ? 0.0 : s.q0[i];
    q0[i] = s.q0_relative ? r0.q[i] + dq : dq;
    qd0[i] = s.qd0.empty() ? 0.0 : s.qd0[i];
  }
  plant->reset(q0, qd0);
  const double duration = o.duration > 0 ? o.duration : s.duration;
  const double window = std::fmin(s.final_window, duration);
  const auto samples = static_cast<std::uint32_t>(std::llround(duration / s.sample_period));
  sim::IndexAccumulator acc(kN, lim, duration - window, s.settle_time);

  SerialLink link(o.port, o.baud);
  Exchange ex(link, o, rep);
  out << "pil: port " << o.port << " (" << link.kind() << "), scenario " << s.name << ", controller " << cs.name
      << " (fast fixed-point, ell = 32, float), " << samples << " samples\n";
  double cost_sum = 0;
  std::string why;
  for (std::uint32_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * s.sample_period;
    const sim::Reference<kN> r = ref(t);
    Measurement m;
    m.seq = k;
    m.time_us = static_cast<std::uint32_t>(std::llround(t * 1e6));
    core::Vec<float, kN> q{}, qr{}, qdr{}, qddr{}, u{};
    for (std::size_t i = 0; i < kN; ++i) {
      m.q[i] = q[i] = static_cast<float>(enc[i].measure(plant->q()[i]));
      m.q_d[i] = qr[i] = static_cast<float>(r.q[i]);
      m.qd_d[i] = qdr[i] = static_cast<float>(r.qd[i]);
      m.qdd_d[i] = qddr[i] = static_cast<float>(r.qdd[i]);
    }
    Command c;
    if (!ex.transact(m, k, c, why)) break;
    // The host's step on the same inputs.
    if (k == 0) host->reset(q);
    const core::Status hs = host->step(seconds(m.time_us), static_cast<float>(s.sample_period), q, qr, qdr, qddr, u);
    if ((c.status & kStatusRejected) != 0) ++rep.rejected;
    if (!core::ok(hs) != ((c.status & kStatusRejected) != 0)) {
      why = "sample " + std::to_string(k) + ": the board and the host controller disagree on rejecting the sample";
      break;
    }
    bool duty_differs = false;
    double u_cmd[kN], u_app[kN], err_q[kN];
    for (std::size_t i = 0; i < kN; ++i) {
      rep.max_du = std::fmax(rep.max_du, std::fabs(static_cast<double>(c.u[i]) - static_cast<double>(u[i])));
      if (!std::isfinite(c.u[i])) rep.max_du = HUGE_VAL;
      duty_differs = duty_differs || duty_of(u[i], kBoardVolts, kBoardMaxCount) != c.duty[i];
      u_cmd[i] = static_cast<double>(c.u[i]);
      u_app[i] = static_cast<double>(c.duty[i]) * kBoardVolts / kBoardMaxCount;  // the H-bridge
      err_q[i] = plant->q()[i] - r.q[i];
    }
    if (duty_differs) ++rep.duty_mismatches;
    rep.cost_in_instructions = (c.status & kStatusCostInstructions) != 0;
    rep.cost_max = c.step_cycles > rep.cost_max ? c.step_cycles : rep.cost_max;
    cost_sum += c.step_cycles;
    acc.add(t, err_q, u_cmd, u_app);
    plant->advance(t, s.sample_period, {u_app[0], u_app[1]});
    if (const char* pf_why = plant->last_failure()) {
      why = std::string("the plant could not integrate sample ") + std::to_string(k) + ": " + pf_why;
      break;
    }
    rep.samples = k + 1;
  }
  // End of run: the board zeroes its outputs and says so.
  bool stopped_ok = false;
  if (why.empty() && !rep.board_stopped) {
    Command c;
    Stop st;
    st.seq = samples;
    stopped_ok = ex.transact(st, samples, c, why);
    // A stop frame's answer carries kStatusStopped by design: not a fault.
    rep.board_stopped = false;
    if (stopped_ok && (c.status & kStatusStopped) == 0) {
      why = "the board did not confirm the stop";
      stopped_ok = false;
    }
  }
  // A failed run still tells the board to zero its outputs and end (best effort, not awaited).
  if (!why.empty()) {
    std::uint8_t buf[kMaxEncoded];
    Stop st;
    st.seq = rep.samples;
    try {
      link.write(buf, encode(st, buf));
      Command c;
      (void)ex.await(st.seq, false, c);  // its answer, so that the frame is not cut off by closing
    } catch (const std::runtime_error&) {
      // the line is gone: nothing more to tell
    }
  }
  rep.cost_mean = rep.samples ? cost_sum / rep.samples : 0.0;
  for (const auto& j : acc.result()) {
    rep.rms_e.push_back(j.rms_e);
    rep.rms_u.push_back(j.rms_u);
    rep.e_M.push_back(j.e_M);
    rep.e_f.push_back(j.e_f);
  }
  // The report, one "key: values" line each.
  const char* unit = rep.cost_in_instructions ? "instructions" : "cycles";
  out << "pil.samples: " << rep.samples << " of " << samples << "\n";
  out << "pil.max_du_V: " << rep.max_du << " tolerance " << o.tolerance << "\n";
  out << "pil.duty_mismatches: " << rep.duty_mismatches << "\n";
  out << "pil.board_step_" << unit << ": mean " << rep.cost_mean << " max " << rep.cost_max << "\n";
  out << "pil.faults: timeouts " << rep.timeouts << " crc " << rep.rx_crc << " framing " << rep.rx_framing << " other "
      << rep.rx_other << " stale " << rep.stale << " board_refused " << rep.board_refused << " retransmissions "
      << rep.retransmissions << "\n";
  out << "pil.board_errors: " << rep.board_errors << "\n";
  out << "pil.rejected: " << rep.rejected << "\n";
  auto line = [&](const char* name, const std::vector<double>& v) {
    out << "pil." << name << ":";
    for (double x : v) out << " " << x;
    out << "\n";
  };
  out.precision(9);
  line("rms_e_rad", rep.rms_e);
  line("rms_u_V", rep.rms_u);
  line("e_M_rad", rep.e_M);
  line("e_f_rad", rep.e_f);
  if (!why.empty()) {
    err << "error: pil: " << why << "\n";
    out << "pil: FAILED\n";
    return 1;
  }
  if (!(rep.max_du <= o.tolerance)) {
    err << "error: pil: the board's u differs from the host controller's by " << rep.max_du << " V (tolerance "
        << o.tolerance << " V)\n";
    out << "pil: FAILED\n";
    return 1;
  }
  out << "pil: ok\n";
  return 0;
}

}  // namespace snarc::pil
