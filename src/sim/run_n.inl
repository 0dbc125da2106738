// The simulator's joint-count dependent part: controllers, check and run loop for N joints.
// Included by the generated run_n<N>.cpp translation units (one per compiled joint count, see
// dispatch.hpp); SNARC_SIM_INSTANTIATE(N) instantiates the entry points of run_n.hpp.
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "dispatch.hpp"
#include "make_plant.hpp"
#include "run_n.hpp"
#include "sim_controllers.hpp"
#include "snarc/plant/encoder.hpp"
#include "snarc/plant/kinematics2.hpp"
#include "snarc/plant/pwm.hpp"
#include "snarc/sim/indices.hpp"
#include "snarc/sim/limits.hpp"
#include "snarc/sim/trajectory_limits.hpp"

namespace snarc::sim::detail {
namespace {

const char* type_name(ControllerType t) {
  switch (t) {
    case ControllerType::Snarc: return "snarc";
    case ControllerType::Pd: return "pd";
    case ControllerType::ComputedTorque: return "computed_torque";
  }
  return "?";
}

// Copies a per-joint vector into an array, or reports which field has the wrong size.
template <std::size_t N>
bool to_arr(const std::vector<double>& v, Arr<N>& a, const char* what, std::string& err) {
  if (v.size() != N) {
    err = detail::joint_msg(what, v.size(), N);
    return false;
  }
  for (std::size_t i = 0; i < N; ++i) a[i] = v[i];
  return true;
}

// Explains a refused certificate with its numbers.
template <std::size_t N, std::size_t L>
std::string certificate_message(const core::ControllerParams<double, N, L>& p, std::size_t joint,
                                const std::string& label) {
  const auto c = p.certificate();
  std::ostringstream o;
  if (!p.control_sat[joint].bounded()) {
    o << "control_sat of " << label << " is the identity: the output is not certified; set allow_uncertified: true to run it";
    return o.str();
  }
  const bool box = p.weight_set.kind == core::WeightSetKind::Box;
  o << "certified bound " << c.bound[joint] << " exceeds the actuator limit " << p.output_limit[joint] << " on "
    << label << " (feedback M = " << c.feedback[joint] << " + network " << c.network[joint] << " [w_bar "
    << p.weight_set.bound[joint] << (box ? " x sup||sigma||_1 " : " x sup||sigma||_2 ")
    << (box ? p.effective_sigma_sup1() : p.effective_sigma_sup()) << "] + robust alpha_bar " << c.robust[joint]
    << "); lower them or set allow_uncertified: true";
  return o.str();
}

// The paper's controller at the smallest network capacity that holds `count` centres.
template <std::size_t N, std::size_t L, class Ctl>
std::unique_ptr<detail::SimController<N>> make_snarc_l(const Scenario& s, const SnarcSpec& spec, const ReferenceFn<N>& ref,
                                                        const std::vector<double>& lim, std::string& err) {
  auto p = std::make_unique<core::ControllerParams<double, N, L>>();
  err = build_snarc_params<N, L>(spec, ref, lim, *p);
  if (!err.empty()) return nullptr;
  auto c = std::make_unique<detail::SnarcSim<N, L, Ctl>>(*p);
  if (!core::ok(c->status())) {
    if (c->status() == core::Status::CertificateExceedsLimit) {
      err = certificate_message(*p, c->joint(), joint_label(s, c->joint()));
    } else {
      std::ostringstream o;
      o << core::to_string(c->status()) << " (" << joint_label(s, c->joint()) << ")";
      err = o.str();
    }
    return nullptr;
  }
  return c;
}

template <std::size_t N>
std::unique_ptr<detail::SimController<N>> make_controller(const Scenario& s, const ControllerSpec& cs,
                                                          const ReferenceFn<N>& ref, std::string& err,
                                                          bool vector_step = false) {
  const std::vector<double> lim = detail::output_limits(s);
  Arr<N> limit{};
  for (std::size_t i = 0; i < N; ++i) limit[i] = lim[i];
  switch (cs.type) {
    case ControllerType::Snarc: {
      const std::size_t n = cs.snarc.network.count;
      std::unique_ptr<SimController<N>> c;
      const bool compiled = dispatch_network(n, [&](auto l) {
        constexpr std::size_t L = decltype(l)::value;
        if (vector_step) c = make_snarc_l<N, L, core::VectorController<double, N, L>>(s, cs.snarc, ref, lim, err);
        else c = make_snarc_l<N, L, core::Controller<double, N, L>>(s, cs.snarc, ref, lim, err);
      });
      if (!compiled) err = "network.count: " + std::to_string(n) + " is outside 1.." + std::to_string(max_network_size());
      return c;
    }
    case ControllerType::Pd: {
      Arr<N> kp{}, kd{};
      if (!to_arr<N>(cs.pd.Kp, kp, "Kp", err) || !to_arr<N>(cs.pd.Kd, kd, "Kd", err)) return nullptr;
      if (!(cs.pd.derivative_cutoff > 0)) {
        err = "derivative_cutoff: must be > 0";
        return nullptr;
      }
      return std::make_unique<detail::PdSim<N>>(kp, kd, cs.pd.derivative_cutoff, limit);
    }
    case ControllerType::ComputedTorque: {
      Arr<N> kp{}, kd{};
      if (!to_arr<N>(cs.ct.Kp, kp, "Kp", err) || !to_arr<N>(cs.ct.Kd, kd, "Kd", err)) return nullptr;
      return std::make_unique<detail::ComputedTorqueSim<N>>(kp, kd, limit);
    }
  }
  err = "unknown controller type";
  return nullptr;
}

}  // namespace

template <std::size_t N>
std::string check_n(const Scenario& s) {
  std::string err;
  if (auto plant = detail::make_plant<N>(s, err); !plant) return err;
  ReferenceFn<N> ref(s.trajectory, s.plant.arm, err);
  if (!err.empty()) return err;
  if (err = check_reference_limits<N>(s, ref); !err.empty()) return err;
  for (std::size_t i = 0; i < s.controllers.size(); ++i) {
    const auto& cs = s.controllers[i];
    if (!make_controller<N>(s, cs, ref, err)) return "controllers[" + std::to_string(i) + "] (" + cs.name + "): " + err;
  }
  return "";
}

template <std::size_t N>
RunResult run_n(const Scenario& s, std::size_t index, const RunOptions& opt) {
  std::string err;
  auto plant = detail::make_plant<N>(s, err);
  if (!plant) throw std::invalid_argument(err);
  ReferenceFn<N> ref(s.trajectory, s.plant.arm, err);
  if (!err.empty()) throw std::invalid_argument(err);
  if (err = check_reference_limits<N>(s, ref); !err.empty()) throw std::invalid_argument(err);
  const ControllerSpec& cs = s.controllers.at(index);
  auto ctl = make_controller<N>(s, cs, ref, err, opt.vector_step);
  if (!ctl) throw std::invalid_argument("controllers[" + std::to_string(index) + "] (" + cs.name + "): " + err);

  // Sensors and actuator models per joint.
  const std::vector<double> lim = detail::output_limits(s);
  std::array<plant::Encoder, N> enc{};
  std::array<plant::PwmParams, N> pwm{};
  for (std::size_t i = 0; i < N; ++i) {
    plant::EncoderParams ep = s.plant.joints[i].encoder;
    ep.seed = detail::joint_seed(s.seed, i, 1, ep.seed);
    enc[i] = plant::Encoder(ep);
    pwm[i].u_max = lim[i];
    pwm[i].bits = s.pwm_bits;
  }
  const bool quantize = s.plant.motors_enabled && s.pwm_bits > 0;

  // Initial state: at rest (or qd0) at q0, relative to q_d(0) by default.
  const Reference<N> r0 = ref(0.0);
  Arr<N> q0{}, qd0{};
  for (std::size_t i = 0; i < N; ++i) {
    const double dq = s.q0.empty() ? 0.0 : s.q0[i];
    q0[i] = s.q0_relative ? r0.q[i] + dq : dq;
    qd0[i] = s.qd0.empty() ? 0.0 : s.qd0[i];
  }
  plant->reset(q0, qd0);
  const std::uint64_t warnings_before = plant->warnings();
  Arr<N> q_meas{};
  for (std::size_t i = 0; i < N; ++i) q_meas[i] = enc[i].measure(plant->q()[i]);
  ctl->reset(q_meas, r0.qd);

  const double ts = s.sample_period;
  const auto samples = static_cast<std::size_t>(std::llround(s.duration / ts));
  IndexAccumulator acc(N, lim, s.duration - s.final_window, s.settle_time);
  RunResult res;
  res.controller = cs.name;
  res.type = type_name(cs.type);
  res.has_task = ref.planar();
  Series& sr = res.series;
  sr.joints = N;
  sr.has_task = res.has_task;
  if (opt.record_series) {
    for (auto* v : {&sr.q, &sr.q_d, &sr.e, &sr.q_meas, &sr.q_hat, &sr.q_hat_dot, &sr.u_cmd, &sr.u_applied, &sr.w_norm})
      v->reserve(samples * N);
    sr.t.reserve(samples);
    sr.alpha.reserve(samples);
  }
  double task_se2 = 0, task_max = 0, task_final = 0;
  detail::Internals<N> in;
  Arr<N> u{}, u_app{}, e{};
  const std::size_t progress_every = std::max<std::size_t>(1, samples / 100);
  if (opt.sink != nullptr) {
    SeriesLayout lay;
    lay.controller_index = index;
    lay.controller = cs.name;
    lay.joints = N;
    lay.has_task = res.has_task;
    lay.samples = samples;
    lay.final_start = std::min(samples, static_cast<std::size_t>(std::max(0.0, std::ceil((s.duration - s.final_window) / ts - 1e-9))));
    lay.sample_period = ts;
    opt.sink->begin(lay);
  }

  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * ts;
    // A stop request ends the run at this sample boundary.
    if (opt.stop != nullptr && opt.stop->load(std::memory_order_relaxed)) {
      res.completed = false;
      res.interrupted = true;
      res.error = "interrupted at t = " + std::to_string(t) + " s";
      break;
    }
    // Measure: the encoder's quantized angle is all the controller sees of the plant.
    for (std::size_t i = 0; i < N; ++i) q_meas[i] = enc[i].measure(plant->q()[i]);
    // Control.
    const Reference<N> r = ref(t);
    ctl->step(t, ts, q_meas, r, *plant, u);
    // Actuate: limit and PWM quantization.
    for (std::size_t i = 0; i < N; ++i) {
      const double ui = std::isfinite(u[i]) ? std::fmax(-lim[i], std::fmin(lim[i], u[i])) : 0.0;
      u_app[i] = quantize ? plant::pwm_quantize(pwm[i], ui).voltage : ui;
      e[i] = plant->q()[i] - r.q[i];
    }
    ctl->internals(in);
    std::array<double, 4 * N> terms{};
    for (std::size_t i = 0; i < N; ++i)
      terms[4 * i] = in.u_feedback[i], terms[4 * i + 1] = in.u_network[i], terms[4 * i + 2] = in.u_robust[i],
                terms[4 * i + 3] = in.r_hat[i];
    acc.add(t, e.data(), u.data(), u_app.data(), in.has_terms ? terms.data() : nullptr);
    // Task space (planar arms).
    std::array<double, 2> p{}, pdes{};
    if (res.has_task) {
      p = plant::fk2(s.plant.arm.l1, s.plant.arm.l2, {plant->q()[0], plant->q()[1]});
      pdes = ref.task_position(t);
      const double d = std::hypot(p[0] - pdes[0], p[1] - pdes[1]) * 1e3;
      task_se2 += d * d;
      task_max = std::fmax(task_max, d);
      if (t >= s.duration - s.final_window) task_final = std::fmax(task_final, d);
    }
    // Track the adaptive estimates of the paper's controller (every sample, recorded or not).
    if (cs.type == ControllerType::Snarc) {
      if (res.w_norm_max.empty()) res.w_norm_max.assign(N, 0.0);
      for (std::size_t i = 0; i < N; ++i) {
        res.w_norm_max[i] = std::fmax(res.w_norm_max[i], in.w_norm[i]);
        if (!std::isfinite(in.w_norm[i]) || !std::isfinite(in.q_hat[i]) || !std::isfinite(in.q_hat_dot[i]))
          res.estimates_finite = false;
      }
      res.alpha_max = std::fmax(res.alpha_max, in.alpha);
      if (!std::isfinite(in.alpha)) res.estimates_finite = false;
    }
    // Record.
    if (opt.record_series) {
      sr.t.push_back(t);
      for (std::size_t i = 0; i < N; ++i) {
        sr.q.push_back(plant->q()[i]);
        sr.q_d.push_back(r.q[i]);
        sr.e.push_back(e[i]);
        sr.q_meas.push_back(q_meas[i]);
        sr.q_hat.push_back(in.q_hat[i]);
        sr.q_hat_dot.push_back(in.q_hat_dot[i]);
        sr.u_cmd.push_back(u[i]);
        sr.u_applied.push_back(u_app[i]);
        sr.w_norm.push_back(in.w_norm[i]);
      }
      sr.alpha.push_back(in.alpha);
      if (res.has_task) {
        sr.p.insert(sr.p.end(), p.begin(), p.end());
        sr.p_d.insert(sr.p_d.end(), pdes.begin(), pdes.end());
      }
    }
    // Stream: the sink gets the same sample (written to disk, decimated) as it is produced.
    if (opt.sink != nullptr) {
      const Arr<N> q_now = plant->q();
      SampleRow row;
      row.k = k;
      row.t = t;
      row.q = q_now.data(), row.q_d = r.q.data(), row.e = e.data(), row.q_meas = q_meas.data();
      row.q_hat = in.q_hat.data(), row.q_hat_dot = in.q_hat_dot.data();
      row.u_cmd = u.data(), row.u_applied = u_app.data(), row.w_norm = in.w_norm.data();
      row.alpha = in.alpha;
      if (res.has_task) row.p = p.data(), row.p_d = pdes.data();
      opt.sink->row(row);
    }
    // Integrate over the sample with the command held.
    plant->advance(t, ts, u_app);
    // A plant that could not integrate keeps its old state: that is a failed run, not a frozen arm.
    if (const char* why = plant->last_failure()) {
      std::ostringstream o;
      o << "the plant could not integrate the sample at t = " << t << " s: " << why
        << " (a part too stiff for timing.plant_step " << s.plant.h_int << " s, or values too large)";
      res.completed = false;
      res.plant_failed = true;
      res.error = o.str();
      break;
    }
    res.t_end = t + ts;
    // Divergence: a non-finite state or one beyond physical bounds stops the run.
    for (std::size_t i = 0; i < N; ++i) {
      const double qi = plant->q()[i], vi = plant->qd()[i];
      if (!std::isfinite(qi) || !std::isfinite(vi) || std::fabs(vi) > s.divergence_velocity) {
        std::ostringstream o;
        o << "diverged at t = " << res.t_end << " s: " << joint_label(s, i) << " q = " << qi << " rad, qd = " << vi
          << " rad/s (limit |qd| <= " << s.divergence_velocity << ")";
        res.completed = false;
        res.error = o.str();
        break;
      }
    }
    if (!res.completed) break;
    if (opt.progress && k % progress_every == 0) opt.progress(static_cast<double>(k) / static_cast<double>(samples));
  }
  if (opt.progress) opt.progress(1.0);

  res.joints = acc.result();
  if (res.has_task && acc.samples() > 0) {
    res.task_rms_mm = std::sqrt(task_se2 / static_cast<double>(acc.samples()));
    res.task_max_mm = task_max;
    res.task_final_max_mm = task_final;
  }
  res.certified = ctl->certified();
  res.certified_bound = ctl->certified_bound();
  res.clamp_count = ctl->clamp_count();
  res.rejected_samples = ctl->rejected();
  res.plant_warnings = plant->warnings() - warnings_before;
  res.samples = acc.samples();
  res.final_samples = acc.final_samples();
  res.verdict = run_verdict(s, res, res.warning);
  res.failed = !res.completed || !res.verdict.empty();
  if (opt.sink != nullptr) opt.sink->end(res);
  return res;
}


template <std::size_t N>
std::string reference_n(const Scenario& s, double t, std::vector<double>& q, std::vector<double>& qd,
                        std::vector<double>& qdd) {
  std::string err;
  const ReferenceFn<N> ref(s.trajectory, s.plant.arm, err);
  if (!err.empty()) return err;
  const Reference<N> r = ref(t);
  q.assign(r.q.begin(), r.q.end());
  qd.assign(r.qd.begin(), r.qd.end());
  qdd.assign(r.qdd.begin(), r.qdd.end());
  return "";
}

template <std::size_t N>
std::string network_sigma_sup_n(const Scenario& s, std::size_t index, double& out) {
  std::string err;
  const ReferenceFn<N> ref(s.trajectory, s.plant.arm, err);
  if (!err.empty()) return err;
  const SnarcSpec& spec = s.controllers.at(index).snarc;
  const std::vector<double> lim = output_limits(s);
  const bool compiled = dispatch_network(spec.network.count, [&](auto l) {
    auto p = std::make_unique<core::ControllerParams<double, N, decltype(l)::value>>();
    err = build_snarc_params<N, decltype(l)::value>(spec, ref, lim, *p);
    out = spec.weight_set == core::WeightSetKind::Box ? p->effective_sigma_sup1() : p->effective_sigma_sup();
  });
  if (!compiled) return "network.count: outside 1.." + std::to_string(max_network_size());
  return err;
}

}  // namespace snarc::sim::detail

#define SNARC_SIM_INSTANTIATE(N)                                                                            \
  template std::string snarc::sim::detail::check_n<N>(const snarc::sim::Scenario&);                        \
  template snarc::sim::RunResult snarc::sim::detail::run_n<N>(const snarc::sim::Scenario&, std::size_t,    \
                                                              const snarc::sim::RunOptions&);              \
  template std::string snarc::sim::detail::reference_n<N>(const snarc::sim::Scenario&, double,             \
                                                          std::vector<double>&, std::vector<double>&,      \
                                                          std::vector<double>&);                           \
  template std::string snarc::sim::detail::network_sigma_sup_n<N>(const snarc::sim::Scenario&, std::size_t, double&);
