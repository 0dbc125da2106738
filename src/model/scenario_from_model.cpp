// Scenario from a model: trajectory inside the limits, gains from inertia, saturation shares
// from the torque limits, inverse dynamics along the trajectory. See scenario_from_model.hpp
// and docs/mujoco.md "Scenario from a model".
#include "snarc/model/scenario_from_model.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

#include "snarc/model/model_import.hpp"

namespace snarc::model {
namespace {

constexpr std::size_t kMaxJoints = 8;      // the compiled joint counts (src/sim/dispatch.hpp)
constexpr double kBoundShare = 0.9;        // certified bound = 0.9 x torque limit
constexpr double kFeedbackShare = 0.35;    // control_sat M = 0.35 x bound
constexpr double kAlphaShare = 0.02;       // alpha_bar = 0.02 x the smallest torque limit
constexpr double kAmpMax = 0.3;            // rad
constexpr double kAmpRangeShare = 0.4;     // amplitude <= 0.4 x distance from centre to range
constexpr double kOmega = 1.0;             // rad/s, reduced for velocity limits
constexpr double kVelShare = 0.5;          // amp x omega <= 0.5 x velocity limit
constexpr double kLambda = 20.0;           // 1/s
constexpr double kK1PerInertia = 30.0;     // K1_i = 30 x max M_ii, N m s/rad
constexpr double kGammaPerK1 = 1.5;        // Gamma_W_i = 1.5 x K1_i
constexpr double kKd = 30.0;               // observer gain k_d, 1/s
constexpr double kSamplePeriod = 1e-3;     // s, controller period
constexpr double kDelayMargin = 0.5;       // rho (k_d + Lambda) T_s <= 0.5 k_d (see rho_max())
constexpr int kModeSamples = 200;          // M(q_d(t)) samples kept for the mode check
constexpr double kKappaOk = 20.0;          // home is kept as centre when its conditioning is below this
constexpr int kCentreGrid = 9;             // candidate centres per joint in the search
constexpr double kRangeInset = 0.1;        // candidates stay 10 % of the range away from its ends

std::string fmt(double x) {
  if (std::isnan(x)) return ".nan";  // YAML's NaN: a placeholder the loader refuses by name
  std::ostringstream o;
  o << std::setprecision(6) << x;
  return o.str();
}

std::string list(const std::vector<JointPlan>& j, double (*f)(const JointPlan&)) {
  std::string s = "[";
  for (std::size_t i = 0; i < j.size(); ++i) s += (i ? ", " : "") + fmt(f(j[i]));
  return s + "]";
}

std::string repeat(std::size_t n, const std::string& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + v;
  return s + "]";
}

double amp_for(double c, double lo, double hi) {
  return std::min(kAmpMax, kAmpRangeShare * std::min(c - lo, hi - c));
}

// Conditioning of the decentralized velocity loop at pose q (controlled joints; the others at
// home): kappa = max/min eig(M^-1 diag(M_ii)) of the controlled block; `contacts` = d->ncon.
struct Pose {
  mjModel* m;
  mjData* d;
  const ImportedModel* im;
  const std::vector<int>* ids;
  double kappa(const std::vector<double>& q, int& contacts) const {
    mj_resetData(m, d);
    for (int j = 0; j < m->njnt; ++j) d->qpos[m->jnt_qposadr[j]] = im->joints[static_cast<std::size_t>(j)].home;
    for (std::size_t i = 0; i < ids->size(); ++i) d->qpos[m->jnt_qposadr[(*ids)[i]]] = q[i];
    mj_forward(m, d);
    contacts = d->ncon;
    const auto nv = static_cast<std::size_t>(m->nv);
    std::vector<double> dense(nv * nv);
    mj_fullM(m, dense.data(), d->qM);
    const auto n = static_cast<Eigen::Index>(ids->size());
    Eigen::MatrixXd M(n, n);
    for (Eigen::Index a = 0; a < n; ++a)
      for (Eigen::Index b = 0; b < n; ++b)
        M(a, b) = dense[static_cast<std::size_t>(m->jnt_dofadr[(*ids)[static_cast<std::size_t>(a)]]) * nv +
                        static_cast<std::size_t>(m->jnt_dofadr[(*ids)[static_cast<std::size_t>(b)]])];
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(M.diagonal().asDiagonal()), M);
    if (es.info() != Eigen::Success || !(es.eigenvalues()(0) > 0)) return 1e300;
    return es.eigenvalues()(n - 1) / es.eigenvalues()(0);
  }
  // Worst kappa at c - a, c, c + a (every joint shares the phase: the path is that segment);
  // -1 when a point has more contacts than home.
  double path_kappa(const std::vector<double>& c, const std::vector<double>& lo, const std::vector<double>& hi,
                    int home_contacts) const {
    double worst = 0;
    for (double sgn : {-1.0, 0.0, 1.0}) {
      std::vector<double> q(c.size());
      for (std::size_t i = 0; i < c.size(); ++i) q[i] = c[i] + sgn * amp_for(c[i], lo[i], hi[i]);
      int contacts = 0;
      worst = std::max(worst, kappa(q, contacts));
      if (contacts > home_contacts) return -1;
    }
    return worst;
  }
};

// Centres: home when the path around it is well conditioned (kappa <= kKappaOk); else a
// coordinate search over a grid inside each range for the smallest worst kappa without new
// contacts. Returns the note printed with the scenario ("" when home is kept).
std::string choose_centres(ModelPlan& p, const ImportedModel& im, const std::vector<int>& ids,
                           const std::vector<double>& lo, const std::vector<double>& hi) {
  std::string warning;
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(compile(im, warning), mj_deleteModel);
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  const Pose pose{m.get(), d.get(), &im, &ids};
  std::vector<double> c(p.joints.size());
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = p.joints[i].centre;
  int home_contacts = 0;
  pose.kappa(c, home_contacts);
  const double k_home = pose.path_kappa(c, lo, hi, home_contacts);
  p.kappa_home = k_home;
  p.kappa = k_home;
  if (k_home >= 0 && k_home <= kKappaOk) return "";
  double best = k_home < 0 ? 1e300 : k_home;
  // Candidates within +-pi of the first centre (home, or mid-range when home is outside the range).
  const std::vector<double> c0 = c;
  for (int sweep = 0; sweep < 2; ++sweep)
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double a = std::max(lo[i], c0[i] - M_PI);
      const double b = std::min(hi[i], c0[i] + M_PI);
      for (int g = 0; g < kCentreGrid; ++g) {
        std::vector<double> trial = c;
        trial[i] = a + (b - a) * (kRangeInset + (1 - 2 * kRangeInset) * g / (kCentreGrid - 1));
        const double k = pose.path_kappa(trial, lo, hi, home_contacts);
        if (k >= 0 && k < best * (1 - 1e-6)) {
          best = k;
          c = trial;
        }
      }
    }
  for (std::size_t i = 0; i < c.size(); ++i) {
    p.joints[i].centre = c[i];
    p.joints[i].amp = amp_for(c[i], lo[i], hi[i]);
  }
  p.kappa = best;
  return "centre moved off home: the decentralized gains see max/min eig(M^-1 diag M) = " + fmt(k_home) +
         " around home (near a singular pose; limit " + fmt(kKappaOk) + "), " + fmt(best) + " around the chosen centre";
}

// A passive joint tied to a driven one by an <equality><joint> follows it: MuJoCo's
// joint1 - qpos0 = poly(joint2 - qpos0), inverted when it is linear and joint1 is the driven one.
// Returns (follower dof, driver dof, dq_follower/dq_driver): the follower's inverse-dynamics
// force reaches the driver through that ratio (virtual work of the rigid tie).
struct Follower {
  int dof, driver;
  double ratio;
};
std::vector<Follower> follow_equalities(const mjModel* m, mjData* d, const std::vector<int>& ids) {
  const auto driven = [&](int j) { return std::find(ids.begin(), ids.end(), j) != ids.end(); };
  std::vector<Follower> f;
  for (int e = 0; e < m->neq; ++e) {
    const int j1 = m->eq_obj1id[e], j2 = m->eq_obj2id[e];
    if (m->eq_type[e] != mjEQ_JOINT || !m->eq_active[e] || j1 < 0 || j2 < 0) continue;
    const double* c = m->eq_data + e * mjNEQDATA;
    const int a1 = m->jnt_qposadr[j1], a2 = m->jnt_qposadr[j2], v1 = m->jnt_dofadr[j1], v2 = m->jnt_dofadr[j2];
    if (driven(j2) && !driven(j1)) {
      const double x = d->qpos[a2] - m->qpos0[a2], xd = d->qvel[v2];
      const double dp = c[1] + x * (2 * c[2] + x * (3 * c[3] + x * 4 * c[4])), ddp = 2 * c[2] + x * (6 * c[3] + x * 12 * c[4]);
      d->qpos[a1] = m->qpos0[a1] + c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * c[4])));
      d->qvel[v1] = dp * xd;
      d->qacc[v1] = dp * d->qacc[v2] + ddp * xd * xd;
      f.push_back({v1, v2, dp});
    } else if (driven(j1) && !driven(j2) && c[1] != 0 && c[2] == 0 && c[3] == 0 && c[4] == 0) {
      d->qpos[a2] = m->qpos0[a2] + (d->qpos[a1] - m->qpos0[a1] - c[0]) / c[1];
      d->qvel[v2] = d->qvel[v1] / c[1];
      d->qacc[v2] = d->qacc[v1] / c[1];
      f.push_back({v2, v1, 1 / c[1]});
    }
  }
  return f;
}

}  // namespace

void inverse_dynamics_peaks(ModelPlan& p) {
  const ImportedModel im = import_model(p.path);
  std::string warning;
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(compile(im, warning), mj_deleteModel);
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  std::vector<int> ids;
  for (const JointPlan& jp : p.joints) ids.push_back(static_cast<int>(im.joint_index(jp.name)));
  for (JointPlan& jp : p.joints) jp.tau_peak = jp.m_max = jp.t_peak = 0;
  p.inertia_samples.clear();
  // Inverse dynamics and inertia along one period; other joints held at home, at rest (those
  // tied to a driven joint by an <equality><joint> follow it).
  double wmin = 1e300;
  for (const JointPlan& j : p.joints) wmin = std::min(wmin, j.omega > 0 ? j.omega : 1e300);
  const double T = 2.0 * M_PI / (wmin < 1e300 ? wmin : 1.0);
  const auto nv = static_cast<std::size_t>(m->nv);
  std::vector<double> dense(nv * nv);
  const int steps = 2000;
  for (int k = 0; k <= steps; ++k) {
    const double t = T * k / steps;
    mj_resetData(m.get(), d.get());
    for (int j = 0; j < m->njnt; ++j) d->qpos[m->jnt_qposadr[j]] = im.joints[static_cast<std::size_t>(j)].home;
    for (std::size_t i = 0; i < p.joints.size(); ++i) {
      const JointPlan& jp = p.joints[i];
      const int id = ids[i];
      const double w = jp.omega, c = std::cos(w * t), s = std::sin(w * t);
      d->qpos[m->jnt_qposadr[id]] = jp.centre + jp.amp * c;
      d->qvel[m->jnt_dofadr[id]] = -jp.amp * w * s;
      d->qacc[m->jnt_dofadr[id]] = -jp.amp * w * w * c;
    }
    const std::vector<Follower> followers = follow_equalities(m.get(), d.get(), ids);
    mj_inverse(m.get(), d.get());
    for (const Follower& f : followers) d->qfrc_inverse[f.driver] += f.ratio * d->qfrc_inverse[f.dof];
    mj_fullM(m.get(), dense.data(), d->qM);
    for (std::size_t i = 0; i < p.joints.size(); ++i) {
      JointPlan& jp = p.joints[i];
      const auto dof = static_cast<std::size_t>(m->jnt_dofadr[ids[i]]);
      const double tau = std::fabs(d->qfrc_inverse[dof]);
      if (tau > jp.tau_peak) {
        jp.tau_peak = tau;
        jp.t_peak = t;
      }
      jp.m_max = std::max(jp.m_max, dense[dof * nv + dof]);
    }
    // The controlled block of M(q_d(t)), every steps/kModeSamples samples.
    if (k % (steps / kModeSamples) == 0) {
      std::vector<double> block(p.joints.size() * p.joints.size());
      for (std::size_t a = 0; a < p.joints.size(); ++a)
        for (std::size_t b = 0; b < p.joints.size(); ++b)
          block[a * p.joints.size() + b] = dense[static_cast<std::size_t>(m->jnt_dofadr[ids[a]]) * nv +
                                                 static_cast<std::size_t>(m->jnt_dofadr[ids[b]])];
      p.inertia_samples.push_back(std::move(block));
    }
  }
}

double rho_max() { return kDelayMargin * kKd / ((kKd + kLambda) * kSamplePeriod); }

double fastest_mode(const ModelPlan& p, const std::vector<double>& k1, std::vector<double>* mode) {
  const auto n = static_cast<Eigen::Index>(k1.size());
  const Eigen::VectorXd k = Eigen::Map<const Eigen::VectorXd>(k1.data(), n);
  double worst = 0;
  for (const std::vector<double>& s : p.inertia_samples) {
    const Eigen::MatrixXd M = Eigen::Map<const Eigen::MatrixXd>(s.data(), n, n);
    // K1 v = rho M v: the closed-loop rates of the velocity loop at this pose.
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(k.asDiagonal()), M);
    if (es.info() != Eigen::Success) continue;
    const double r = es.eigenvalues()(n - 1);
    if (r > worst) {
      worst = r;
      if (mode) {
        const Eigen::VectorXd v = es.eigenvectors().col(n - 1);
        mode->assign(v.data(), v.data() + n);
      }
    }
  }
  return worst;
}

void size_gains(ModelPlan& p) {
  const std::size_t n = p.joints.size();
  std::vector<double> k1(n), v;
  for (std::size_t i = 0; i < n; ++i) k1[i] = kK1PerInertia * p.joints[i].m_max;
  p.rho_initial = fastest_mode(p, k1, &v);
  // Lower K1 joint by joint, by each joint's share of the fastest mode, until rho <= rho_max.
  double rho = p.rho_initial;
  for (int it = 0; it < 200 && rho > rho_max() * (1 + 1e-9); ++it) {
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) total += k1[i] * v[i] * v[i];
    for (std::size_t i = 0; i < n; ++i) k1[i] *= std::pow(rho_max() / rho, k1[i] * v[i] * v[i] / total);
    rho = fastest_mode(p, k1, &v);
  }
  p.rho = rho;
  for (std::size_t i = 0; i < n; ++i) p.joints[i].k1 = k1[i];
}

ModelPlan plan_from_model(const std::string& path, const std::vector<std::string>& only, bool placeholders,
                          const std::vector<double>& torque_limits) {
  ModelPlan p;
  p.path = std::filesystem::absolute(path).lexically_normal().string();
  const ImportedModel im = import_model(p.path);
  if (only.size() > kMaxJoints)
    throw std::runtime_error("--joints: " + std::to_string(only.size()) + " joints named; this build controls at most " +
                             std::to_string(kMaxJoints));
  // The joints to drive: --joints in its order (each a hinge/slide joint, once), else every
  // movable one in model order up to the compiled count. The other movable joints are passive.
  std::vector<std::size_t> chosen;
  for (const std::string& name : only) {
    const std::size_t j = im.joint_index(name);
    if (im.joints[j].type != "hinge" && im.joints[j].type != "slide")
      throw std::runtime_error("--joints: joint '" + name + "' is a " + im.joints[j].type +
                               " joint; only hinge and slide joints are driven (" + im.joint_names() + ")");
    if (std::find(chosen.begin(), chosen.end(), j) != chosen.end())
      throw std::runtime_error("--joints: joint '" + name + "' named twice");
    chosen.push_back(j);
  }
  for (std::size_t j = 0; only.empty() && j < im.joints.size(); ++j)
    if (im.joints[j].type == "hinge" || im.joints[j].type == "slide") chosen.push_back(j);
  for (std::size_t j = 0; j < im.joints.size(); ++j) {
    const JointInfo& ji = im.joints[j];
    const bool movable = ji.type == "hinge" || ji.type == "slide";
    const auto at = std::find(chosen.begin(), chosen.end(), j);
    if (movable && (at == chosen.end() || at - chosen.begin() >= static_cast<std::ptrdiff_t>(kMaxJoints)))
      p.passive.push_back(ji.name.empty() ? "joint " + std::to_string(j + 1) : ji.name);
  }
  if (chosen.size() > kMaxJoints) chosen.resize(kMaxJoints);
  // --torque-limits: one per driven joint or one for all, each finite and > 0.
  if (!torque_limits.empty() && torque_limits.size() != 1 && torque_limits.size() != chosen.size())
    throw std::invalid_argument("--torque-limits: found " + std::to_string(torque_limits.size()) +
                                " values, allowed 1 (every joint) or " + std::to_string(chosen.size()) +
                                " (one per driven joint, in --joints order)");
  for (std::size_t i = 0; i < torque_limits.size(); ++i)
    if (!std::isfinite(torque_limits[i]) || !(torque_limits[i] > 0))
      throw std::invalid_argument("--torque-limits: value " + std::to_string(i + 1) + " is " + fmt(torque_limits[i]) +
                                  ", allowed a finite limit > 0 (N m, N for slides)");
  p.limits_from_option = !torque_limits.empty();

  std::vector<int> ids;
  std::vector<double> los, his;
  for (const std::size_t j : chosen) {
    JointInfo ji = im.joints[j];
    if (!torque_limits.empty()) ji.torque_limit = torque_limits[torque_limits.size() == 1 ? 0 : ids.size()];
    if (ji.name.empty()) throw std::runtime_error("snarc::model: '" + path + "': joint " + std::to_string(j + 1) +
                                                  " has no name; name it to drive it");
    if (!(ji.torque_limit > 0) && placeholders) {
      p.missing_limits.push_back(ids.size());
    } else if (!(ji.torque_limit > 0)) {
      throw std::runtime_error("snarc::model: '" + path + "': joint " + std::to_string(j + 1) + " '" + ji.name +
                               "' has no torque limit in the model (no actuator forcerange, motor ctrlrange x gear, "
                               "joint actuatorfrcrange or URDF <limit effort>" + im.actuator_hint() +
                               "): add one to the model (e.g. "
                               "actuatorfrcrange=\"-28 28\" on the joint), leave it passive by naming the joints to "
                               "drive (--joints " + (chosen.front() == j ? ji.name : im.joints[chosen.front()].name) +
                               ",...), or save the scenario (snarc show --model) and set plant.joints[" +
                               std::to_string(ids.size()) + "].torque_limit (N m)");
    }
    ids.push_back(static_cast<int>(j));
    JointPlan jp;
    jp.name = ji.name;
    jp.torque_limit = ji.torque_limit;
    jp.damping = ji.damping;
    // Centre: home if strictly inside the range, else mid-range; amplitude inside the range.
    const double lo = ji.limited ? ji.range_min : -1e300, hi = ji.limited ? ji.range_max : 1e300;
    jp.centre = (ji.home > lo && ji.home < hi) ? ji.home : 0.5 * (lo + hi);
    jp.amp = amp_for(jp.centre, lo, hi);
    p.joints.push_back(jp);
    los.push_back(lo);
    his.push_back(hi);
  }
  if (p.joints.empty()) throw std::runtime_error("snarc::model: '" + path + "': no hinge or slide joint to drive");
  // Two driven joints tied by an <equality><joint>: the trajectory would pull them apart (show
  // --model still prints the file to edit).
  for (std::size_t i = 0; !placeholders && i < chosen.size(); ++i) {
    const std::size_t j = chosen[i];
    const std::string& other = im.joints[j].coupled_to;
    const auto k = std::find_if(chosen.begin(), chosen.end(), [&](std::size_t c) { return im.joints[c].name == other; });
    if (other.empty() || k == chosen.end()) continue;
    std::string keep;
    for (const std::size_t c : chosen)
      if (c != *k) keep += (keep.empty() ? "" : ",") + im.joints[c].name;
    throw std::runtime_error("snarc::model: '" + path + "': joints " + std::to_string(j + 1) + " '" + im.joints[j].name +
                             "' and " + std::to_string(*k + 1) + " '" + other +
                             "' are tied by an <equality><joint> in the model; the trajectory moves every driven joint "
                             "on its own, so drive one of them and let the other follow (--joints " + keep + ")");
  }
  p.centre_note = choose_centres(p, im, ids, los, his);
  p.omega = kOmega;
  for (std::size_t i = 0; i < p.joints.size(); ++i) {
    const double v = im.joints[static_cast<std::size_t>(ids[i])].velocity_max;
    if (v > 0 && p.joints[i].amp > 0) p.omega = std::min(p.omega, kVelShare * v / p.joints[i].amp);
  }
  for (JointPlan& j : p.joints) j.omega = p.omega;
  double tmin = 1e300;
  for (const JointPlan& j : p.joints)
    if (j.torque_limit > 0) tmin = std::min(tmin, j.torque_limit);
  if (!(tmin < 1e300)) tmin = kNone;
  p.alpha_bar = kAlphaShare * tmin;
  p.timestep = 5e-4;

  inverse_dynamics_peaks(p);
  size_gains(p);
  for (JointPlan& j : p.joints) {
    j.bound = kBoundShare * j.torque_limit;
    j.feedback = kFeedbackShare * j.bound;
    j.network = j.bound - j.feedback - p.alpha_bar;
  }
  return p;
}

std::string plan_yaml(const ModelPlan& p, double sigma_sup1) {
  const std::size_t n = p.joints.size();
  const double S = sigma_sup1 > 0 ? sigma_sup1 : 1.0;
  const double T = 2.0 * M_PI / p.omega;
  std::ostringstream o;
  o << "# Scenario built by snarc from the model alone (docs/mujoco.md \"Scenario from a model\").\n"
    << "# Torque plant; limits, damping, home and inertia from the model; edit and run with snarc run FILE.\n"
    << (p.limits_from_option ? "# Torque limits from --torque-limits (they replace the model's).\n" : "")
    << "name: " << std::filesystem::path(p.path).stem().string() << "_from_model\n"
    << "timing: {sample_period: 0.001, plant_step: " << fmt(p.timestep) << ", duration: " << fmt(3 * T)
    << ", final_window: " << fmt(T) << ", divergence_velocity: 50}\n"
    << "plant:\n  kind: mujoco\n  model: '" << p.path << "'\n  motors_enabled: false\n  pwm_bits: 0\n"
    << "  joint_defaults:\n    friction: {model: none}   # the model's own frictionloss stays\n  joints:\n";
  for (std::size_t i = 0; i < n; ++i) {
    const JointPlan& j = p.joints[i];
    o << "    - {mujoco_joint: " << j.name << ", torque_limit: " << fmt(j.torque_limit) << ", damping: " << fmt(j.damping)
      << "}   # inverse dynamics peak " << fmt(j.tau_peak) << " N m at t = " << fmt(j.t_peak) << " s\n";
    if (std::isnan(j.torque_limit))
      o << "      # SET plant.joints[" << i << "].torque_limit (N m): the model gives none for " << j.name
        << "; also its control_sat M, L and w_bar (.nan below): M = 0.315 x limit, L = 0.8 M; or add the limit to the model and show --model again\n";
  }
  if (!p.passive.empty()) {
    o << "  # passive (not controlled: beyond the 8 compiled joints or not named by --joints; free, moved by gravity,\n"
      << "  # their damping and the coupling):";
    for (const auto& s : p.passive) o << " " << s;
    o << "\n";
  }
  o << "trajectory:   # q_d = centre + amp cos(omega t): centre = home (or mid-range), amp <= 0.3 rad and 0.4 x the\n"
    << "              # distance to the range, amp x omega <= 0.5 x velocity limit\n"
    << (p.centre_note.empty() ? std::string() : "              # " + p.centre_note + "\n")
    << "  kind: joint_sinusoid\n  offset: " << list(p.joints, [](const JointPlan& j) { return j.centre; })
    << "\n  amp: " << list(p.joints, [](const JointPlan& j) { return j.amp; }) << "\n  omega: " << repeat(n, fmt(p.omega))
    << "\n  phase: " << repeat(n, "1.5707963267949") << "\n"
    << "initial: {q: " << repeat(n, "0") << ", relative: true}\n"
    << "controllers:\n  - name: eq29\n    type: snarc\n    error_sat: {kind: linear_tanh, M: 0.1, L: 0.05}\n"
    << "    # bound 0.9 x torque limit = control_sat M (0.35 x bound) + w_bar x sup||sigma||_1 (" << fmt(S)
    << ") + alpha_bar\n"
    << "    control_sat: {kind: linear_tanh, M: " << list(p.joints, [](const JointPlan& j) { return j.feedback; })
    << ", L: " << list(p.joints, [](const JointPlan& j) { return 0.8 * j.feedback; }) << "}\n";
  std::vector<double> k1(n);
  for (std::size_t i = 0; i < n; ++i) k1[i] = p.joints[i].k1;
  auto vec = [&](double f) {
    std::string s = "[";
    for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + fmt(f * k1[i]);
    return s + "]";
  };
  o << "    K1: " << vec(1.0) << "   # 30 x max M_ii along q_d (kg m^2 -> N m s/rad), lowered until the fastest\n"
    << "    # velocity-loop mode max eig(M^-1 K1) <= 0.5 kd / ((kd + Lambda) T_s) = " << fmt(rho_max()) << " 1/s (was "
    << fmt(p.rho_initial) << ", now " << fmt(p.rho) << ")\n"
    << "    Lambda: " << repeat(n, fmt(kLambda)) << "\n    kd: " << fmt(kKd) << "\n"
    << "    Gamma_W: " << vec(kGammaPerK1) << "   # 1.5 x K1\n"
    << "    gamma_alpha: 0.1\n    gamma_d: 150\n    nu: 0.2785\n"
    << "    network: {count: 64, placement: arc_length, width: 0.7, scaling: auto}\n"
    << "    projection:\n      kind: box\n      w_bar: [";
  for (std::size_t i = 0; i < n; ++i) o << (i ? ", " : "") << fmt(p.joints[i].network / S);
  o << "]\n      alpha_bar: " << fmt(p.alpha_bar) << "\n      alpha0: 0\n      sigma_sup: trajectory\n"
    << "    allow_uncertified: " << (sigma_sup1 > 0 ? "false" : "true   # sizing pass only") << "\n"
    << "  - name: pd\n    type: pd\n    Kp: " << vec(kLambda) << "\n    Kd: " << vec(1.0)
    << "\n    derivative_cutoff: 100\n"
    << "  - name: computed_torque\n    type: computed_torque\n    Kp: " << repeat(n, "400") << "\n    Kd: "
    << repeat(n, "40") << "\n"
    << "tune:   # snarc tune minimises the worst joint's e_f here, global stage MLSL (docs/tuning.md \"Arms from --model\")\n"
    << "  objective: worst_e_f\n  global: mlsl\n";
  return o.str();
}

std::string torque_sufficiency(const ModelPlan& p) {
  std::ostringstream o;
  for (std::size_t i = 0; i < p.joints.size(); ++i) {
    const JointPlan& j = p.joints[i];
    const double have = j.network + p.alpha_bar;
    if (j.tau_peak <= have) continue;
    o << "joint " << i + 1 << " (" << j.name << "): the trajectory needs " << fmt(j.tau_peak) << " N m (inverse dynamics at t = "
      << fmt(j.t_peak) << " s) but the certified adaptive share is " << fmt(have) << " N m of the " << fmt(j.torque_limit)
      << " N m limit: " << fmt(j.tau_peak - have)
      << " N m missing. Lower trajectory.amp or omega (or move offset nearer the pose that needs less torque), "
         "or raise plant.joints["
      << i << "].torque_limit if the arm has it\n";
  }
  return o.str();
}

}  // namespace snarc::model
