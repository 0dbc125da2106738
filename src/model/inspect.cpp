// snarc inspect: tables and the sampled inertia range. See include/snarc/model/inspect.hpp.
#include "snarc/model/inspect.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

#include "snarc/io/utf8.hpp"

namespace snarc::model {
namespace {

// splitmix64: a small fixed-seed generator (reproducible sampling).
double uniform(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

bool movable(const JointInfo& j) { return j.type == "hinge" || j.type == "slide"; }

// A JSON string: control characters as spaces, bytes that are not UTF-8 (a model's names are
// raw bytes) as U+FFFD, so that the document stays valid JSON.
std::string json_str(const std::string& s) {
  std::string o = "\"";
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    const std::size_t n = io::utf8_length(s, i);
    if (n == 0) {
      o += "\\ufffd";
      ++i;
      continue;
    }
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      o += ' ';
      ++i;
      continue;
    }
    o.append(s, i, n);
    i += n;
  }
  return o + "\"";
}

std::string json_num(double x) {
  if (!std::isfinite(x)) return "null";
  std::ostringstream o;
  o << std::setprecision(10) << x;
  return o.str();
}

std::string or_dash(double x, int prec = 4) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream o;
  o << std::setprecision(prec) << x;
  return o.str();
}

}  // namespace

Inspection inspect(const std::string& path, std::size_t samples, std::uint64_t seed) {
  Inspection in;
  in.model = import_model(path);
  std::string warning;
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(compile(in.model, warning), mj_deleteModel);
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  if (!d) throw std::runtime_error("snarc::model: '" + path + "': mj_makeData failed");
  for (int b = 0; b < m->nbody; ++b) in.total_mass += m->body_mass[b];
  for (int k = 0; k < 3; ++k) in.gravity[static_cast<std::size_t>(k)] = m->opt.gravity[k];
  in.timestep = m->opt.timestep;

  // Sample configurations: home first, then uniform in range (unlimited: home +- pi).
  const auto nv = static_cast<std::size_t>(m->nv);
  std::vector<double> dense(nv * nv);
  std::vector<std::size_t> dofs;
  for (int j = 0; j < m->njnt; ++j)
    if (movable(in.model.joints[static_cast<std::size_t>(j)])) dofs.push_back(static_cast<std::size_t>(m->jnt_dofadr[j]));
  in.diag_min.assign(dofs.size(), 1e300);
  in.diag_max.assign(dofs.size(), -1e300);
  in.eig_min = 1e300;
  in.eig_max = -1e300;
  std::uint64_t s = seed;
  in.samples = std::max<std::size_t>(samples, 1);
  for (std::size_t k = 0; k < in.samples; ++k) {
    mj_resetData(m.get(), d.get());
    for (int j = 0; j < m->njnt; ++j) {
      const JointInfo& ji = in.model.joints[static_cast<std::size_t>(j)];
      if (!movable(ji)) continue;
      double q = ji.home;
      if (k > 0) {
        const double lo = ji.limited ? ji.range_min : ji.home - M_PI, hi = ji.limited ? ji.range_max : ji.home + M_PI;
        q = lo + (hi - lo) * uniform(s);
      }
      d->qpos[m->jnt_qposadr[j]] = q;
    }
    mj_forward(m.get(), d.get());
    mj_fullM(m.get(), dense.data(), d->qM);
    Eigen::MatrixXd M(dofs.size(), dofs.size());
    for (std::size_t a = 0; a < dofs.size(); ++a)
      for (std::size_t b = 0; b < dofs.size(); ++b)
        M(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = dense[dofs[a] * nv + dofs[b]];
    if (dofs.empty()) break;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M, Eigen::EigenvaluesOnly);
    in.eig_min = std::min(in.eig_min, es.eigenvalues().minCoeff());
    in.eig_max = std::max(in.eig_max, es.eigenvalues().maxCoeff());
    for (std::size_t a = 0; a < dofs.size(); ++a) {
      const double v = M(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(a));
      in.diag_min[a] = std::min(in.diag_min[a], v);
      in.diag_max[a] = std::max(in.diag_max[a], v);
    }
  }
  if (dofs.empty()) in.eig_min = in.eig_max = 0.0;
  return in;
}

std::string inspect_text(const Inspection& in) {
  const ImportedModel& im = in.model;
  std::ostringstream o;
  o << "model: " << im.path << (im.urdf ? " (URDF)" : " (MJCF)") << "\n";
  o << "total mass " << or_dash(in.total_mass) << " kg, gravity (" << in.gravity[0] << ", " << in.gravity[1] << ", "
    << in.gravity[2] << ") m/s^2, timestep " << in.timestep << " s\n\n";
  o << "  # joint                 type    range min   range max   vel max  torque lim  damping  armature  M_ii range (kg m^2)\n";
  std::size_t k = 0, row = 0;
  for (const JointInfo& j : im.joints) {
    const bool mv = j.type == "hinge" || j.type == "slide";
    o << std::setw(3) << ++row << " " << std::left << std::setw(22) << (j.name.empty() ? "(unnamed)" : j.name)
      << std::setw(6) << j.type << std::right << std::setw(11) << or_dash(j.range_min) << std::setw(12)
      << or_dash(j.range_max) << std::setw(10) << or_dash(j.velocity_max) << std::setw(12) << or_dash(j.torque_limit)
      << std::setw(9) << or_dash(j.damping) << std::setw(10) << or_dash(j.armature);
    if (mv && k < in.diag_min.size()) {
      o << "  " << or_dash(in.diag_min[k]) << " .. " << or_dash(in.diag_max[k]);
      ++k;
    }
    o << "\n";
  }
  o << "\ninertia M(q) over " << in.samples << " configurations in range: eigenvalues " << or_dash(in.eig_min) << " .. "
    << or_dash(in.eig_max) << " kg m^2\n";
  o << "\ntorque limits:\n";
  for (const JointInfo& j : im.joints) {
    if (!(j.type == "hinge" || j.type == "slide")) continue;
    o << "  " << j.name << ": "
      << (j.torque_source.empty() ? "none in the model: set plant.joints[i].torque_limit" : j.torque_source) << "\n";
  }
  o << "\nactuators (" << im.actuators.size() << "):" << (im.actuators.empty() ? " none\n" : "\n");
  for (const ActuatorInfo& a : im.actuators)
    o << "  " << a.name << " on " << (!a.joint.empty() ? a.joint : !a.target.empty() ? a.target : std::string("(not a joint)")) << ": " << a.kind
      << " -> removed from the dynamics" << (a.limit.empty() ? "" : "; torque limit " + a.limit) << "\n";
  o << "\nrewritten for MuJoCo 2.2.2 / snarc:" << (im.rewrites.empty() ? " nothing\n" : "\n");
  for (const std::string& r : im.rewrites) o << "  - " << r << "\n";
  if (!im.notes.empty()) o << "notes:\n";
  for (const std::string& n : im.notes) o << "  - " << n << "\n";
  o << "\n" << import_rules_text();
  return o.str();
}

std::string inspect_json(const Inspection& in) {
  const ImportedModel& im = in.model;
  std::ostringstream o;
  o << "{\n  \"model\": " << json_str(im.path) << ",\n  \"format\": " << (im.urdf ? "\"urdf\"" : "\"mjcf\"")
    << ",\n  \"total_mass\": " << json_num(in.total_mass) << ",\n  \"gravity\": [" << json_num(in.gravity[0]) << ", "
    << json_num(in.gravity[1]) << ", " << json_num(in.gravity[2]) << "],\n  \"timestep\": " << json_num(in.timestep)
    << ",\n  \"inertia_samples\": " << in.samples << ",\n  \"inertia_eigenvalues\": [" << json_num(in.eig_min) << ", "
    << json_num(in.eig_max) << "],\n  \"joints\": [";
  std::size_t k = 0;
  for (std::size_t i = 0; i < im.joints.size(); ++i) {
    const JointInfo& j = im.joints[i];
    const bool mv = j.type == "hinge" || j.type == "slide";
    o << (i ? ",\n" : "\n") << "    {\"number\": " << i + 1 << ", \"name\": " << json_str(j.name)
      << ", \"type\": " << json_str(j.type) << ", \"limited\": " << (j.limited ? "true" : "false")
      << ", \"range\": [" << json_num(j.range_min) << ", " << json_num(j.range_max)
      << "], \"velocity_max\": " << json_num(j.velocity_max) << ", \"torque_limit\": " << json_num(j.torque_limit)
      << ", \"torque_source\": " << json_str(j.torque_source) << ", \"damping\": " << json_num(j.damping)
      << ", \"armature\": " << json_num(j.armature) << ", \"frictionloss\": " << json_num(j.frictionloss)
      << ", \"home\": " << json_num(j.home);
    if (mv && k < in.diag_min.size()) {
      o << ", \"inertia_diag\": [" << json_num(in.diag_min[k]) << ", " << json_num(in.diag_max[k]) << "]";
      ++k;
    }
    o << ", \"actuators\": [";
    for (std::size_t a = 0; a < j.actuators.size(); ++a) o << (a ? ", " : "") << json_str(j.actuators[a]);
    o << "]}";
  }
  o << "\n  ],\n  \"actuators\": [";
  for (std::size_t i = 0; i < im.actuators.size(); ++i) {
    const ActuatorInfo& a = im.actuators[i];
    o << (i ? ",\n" : "\n") << "    {\"name\": " << json_str(a.name) << ", \"joint\": " << json_str(a.joint)
      << ", \"kind\": " << json_str(a.kind) << ", \"torque_limit_from\": " << json_str(a.limit)
      << ", \"snarc\": \"removed from the dynamics\"}";
  }
  o << "\n  ],\n  \"rewrites\": [";
  for (std::size_t i = 0; i < im.rewrites.size(); ++i) o << (i ? ", " : "") << json_str(im.rewrites[i]);
  o << "],\n  \"notes\": [";
  for (std::size_t i = 0; i < im.notes.size(); ++i) o << (i ? ", " : "") << json_str(im.notes[i]);
  o << "]\n}\n";
  return o.str();
}

}  // namespace snarc::model
