// Checks on a compiled model (see model_checks.hpp).
#include "model_checks.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace snarc::model {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("snarc::model: '" + path + "': " + what);
}

std::string joint_name(const mjModel* m, int j) {
  const char* nm = mj_id2name(m, mjOBJ_JOINT, j);
  return "joint " + std::to_string(j + 1) + " '" + (nm ? nm : "") + "'";
}

// "found X, allowed a finite number >= 0" for one joint field, or nothing when it is one.
void non_negative(const mjModel* m, int j, const char* field, double v, const std::string& path) {
  if (std::isfinite(v) && v >= 0) return;
  std::ostringstream o;
  o << joint_name(m, j) << ": " << field << " found " << v << ", allowed a finite number >= 0";
  fail(path, o.str());
}

}  // namespace

void check_compiled(const mjModel* m, const std::string& path) {
  if (m->nv > kMaxModelDofs)
    fail(path, "the model has " + std::to_string(m->nv) + " degrees of freedom (" + std::to_string(m->njnt) +
                   " joints, " + std::to_string(m->nbody) + " bodies); snarc integrates every one each plant step "
                   "and accepts at most " + std::to_string(kMaxModelDofs) + ": keep the arm (and its hand) only");
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(m->opt.gravity[k])) {
      std::ostringstream o;
      o << "<option gravity>: found (" << m->opt.gravity[0] << ", " << m->opt.gravity[1] << ", " << m->opt.gravity[2]
        << "), allowed three finite numbers (m/s^2)";
      fail(path, o.str());
    }
  for (int j = 0; j < m->njnt; ++j) {
    const int dof = m->jnt_dofadr[j];
    non_negative(m, j, "damping", m->dof_damping[dof], path);
    non_negative(m, j, "armature", m->dof_armature[dof], path);
    non_negative(m, j, "frictionloss", m->dof_frictionloss[dof], path);
    const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    if (m->jnt_limited[j] && !(std::isfinite(lo) && std::isfinite(hi))) {
      std::ostringstream o;
      o << joint_name(m, j) << ": range found [" << lo << ", " << hi
        << "], allowed two finite numbers min < max (or no range: an unlimited joint)";
      fail(path, o.str());
    }
  }
}

}  // namespace snarc::model
