// A scenario from a model file alone (`snarc compare|run|show --model FILE`): the rule is in
// docs/mujoco.md "Scenario from a model". Trajectory, gains and saturation shares come from the
// model's joint ranges, velocity and torque limits and inertia; the torque-sufficiency check
// compares the inverse dynamics along the trajectory with the certified network share.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace snarc::model {

/// Per controlled joint: limits, trajectory and the sizing numbers.
struct JointPlan {
  std::string name;
  double torque_limit = 0;   ///< N m (model)
  double damping = 0;        ///< N m s/rad (model)
  double centre = 0, amp = 0;  ///< rad: q_d = centre + amp cos(omega t)
  double omega = 1.0;        ///< rad/s
  double m_max = 0;          ///< kg m^2, max M_ii(q_d(t)) over one period (armature included)
  double tau_peak = 0;       ///< N m, max |inverse dynamics| along q_d (mj_inverse)
  double t_peak = 0;         ///< s, where
  double bound = 0;          ///< N m, certified output bound designed: 0.9 torque_limit
  double feedback = 0;       ///< N m, control_sat M: 0.35 bound
  double network = 0;        ///< N m, network share: bound - feedback - alpha_bar
  double k1 = 0;             ///< N m s/rad, K1_i after the mode cap (size_gains)
};

struct ModelPlan {
  std::string path;               ///< absolute model path
  std::vector<JointPlan> joints;  ///< controlled joints (hinge/slide, model order, at most 8)
  std::vector<std::string> passive;  ///< hinge/slide joints beyond the 8 compiled
  double omega = 1.0;             ///< rad/s, shared by every joint (one period for the network)
  double alpha_bar = 0;           ///< N m
  double timestep = 0;            ///< s, plant step
  /// Controlled block of M(q_d(t)) (row-major, joints x joints), 200 samples over a period.
  std::vector<std::vector<double>> inertia_samples;
  double rho_initial = 0;         ///< 1/s, max eig(M^-1 K1) with K1 = 30 max M_ii
  double rho = 0;                 ///< 1/s, the same after size_gains
  double kappa_home = 0;          ///< worst max/min eig(M^-1 diag M) on the path around home (-1: contacts)
  double kappa = 0;               ///< the same around the chosen centre
  std::string centre_note;        ///< why the centre left home ("" when it did not)
  std::vector<std::size_t> missing_limits;  ///< controlled joints without a torque limit (placeholders)
  bool limits_from_option = false;  ///< torque limits given by --torque-limits, not read from the model
};

/// Builds the plan for the joints named in `only` (in that order; empty: every hinge/slide joint
/// in model order, at most 8); the other hinge/slide joints are listed as passive. Throws
/// std::runtime_error: unreadable model, no movable joint, an unknown, repeated or ball/free
/// joint in `only`, a driven joint without a torque limit (naming the model fields, --joints and
/// the scenario field that would give one).
/// `placeholders` (show --model): a joint without a limit gets NaN (printed `.nan` with a comment
/// naming plant.joints[i].torque_limit) instead of the error.
/// `torque_limits` (--torque-limits): the driven joints' limits (N m, N for slides) in driven
/// order, or one value for all; they replace the model's. Each must be finite and > 0, and the
/// count 1 or the driven joint count (std::invalid_argument otherwise, naming the option).
ModelPlan plan_from_model(const std::string& path, const std::vector<std::string>& only = {},
                          bool placeholders = false, const std::vector<double>& torque_limits = {});

/// Recomputes tau_peak, t_peak and m_max of every joint for its centre, amp and omega
/// (mj_inverse every T/2000 over the slowest period; other joints at home, at rest).
void inverse_dynamics_peaks(ModelPlan& p);

/// Velocity-loop rate cap, 1/s: rho (k_d + Lambda) T_s <= 0.5 k_d, i.e. the sampling delay
/// T_s must not eat more than half of the observer's damping k_d s^2 (docs/mujoco.md).
double rho_max();

/// Fastest closed-loop rate max_t max eig(M(q_d(t))^-1 diag(k1)) over inertia_samples (1/s);
/// `mode` receives its eigenvector when not null.
double fastest_mode(const ModelPlan& p, const std::vector<double>& k1, std::vector<double>* mode);

/// K1_i = 30 x m_max_i, then lowered joint by joint (each by its share K1_i v_i^2 of the fastest
/// mode v) until fastest_mode <= rho_max(). Fills JointPlan::k1, rho_initial, rho.
void size_gains(ModelPlan& p);

/// The scenario YAML of the plan; `sigma_sup1` = sup ||sigma(x_d)||_1 of its network (from a
/// first load of the text made with sigma_sup1 = 0: the sizing pass, uncertified), to size
/// w_bar so the certificate is met.
std::string plan_yaml(const ModelPlan& p, double sigma_sup1);

/// "" when every joint's inverse-dynamics peak fits its adaptive share (network + alpha_bar:
/// what the controller can hold at zero error); else one message per
/// short joint (name, needed, available, missing N m, what to change).
std::string torque_sufficiency(const ModelPlan& p);

}  // namespace snarc::model
