// Writes the firmware's scenario header (see fw_params_gen.hpp). Every number is printed with
// 17 significant digits and converted to the firmware's Scalar at compile time, so the float
// firmware holds the double host value rounded once to float.
#include "fw_params_gen.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "snarc/core/controller_params.hpp"
#include "snarc/sim/reference.hpp"
#include "snarc/sim/snarc_builder.hpp"

namespace snarc::fw::gen {
namespace {

std::string num(double v) {
  if (v == 0.0) return "0.0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
// A Scalar literal: S(<double>), converted at compile time.
std::string sc(double v) { return "S(" + num(v) + ")"; }

const char* sat_kind(core::SaturationKind k) {
  switch (k) {
    case core::SaturationKind::Identity: return "::snarc::core::SaturationKind::Identity";
    case core::SaturationKind::Tanh: return "::snarc::core::SaturationKind::Tanh";
    case core::SaturationKind::LinearTanh: return "::snarc::core::SaturationKind::LinearTanh";
  }
  return "?";
}
const char* ws_kind(core::WeightSetKind k) {
  switch (k) {
    case core::WeightSetKind::RowBall: return "::snarc::core::WeightSetKind::RowBall";
    case core::WeightSetKind::Box: return "::snarc::core::WeightSetKind::Box";
    case core::WeightSetKind::Frobenius: return "::snarc::core::WeightSetKind::Frobenius";
  }
  return "?";
}
const char* friction_model(plant::FrictionModel m) {
  switch (m) {
    case plant::FrictionModel::None: return "::snarc::plant::FrictionModel::None";
    case plant::FrictionModel::Smooth: return "::snarc::plant::FrictionModel::Smooth";
    case plant::FrictionModel::Stiction: return "::snarc::plant::FrictionModel::Stiction";
  }
  return "?";
}

constexpr std::size_t kN = 2;

// Parameters for ell centres; for ell != the scenario's count the network is re-designed with
// ell centres and, if the certificate then exceeds the limit, w_bar is lowered to fit it.
template <std::size_t L>
void emit_table(std::ostringstream& o, const sim::Scenario& s, const sim::SnarcSpec& spec0,
                const sim::ReferenceFn<kN>& ref, const std::vector<double>& lim) {
  sim::SnarcSpec spec = spec0;
  const bool own = spec.network.count == L;
  spec.network.count = L;
  auto p = std::make_unique<core::ControllerParams<double, kN, L>>();
  if (const std::string err = sim::build_snarc_params<kN, L>(spec, ref, lim, *p); !err.empty())
    throw std::runtime_error("ell = " + std::to_string(L) + ": " + err);
  std::string note = own ? "the scenario's own network" : "network re-designed with " + std::to_string(L) + " centres";
  if (!own && !core::ok(p->validate())) {
    const auto c = p->certificate();
    for (std::size_t i = 0; i < kN; ++i) {
      if (c.bound[i] <= p->output_limit[i]) continue;
      const double sup = p->weight_set.kind == core::WeightSetKind::Box ? p->effective_sigma_sup1() : p->effective_sigma_sup();
      const double room = p->output_limit[i] - c.feedback[i] - c.robust[i];
      p->weight_set.bound[i] = std::floor(100.0 * room / sup) / 100.0;
    }
    note += "; w_bar lowered to keep the certificate";
  }
  if (const core::Status st = p->validate(); !core::ok(st))
    throw std::runtime_error("ell = " + std::to_string(L) + ": parameters invalid: " + core::to_string(st));
  (void)s;
  const auto& net = p->network;
  constexpr std::size_t D = core::RbfNetwork<double, kN, L>::kInputs;
  o << "  if constexpr (L == " << L << ") {  // " << note << "\n";
  o << "    static constexpr S centre[" << L << "][" << D << "] = {\n";
  for (std::size_t k = 0; k < L; ++k) {
    o << "        {";
    for (std::size_t j = 0; j < D; ++j) o << (j ? ", " : "") << sc(net.centre[k][j]);
    o << "},\n";
  }
  o << "    };\n";
  o << "    p.network.count = " << net.count << ";\n";
  o << "    for (std::size_t k = 0; k < L; ++k)\n"
       "      for (std::size_t j = 0; j < p.network.kInputs; ++j) p.network.centre[k][j] = centre[k][j];\n";
  o << "    p.network.set_width(" << sc(net.width[0]) << ");\n";
  for (std::size_t k = 1; k < L; ++k)
    if (net.width[k] != net.width[0]) throw std::runtime_error("per-centre widths are not supported");
  for (std::size_t j = 0; j < D; ++j) {
    o << "    p.network.offset[" << j << "] = " << sc(net.offset[j]) << ";";
    o << " p.network.gain[" << j << "] = " << sc(net.gain[j]) << ";\n";
  }
  for (std::size_t i = 0; i < kN; ++i) o << "    p.weight_set.bound[" << i << "] = " << sc(p->weight_set.bound[i]) << ";\n";
  o << "    p.sigma_sup = " << sc(p->sigma_sup) << ";\n";
  o << "    p.sigma_sup1 = " << sc(p->sigma_sup1) << ";\n";
  const auto c = p->certificate();
  o << "    // certified |u_i| <= " << num(c.bound[0]) << ", " << num(c.bound[1]) << " V (host, double)\n";
  o << "    return true;\n  }\n";
}

}  // namespace

std::string scenario_header(const sim::Scenario& s, const std::string& controller, const std::string& source) {
  if (s.joints() != kN || s.plant.kind != sim::PlantKind::Scara2)
    throw std::runtime_error("the firmware needs the 2-joint analytic scara2 plant");
  if (s.trajectory.kind != sim::TrajectoryKind::Infinity) throw std::runtime_error("the firmware needs the infinity path");
  if (!s.plant.motors_enabled) throw std::runtime_error("the firmware drives motor voltages (motors_enabled: true)");
  const sim::ControllerSpec* cs = nullptr;
  for (const auto& c : s.controllers)
    if (c.name == controller) cs = &c;
  if (!cs || cs->type != sim::ControllerType::Snarc)
    throw std::runtime_error("no snarc controller named '" + controller + "' in the scenario");
  const sim::SnarcSpec& spec = cs->snarc;
  // The firmware's controller (core/fast) starts its observer integral at 0 only.
  if (spec.observer_start != core::ObserverStart::IntegralZero)
    throw std::runtime_error("controllers." + controller +
                             ".observer_start: at_rest is not built into the firmware's controller (it starts the "
                             "integral of (16) at 0); allowed integral_zero");
  std::string err;
  const sim::ReferenceFn<kN> ref(s.trajectory, s.plant.arm, err);
  if (!err.empty()) throw std::runtime_error(err);
  std::vector<double> lim;
  for (const auto& j : s.plant.joints) {
    lim.push_back(j.motor.u_max);
    if (j.encoder.noise_std != 0.0) throw std::runtime_error("encoder noise is not modelled in the firmware world");
  }
  bool have_own = false;
  for (std::size_t l : table_sizes()) have_own = have_own || l == spec.network.count;
  if (!have_own) throw std::runtime_error("network.count must be one of 16, 32, 64");

  std::ostringstream o;
  o << "// GENERATED by firmware/tools/gen_fw_params from " << source << ", controller " << controller
    << ".\n// Do not edit. Regenerate (from the repository root, after building the host tree) with\n"
       "//   build/<dir>/tests/firmware/gen_fw_params "
    << source << " " << controller
    << " firmware/src/generated/fw_scenario.hpp\n"
       "// The CTest test firmware_pil_test (FirmwareParams.CheckedInHeaderMatchesScenario) fails when\n"
       "// this file differs from what the scenario gives; the QEMU images built by that test use a\n"
       "// freshly generated copy. Values: the host's double parameters (snarc::sim::build_snarc_params),\n"
       "// converted once to the firmware's Scalar.\n"
       "#pragma once\n\n#include <cstddef>\n\n"
       "#include \"snarc/core/controller_params.hpp\"\n"
       "#include \"snarc/plant/analytic_plant2.hpp\"\n"
       "#include \"snarc/sim/trajectory.hpp\"\n\n"
       "namespace snarc::fw::scenario {\n\n";
  o << "inline constexpr const char* kName = \"" << s.name << "\";\n";
  o << "inline constexpr const char* kController = \"" << controller << "\";\n\n";
  o << "// timing (s)\n";
  o << "inline constexpr double kSamplePeriod = " << num(s.sample_period) << ";\n";
  o << "inline constexpr double kHostPlantStep = " << num(s.plant.h_int) << ";  // the image may use a longer one\n";
  o << "inline constexpr double kDuration = " << num(s.duration) << ";\n";
  o << "inline constexpr double kFinalWindow = " << num(s.final_window) << ";\n\n";
  o << "// initial state: the arm at rest at q0 (rad), relative to q_d(0) when kInitialRelative\n";
  std::array<double, 2> q0{}, qd0{};
  for (std::size_t i = 0; i < kN; ++i) {
    q0[i] = s.q0.empty() ? 0.0 : s.q0[i];
    qd0[i] = s.qd0.empty() ? 0.0 : s.qd0[i];
  }
  o << "inline constexpr bool kInitialRelative = " << (s.q0_relative ? "true" : "false") << ";\n";
  o << "inline constexpr double kInitialQ[2] = {" << num(q0[0]) << ", " << num(q0[1]) << "};\n";
  o << "inline constexpr double kInitialQd[2] = {" << num(qd0[0]) << ", " << num(qd0[1]) << "};\n\n";
  o << "// sensors and actuator\n";
  o << "inline constexpr double kCountsPerRev[2] = {" << num(s.plant.joints[0].encoder.counts_per_rev) << ", "
    << num(s.plant.joints[1].encoder.counts_per_rev) << "};\n";
  o << "inline constexpr int kPwmBits = " << s.pwm_bits << ";\n";
  o << "inline constexpr double kVoltageLimit[2] = {" << num(lim[0]) << ", " << num(lim[1]) << "};\n\n";

  const auto& ip = s.trajectory.infinity;
  o << "// the desired path (arm lengths from the plant)\n";
  o << "inline constexpr ::snarc::sim::InfinityPathParams path_params() {\n  ::snarc::sim::InfinityPathParams p{};\n";
  o << "  p.cx = " << num(ip.cx) << ";\n  p.cy = " << num(ip.cy) << ";\n  p.a = " << num(ip.a) << ";\n";
  o << "  p.omega = " << num(ip.omega) << ";\n  p.t_ramp = " << num(ip.t_ramp) << ";\n";
  o << "  p.l1 = " << num(s.plant.arm.l1) << ";\n  p.l2 = " << num(s.plant.arm.l2) << ";\n";
  o << "  p.elbow = ::snarc::plant::Elbow::" << (ip.elbow == plant::Elbow::Up ? "Up" : "Down") << ";\n";
  o << "  p.reach_margin = " << num(ip.reach_margin) << ";\n  p.min_abs_sin_q2 = " << num(ip.min_abs_sin_q2) << ";\n";
  o << "  return p;\n}\n\n";

  const auto& a = s.plant.arm;
  o << "// the plant (h_int is the host's; the image sets its own)\n";
  o << "inline ::snarc::plant::AnalyticPlant2Params plant_params() {\n  ::snarc::plant::AnalyticPlant2Params p{};\n";
  o << "  p.arm = ::snarc::plant::ArmKind::Scara2;\n  p.motors_enabled = true;\n  p.h_int = " << num(s.plant.h_int) << ";\n";
  o << "  p.integrator = ::snarc::plant::Integrator::"
    << (s.plant.integrator == plant::Integrator::Dopri5 ? "Dopri5" : "Rk4") << ";\n  p.tolerance = " << num(s.plant.tolerance)
    << ";\n";
  o << "  p.arm_params.l1 = " << num(a.l1) << "; p.arm_params.l2 = " << num(a.l2) << ";\n";
  o << "  p.arm_params.m1 = " << num(a.m1) << "; p.arm_params.m2 = " << num(a.m2) << ";\n";
  o << "  p.arm_params.lc1 = " << num(a.lc1) << "; p.arm_params.lc2 = " << num(a.lc2) << ";\n";
  o << "  p.arm_params.I1 = " << num(a.I1) << "; p.arm_params.I2 = " << num(a.I2) << ";\n";
  o << "  p.arm_params.g = " << num(a.g) << ";\n";
  for (std::size_t i = 0; i < kN; ++i) {
    const auto& j = s.plant.joints[i];
    // (Built with append: GCC 12 gives a false -Wrestrict on "[" + std::string, bug 105329.)
    std::string ix("[");
    ix.append(std::to_string(i)).append("]");
    o << "  p.D" << ix << " = " << num(j.damping) << ";\n";
    const auto& f = j.friction;
    o << "  p.friction" << ix << ".model = " << friction_model(f.model) << ";\n";
    o << "  p.friction" << ix << ".Fc = " << num(f.Fc) << "; p.friction" << ix << ".Fs = " << num(f.Fs)
      << "; p.friction" << ix << ".v_stribeck = " << num(f.v_stribeck) << ";\n";
    o << "  p.friction" << ix << ".v_eps = " << num(f.v_eps) << "; p.friction" << ix << ".v_band = " << num(f.v_band)
      << "; p.friction" << ix << ".stick_relax_time = " << num(f.stick_relax_time) << ";\n";
    const auto& m = j.motor;
    o << "  p.motor" << ix << ".Kt = " << num(m.Kt) << "; p.motor" << ix << ".Kb = " << num(m.Kb) << "; p.motor" << ix
      << ".R = " << num(m.R) << "; p.motor" << ix << ".Lm = " << num(m.Lm) << ";\n";
    o << "  p.motor" << ix << ".n = " << num(m.n) << "; p.motor" << ix << ".eta = " << num(m.eta) << "; p.motor" << ix
      << ".Jm = " << num(m.Jm) << "; p.motor" << ix << ".bm = " << num(m.bm) << "; p.motor" << ix
      << ".u_max = " << num(m.u_max) << ";\n";
    const auto& d = j.disturbance;
    if (d.sin_amp != 0.0 || d.step_value != 0.0 || d.rand_std != 0.0)
      throw std::runtime_error("disturbances are not modelled in the firmware world");
  }
  o << "  return p;\n}\n\n";

  o << "/// The controller's parameters for a network of L centres (L = " << spec.network.count
    << " is the scenario's own; the\n/// other sizes are for footprint and timing). False when L has no table.\n";
  o << "template <class S, std::size_t L>\nbool controller_params(::snarc::core::ControllerParams<S, 2, L>& p) {\n";
  o << "  p = ::snarc::core::ControllerParams<S, 2, L>{};\n";
  for (std::size_t i = 0; i < kN; ++i) {
    const auto& e = spec.error_sat[i];
    const auto& c = spec.control_sat[i];
    o << "  p.error_sat[" << i << "] = {" << sat_kind(e.kind) << ", " << sc(e.M) << ", " << sc(e.L) << "};\n";
    o << "  p.control_sat[" << i << "] = {" << sat_kind(c.kind) << ", " << sc(c.M) << ", " << sc(c.L) << "};\n";
  }
  for (std::size_t i = 0; i < kN; ++i)
    for (std::size_t j = 0; j < kN; ++j) o << "  p.K1[" << i << "][" << j << "] = " << sc(spec.K1[i * kN + j]) << ";\n";
  for (std::size_t i = 0; i < kN; ++i) {
    o << "  p.Lambda[" << i << "] = " << sc(spec.Lambda[i]) << "; p.Gamma_W[" << i << "] = " << sc(spec.Gamma_W[i])
      << "; p.output_limit[" << i << "] = " << sc(lim[i]) << ";\n";
  }
  o << " ";
  for (std::size_t i = 0; i < kN; ++i) o << " p.kd[" << i << "] = " << sc(spec.kd[i]) << ";";
  o << "\n  p.gamma_alpha = " << sc(spec.gamma_alpha) << ";\n";
  o << "  p.gamma_d.gamma0 = " << sc(spec.gamma_d.gamma0) << "; p.gamma_d.gamma_inf = " << sc(spec.gamma_d.gamma_inf)
    << "; p.gamma_d.tau = " << sc(spec.gamma_d.tau) << ";\n";
  o << "  p.nu = " << sc(spec.nu) << ";\n";
  o << "  p.weight_set.kind = " << ws_kind(spec.weight_set) << ";\n";
  o << "  p.alpha_bar = " << sc(spec.alpha_bar) << ";\n  p.alpha0 = " << sc(spec.alpha0) << ";\n";
  o << "  p.allow_uncertified = " << (spec.allow_uncertified ? "true" : "false") << ";\n";
  const auto& sf = spec.safety;
  o << "  p.safety.input_limit = " << sc(sf.input_limit) << "; p.safety.jump_limit = " << sc(sf.jump_limit)
    << ";\n  p.safety.max_sample_period = " << sc(sf.max_sample_period) << "; p.safety.hold_limit = " << sf.hold_limit
    << ";\n";
  emit_table<16>(o, s, spec, ref, lim);
  emit_table<32>(o, s, spec, ref, lim);
  emit_table<64>(o, s, spec, ref, lim);
  o << "  return false;\n}\n\n}  // namespace snarc::fw::scenario\n";
  return o.str();
}

}  // namespace snarc::fw::gen
