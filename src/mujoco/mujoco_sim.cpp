// MujocoSim: the MuJoCo 2.2.2 engine behind MujocoPlant<N>. See mujoco_plant.hpp.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <array>
#include <cmath>
#include <cstring>
#include <utility>

#include "snarc/model/model_import.hpp"
#include "snarc/mujoco/mujoco_plant.hpp"

namespace snarc::mujoco {

namespace {

// Prefix every construction error with the file it concerns.
[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("snarc::mujoco: '" + path + "': " + what);
}

bool finite(double x) { return std::isfinite(x); }

std::atomic<std::uint64_t> g_warnings{0};

// MuJoCo's messages go to stderr (never to MUJOCO_LOG.TXT in the current folder); warnings
// are counted for the run's output. An error cannot be unwound through MuJoCo's C frames:
// it is printed and the process exits with 1, as MuJoCo itself would.
void on_mujoco_warning(const char* msg) {
  g_warnings.fetch_add(1);
  std::fprintf(stderr, "snarc: MuJoCo warning: %s\n", msg);
}
[[noreturn]] void on_mujoco_error(const char* msg) {
  std::fprintf(stderr, "snarc: MuJoCo error: %s (exit 1)\n", msg);
  std::fflush(stderr);
  std::_Exit(1);
}

void install_hooks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = on_mujoco_warning;
    mju_user_error = on_mujoco_error;
  });
}

}  // namespace

std::uint64_t warning_count() { return g_warnings.load(); }

// Relative tolerance 1e-9 on h / dt, as AnalyticPlant2.
bool is_multiple_of(double h, double dt, long& steps) {
  if (!(h > 0.0) || !(dt > 0.0) || !finite(h) || !finite(dt)) return false;
  const double r = h / dt;
  steps = std::lround(r);
  return steps >= 1 && std::abs(r - static_cast<double>(steps)) <= 1e-9 * r;
}

// All state lives here; every buffer is sized once in the constructor.
struct MujocoSim::Impl {
  MujocoPlantParams p;
  std::string warning;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  mjData* scratch = nullptr;  // for the const queries (inverse dynamics, M, bias)

  // Per controlled joint.
  std::vector<int> dof, qadr;
  std::vector<plant::Disturbance> dist;
  std::vector<double> q, qd, tau_avg, u_held, tau_acc, tau_stage;

  // Integrator buffers (nq / nv sized).
  std::vector<double> qpos0, qvel0, qpos_bak, qvel_bak, warm_bak, vel_sum;
  std::array<std::vector<double>, 4> kv, ka;
  std::vector<double> dense;  // nv * nv for mj_fullM
  PlantStatus last = PlantStatus::Ok;
  model::ImportedModel imported;

  ~Impl() {
    if (scratch) mj_deleteData(scratch);
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }

  // Write qfrc_applied of the controlled dofs for time `time`, using the velocities in
  // d->qvel; tau receives tau_a per joint. No allocation.
  void drive(double time, double* tau) {
    const std::size_t n = dof.size();
    for (std::size_t i = 0; i < n; ++i) {
      const JointDrive& j = p.joints[i];
      const auto k = static_cast<std::size_t>(dof[i]);
      const double v = d->qvel[k];
      double ta = u_held[i];
      if (j.motor_enabled) {
        ta = plant::link_torque(j.motor, plant::current_quasi_static(j.motor, u_held[i], v));
      }
      ta = std::clamp(ta, -j.torque_limit, j.torque_limit);
      const double f = j.dry == DryFriction::Smooth ? plant::friction_smooth(j.friction, v) : 0.0;
      d->qfrc_applied[k] = ta - f - dist[i](time);
      tau[i] = ta;
    }
  }

  // One classic RK4 step of length dt from time t0 over mj_forward, drive re-evaluated at
  // each stage; acc += RK4-weighted tau_a * dt.
  void rk4_step(double t0, double dt, double* stage_tau, double* acc) {
    const auto nq = static_cast<std::size_t>(m->nq);
    const auto nv = static_cast<std::size_t>(m->nv);
    const std::size_t n = dof.size();
    std::copy_n(d->qpos, nq, qpos0.data());
    std::copy_n(d->qvel, nv, qvel0.data());
    static constexpr std::array<double, 4> c{0.0, 0.5, 0.5, 1.0};
    static constexpr std::array<double, 4> w{1.0 / 6.0, 2.0 / 6.0, 2.0 / 6.0, 1.0 / 6.0};
    for (std::size_t s = 0; s < 4; ++s) {
      // Stage state: X0 + c_s dt K_{s-1} (the first stage is X0 itself).
      if (s > 0) {
        std::copy_n(qpos0.data(), nq, d->qpos);
        mj_integratePos(m, d->qpos, kv[s - 1].data(), c[s] * dt);
        for (std::size_t k = 0; k < nv; ++k) d->qvel[k] = qvel0[k] + c[s] * dt * ka[s - 1][k];
      }
      d->time = t0 + c[s] * dt;
      drive(d->time, stage_tau);
      mj_forwardSkip(m, d, mjSTAGE_NONE, 1);
      std::copy_n(d->qvel, nv, kv[s].data());
      std::copy_n(d->qacc, nv, ka[s].data());
      for (std::size_t i = 0; i < n; ++i) acc[i] += w[s] * dt * stage_tau[i];
    }
    // Combine: q uses the weighted stage velocities, qd the weighted accelerations.
    for (std::size_t k = 0; k < nv; ++k) {
      vel_sum[k] = (kv[0][k] + 2.0 * kv[1][k] + 2.0 * kv[2][k] + kv[3][k]) / 6.0;
      d->qvel[k] = qvel0[k] + dt * (ka[0][k] + 2.0 * ka[1][k] + 2.0 * ka[2][k] + ka[3][k]) / 6.0;
    }
    std::copy_n(qpos0.data(), nq, d->qpos);
    mj_integratePos(m, d->qpos, vel_sum.data(), dt);
    d->time = t0 + dt;
  }

  // Read the controlled joints out of d.
  void pull_state() {
    for (std::size_t i = 0; i < dof.size(); ++i) {
      q[i] = d->qpos[qadr[i]];
      qd[i] = d->qvel[dof[i]];
    }
  }

  // Put (q, qd) of the controlled joints into `dd`, the rest from the simulation state.
  void load(mjData* dd, std::span<const double> qq, std::span<const double> qqd) const {
    std::copy_n(d->qpos, m->nq, dd->qpos);
    std::copy_n(d->qvel, m->nv, dd->qvel);
    std::fill_n(dd->qacc, m->nv, 0.0);
    std::fill_n(dd->qfrc_applied, m->nv, 0.0);
    for (std::size_t i = 0; i < dof.size(); ++i) {
      dd->qpos[qadr[i]] = qq[i];
      dd->qvel[dof[i]] = qqd.empty() ? 0.0 : qqd[i];
    }
  }
};

// Load the model, check every name and parameter, then configure dofs and buffers.
MujocoSim::MujocoSim(const MujocoPlantParams& p) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.p = p;
  const std::string& path = p.model_path;

  install_hooks();
  // Load through the import rules (snarc::model): MJCF or URDF rewritten for MuJoCo 2.2.2,
  // model actuators removed from the dynamics, missing meshes skipped.
  try {
    s.imported = model::import_model(path);
    s.m = model::compile(s.imported, s.warning);
  } catch (const std::runtime_error& e) {
    fail(path, std::string("cannot load: ") + e.what());
  }
  if (p.timestep > 0.0) s.m->opt.timestep = p.timestep;
  switch (p.integrator) {
    case Integrator::ModelDefault: break;
    case Integrator::Euler: s.m->opt.integrator = mjINT_EULER; break;
    case Integrator::Rk4: s.m->opt.integrator = mjINT_RK4; break;
    case Integrator::Implicit: s.m->opt.integrator = mjINT_IMPLICIT; break;
  }
  if (!(s.m->opt.timestep > 0.0)) fail(path, "timestep must be > 0");
  if (p.stepping == Stepping::Rk4Stages && s.m->na != 0)
    fail(path, "Stepping::Rk4Stages needs a model without actuator activations (na = 0)");
  long steps = 0;
  if (p.sample_period > 0.0 && !is_multiple_of(p.sample_period, s.m->opt.timestep, steps))
    fail(path, "sample period " + std::to_string(p.sample_period) +
                   " s is not a multiple of the MuJoCo timestep " +
                   std::to_string(s.m->opt.timestep) + " s");
  if (p.joints.empty()) fail(path, "no joints to control");

  // Map each named joint to its dof and qpos address; hinge or slide only, no repeats.
  for (const JointDrive& j : p.joints) {
    const int id = mj_name2id(s.m, mjOBJ_JOINT, j.joint.c_str());
    if (id < 0) fail(path, "no joint named '" + j.joint + "'; the model's joints are " + s.imported.joint_names());
    const int type = s.m->jnt_type[id];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE)
      fail(path, "joint '" + j.joint + "' is not a hinge or slide joint");
    // A free joint above the driven joint: a floating base, outside the fixed-base model (1).
    for (int b = s.m->jnt_bodyid[id]; b > 0; b = s.m->body_parentid[b])
      for (int k = s.m->body_jntadr[b]; k >= 0 && k < s.m->body_jntadr[b] + s.m->body_jntnum[b]; ++k)
        if (s.m->jnt_type[k] == mjJNT_FREE) {
          const char* bn = mj_id2name(s.m, mjOBJ_BODY, b);
          fail(path, "joint '" + j.joint + "' sits on a floating base: body '" + (bn ? bn : "?") +
                         "' above it has a free joint. snarc controls fixed-base arms (the paper's model (1)); "
                         "weld the base to the world (remove its <freejoint>) or drive an arm mounted on a fixed body");
        }
    const int dof = s.m->jnt_dofadr[id];
    if (std::find(s.dof.begin(), s.dof.end(), dof) != s.dof.end())
      fail(path, "joint '" + j.joint + "' listed twice");
    s.dof.push_back(dof);
    s.qadr.push_back(s.m->jnt_qposadr[id]);

    // Parameters: motor, friction, disturbance, damping, limit.
    if (j.motor_enabled) {
      if (const auto v = j.motor.validate(); !v) fail(path, j.joint + ": motor." + v.field);
      if (!(j.motor.Kt > 0.0)) fail(path, j.joint + ": motor.Kt must be > 0");
    }
    if (const auto v = j.friction.validate(); !v) fail(path, j.joint + ": friction." + v.field);
    if (const auto v = j.disturbance.validate(); !v)
      fail(path, j.joint + ": disturbance." + v.field);
    if (!std::isnan(j.damping) && !(j.damping >= 0.0 && finite(j.damping)))
      fail(path, j.joint + ": damping must be >= 0");
    if (!(j.torque_limit > 0.0)) fail(path, j.joint + ": torque_limit must be > 0");
    s.dist.emplace_back(j.disturbance);

    // Model edits: rotor inertia as armature, D + n^2 bm as damping, Coulomb level.
    const auto k = static_cast<std::size_t>(dof);
    const double d_link = std::isnan(j.damping) ? s.m->dof_damping[k] : j.damping;
    if (j.motor_enabled) {
      s.m->dof_armature[k] = plant::reflected_inertia(j.motor);
      s.m->dof_damping[k] = d_link + plant::reflected_damping(j.motor);
    } else {
      s.m->dof_damping[k] = d_link;
    }
    if (j.dry == DryFriction::MujocoFrictionloss) {
      s.m->dof_frictionloss[k] = j.friction.model == plant::FrictionModel::None ? 0.0
                                                                                : j.friction.Fc;
    }
  }

  // Data and buffers, then the initial state (model's qpos0, at rest).
  s.d = mj_makeData(s.m);
  s.scratch = mj_makeData(s.m);
  if (!s.d || !s.scratch) fail(path, "mj_makeData failed");
  const std::size_t n = p.joints.size();
  const auto nq = static_cast<std::size_t>(s.m->nq);
  const auto nv = static_cast<std::size_t>(s.m->nv);
  s.q.assign(n, 0.0);
  s.qd.assign(n, 0.0);
  s.tau_avg.assign(n, 0.0);
  s.u_held.assign(n, 0.0);
  s.tau_acc.assign(n, 0.0);
  s.tau_stage.assign(n, 0.0);
  s.qpos0.assign(nq, 0.0);
  s.qpos_bak.assign(nq, 0.0);
  s.qvel0.assign(nv, 0.0);
  s.qvel_bak.assign(nv, 0.0);
  s.warm_bak.assign(nv, 0.0);
  s.vel_sum.assign(nv, 0.0);
  for (auto& v : s.kv) v.assign(nv, 0.0);
  for (auto& v : s.ka) v.assign(nv, 0.0);
  s.dense.assign(nv * nv, 0.0);
  mj_forward(s.m, s.d);
  s.pull_state();
}

MujocoSim::~MujocoSim() = default;
MujocoSim::MujocoSim(MujocoSim&&) noexcept = default;
MujocoSim& MujocoSim::operator=(MujocoSim&&) noexcept = default;

std::size_t MujocoSim::size() const { return impl_->dof.size(); }

// mj_resetData puts every dof at qpos0 / rest; then the controlled joints get q0, qd0.
PlantStatus MujocoSim::reset(std::span<const double> q0, std::span<const double> qd0) {
  Impl& s = *impl_;
  const std::size_t n = s.dof.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(q0[i]) || !finite(qd0[i])) return s.last = PlantStatus::NonFiniteInput;
  }
  mj_resetData(s.m, s.d);
  for (std::size_t i = 0; i < n; ++i) {
    s.d->qpos[s.qadr[i]] = q0[i];
    s.d->qvel[s.dof[i]] = qd0[i];
  }
  mj_forward(s.m, s.d);
  s.pull_state();
  std::fill(s.tau_avg.begin(), s.tau_avg.end(), 0.0);
  return s.last = PlantStatus::Ok;
}

// Hold u for h = k dt; on a bad input the state is unchanged, on a failed solve it is
// restored to its value at the call.
PlantStatus MujocoSim::advance(double t, double h, std::span<const double> u) {
  Impl& s = *impl_;
  mjModel* m = s.m;
  mjData* d = s.d;
  const std::size_t n = s.dof.size();
  if (!(h > 0.0) || !finite(h)) return s.last = PlantStatus::InvalidStep;
  if (!finite(t)) return s.last = PlantStatus::NonFiniteInput;
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(u[i])) return s.last = PlantStatus::NonFiniteInput;
  }
  long steps = 0;
  const double dt = m->opt.timestep;
  if (!is_multiple_of(h, dt, steps)) return s.last = PlantStatus::StepNotMultiple;

  // Zero-order hold of the (clamped) voltages; back up the state for a failed solve.
  for (std::size_t i = 0; i < n; ++i) {
    const JointDrive& j = s.p.joints[i];
    s.u_held[i] = j.motor_enabled ? plant::clamp_voltage(j.motor, u[i]) : u[i];
  }
  const auto nq = static_cast<std::size_t>(m->nq);
  const auto nv = static_cast<std::size_t>(m->nv);
  std::copy_n(d->qpos, nq, s.qpos_bak.data());
  std::copy_n(d->qvel, nv, s.qvel_bak.data());
  std::copy_n(d->qacc_warmstart, nv, s.warm_bak.data());
  // mj_step resets mjData (and the warning counters) on a bad qacc: count from zero.
  d->warning[mjWARN_BADQACC].number = 0;

  // Integrate k steps; tau_acc collects the integral of tau_a over the hold.
  double* tau_acc = s.tau_acc.data();
  double* stage = s.tau_stage.data();
  std::fill_n(tau_acc, n, 0.0);
  for (long k = 0; k < steps; ++k) {
    const double t0 = t + static_cast<double>(k) * dt;
    if (s.p.stepping == Stepping::Rk4Stages) {
      s.rk4_step(t0, dt, stage, tau_acc);
    } else {
      d->time = t0;
      s.drive(t0, stage);
      mj_step(m, d);
      for (std::size_t i = 0; i < n; ++i) tau_acc[i] += dt * stage[i];
    }
  }

  // Validate the result; restore the state if MuJoCo failed or the state blew up.
  bool ok = d->warning[mjWARN_BADQACC].number == 0;
  for (std::size_t k = 0; ok && k < nq; ++k) ok = finite(d->qpos[k]);
  for (std::size_t k = 0; ok && k < nv; ++k) ok = finite(d->qvel[k]);
  if (!ok) {
    std::copy_n(s.qpos_bak.data(), nq, d->qpos);
    std::copy_n(s.qvel_bak.data(), nv, d->qvel);
    std::copy_n(s.warm_bak.data(), nv, d->qacc_warmstart);
    d->time = t;
    mj_forward(m, d);
    return s.last = PlantStatus::SolveFailed;
  }
  s.pull_state();
  for (std::size_t i = 0; i < n; ++i) s.tau_avg[i] = tau_acc[i] / h;
  return s.last = PlantStatus::Ok;
}

std::span<const double> MujocoSim::q() const { return impl_->q; }
std::span<const double> MujocoSim::qd() const { return impl_->qd; }
std::span<const double> MujocoSim::applied_torque() const { return impl_->tau_avg; }

// mj_inverse gives qfrc_inverse = M qacc + bias - passive - constraint (M incl. armature);
// the drive must supply that plus the smooth friction.
bool MujocoSim::inverse_dynamics_voltage(std::span<const double> q, std::span<const double> qd,
                                         std::span<const double> qdd,
                                         std::span<double> u) const {
  const Impl& s = *impl_;
  const std::size_t n = s.dof.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(q[i]) || !finite(qd[i]) || !finite(qdd[i])) return false;
  }
  s.load(s.scratch, q, qd);
  for (std::size_t i = 0; i < n; ++i) s.scratch->qacc[s.dof[i]] = qdd[i];
  mj_inverse(s.m, s.scratch);
  for (std::size_t i = 0; i < n; ++i) {
    const JointDrive& j = s.p.joints[i];
    double tau = s.scratch->qfrc_inverse[s.dof[i]];
    if (j.dry == DryFriction::Smooth) tau += plant::friction_smooth(j.friction, qd[i]);
    u[i] = j.motor_enabled ? plant::voltage_for_torque(j.motor, tau, qd[i]) : tau;
    if (!finite(u[i])) return false;
  }
  return true;
}

// Full forward pass on the scratch data, then the controlled block of mj_fullM.
void MujocoSim::mass_matrix(std::span<const double> q, std::span<double> out) const {
  Impl& s = *impl_;
  const std::size_t n = s.dof.size();
  s.load(s.scratch, q, {});
  mj_forward(s.m, s.scratch);
  mj_fullM(s.m, s.dense.data(), s.scratch->qM);
  const auto nv = static_cast<std::size_t>(s.m->nv);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      out[i * n + j] =
          s.dense[static_cast<std::size_t>(s.dof[i]) * nv + static_cast<std::size_t>(s.dof[j])];
}

// qfrc_bias from mj_forward = mj_rne with zero acceleration: C qd + G.
void MujocoSim::bias_forces(std::span<const double> q, std::span<const double> qd,
                            std::span<double> c) const {
  const Impl& s = *impl_;
  s.load(s.scratch, q, qd);
  mj_forward(s.m, s.scratch);
  for (std::size_t i = 0; i < s.dof.size(); ++i) c[i] = s.scratch->qfrc_bias[s.dof[i]];
}

PlantStatus MujocoSim::last_status() const { return impl_->last; }
double MujocoSim::timestep() const { return impl_->m->opt.timestep; }
const MujocoPlantParams& MujocoSim::params() const { return impl_->p; }
const std::string& MujocoSim::load_warning() const { return impl_->warning; }
const model::ImportedModel& MujocoSim::imported() const { return impl_->imported; }

std::vector<std::string> MujocoSim::passive_joints() const {
  const Impl& s = *impl_;
  std::vector<std::string> out;
  for (int j = 0; j < s.m->njnt; ++j) {
    const int t = s.m->jnt_type[j];
    if (t != mjJNT_HINGE && t != mjJNT_SLIDE) continue;
    if (std::find(s.dof.begin(), s.dof.end(), s.m->jnt_dofadr[j]) != s.dof.end()) continue;
    const char* n = mj_id2name(s.m, mjOBJ_JOINT, j);
    out.emplace_back(n ? n : "joint " + std::to_string(j + 1));
  }
  return out;
}
const mjModel_* MujocoSim::model() const { return impl_->m; }
const mjData_* MujocoSim::data() const { return impl_->d; }

}  // namespace snarc::mujoco
