// The tuner's decision variables as data: name, per joint or not, scale, default range,
// validity; and the checks of a bound or a fixed value. Header-only so that the scenario loader
// (snarc::io, the `tune:` section) refuses what the tuner would refuse, with file and line,
// without linking the tuner. docs/tuning.md has the table.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>

namespace snarc::tune::vars {

enum class FamilyScale { Linear, Log };

/// One family of variables. Lambda and kd: the default upper bound is margin / Ts.
struct Family {
  const char* name;
  bool per_joint;
  FamilyScale scale;
  double lo, hi;          ///< default search range
  double vlo, vhi;        ///< validity
  bool open_lo, open_hi;  ///< validity interval open at that end
  bool fixed;             ///< fixed at the start value unless bounded
  const char* meaning;
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline constexpr Family kFamilies[] = {
    {"K1", true, FamilyScale::Log, 0.01, 100, 0, kInf, true, true, false, "diagonal of K1, output units per rad/s"},
    {"Lambda", true, FamilyScale::Log, 0.6, 0, 0, kInf, true, true, false, "diagonal of Lambda, 1/s"},
    {"kd", true, FamilyScale::Log, 0.5, 0, 0, kInf, true, true, false, "diagonal of K_d (observer gain k_d), 1/s"},
    {"Gamma_W", true, FamilyScale::Log, 0.01, 1e4, 0, kInf, false, true, false, "learning rate Gamma_W"},
    {"gamma_alpha", false, FamilyScale::Log, 1e-3, 10, 0, kInf, false, true, false, "adaptation rate gamma_alpha"},
    {"gamma_d", false, FamilyScale::Log, 1, 1e4, 0, kInf, true, true, false, "gamma_d (gamma0; gamma_inf scaled alike)"},
    {"err_M", true, FamilyScale::Log, 0.005, 1, 0, kInf, true, true, true, "error saturation bound M_j, rad"},
    {"err_knee", true, FamilyScale::Linear, 0.05, 0.95, 0, 1, true, true, true, "error saturation knee L_j / M_j"},
    {"ctl_knee", true, FamilyScale::Linear, 0.05, 0.95, 0, 1, true, true, true, "control saturation knee L_i / M_i"},
    {"share_fb", true, FamilyScale::Linear, 0.02, 0.98, 0, 1, true, true, false,
     "feedback share M_i / (budget U_i - alpha_bar); the network gets the rest"},
    {"share_alpha", false, FamilyScale::Linear, 0.001, 0.5, 0, 1, true, true, false,
     "robust share alpha_bar / (budget min_i U_i)"},
    {"budget", false, FamilyScale::Linear, 0.5, 0.99, 0, 0.999, true, false, true,
     "fraction of the actuator limit the certificate may use"},
    {"width", false, FamilyScale::Log, 0.05, 5, 0, kInf, true, true, false, "RBF width lambda (scaled inputs)"},
    {"count", false, FamilyScale::Linear, 1, 256, 1, 256, false, false, true, "network width l (from choices)"},
};

inline const Family* find_family(std::string_view name) {
  for (const Family& f : kFamilies)
    if (name == f.name) return &f;
  return nullptr;
}

inline std::string family_names() {
  std::string s;
  for (const Family& f : kFamilies) s += std::string(s.empty() ? "" : ", ") + f.name;
  return s;
}

inline std::string fmt(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

inline std::string validity_text(const Family& f) {
  std::string s = f.open_lo ? "(" : "[";
  s += fmt(f.vlo) + ", " + (std::isinf(f.vhi) ? std::string("inf") : fmt(f.vhi));
  s += f.open_hi ? ")" : "]";
  return s;
}

inline bool valid(const Family& f, double x) {
  if (!std::isfinite(x)) return false;
  if (f.open_lo ? !(x > f.vlo) : !(x >= f.vlo)) return false;
  if (f.open_hi ? !(x < f.vhi) : !(x <= f.vhi)) return false;
  return true;
}

inline bool rule_family(const Family& f) { return std::string_view(f.name) == "Lambda" || std::string_view(f.name) == "kd"; }

/// "K1[1]" -> family K1, joint 1; "K1" -> joint -1 (every joint). Returns "" or why the name is
/// refused (unknown, malformed, joint out of 0..joints-1, an index on a scalar).
inline std::string parse_name(const std::string& text, std::size_t joints, const Family*& f, long& joint) {
  std::string fam = text;
  joint = -1;
  if (const auto b = text.find('['); b != std::string::npos) {
    if (text.back() != ']') return "malformed name (use NAME or NAME[joint])";
    fam = text.substr(0, b);
    const std::string idx = text.substr(b + 1, text.size() - b - 2);
    char* end = nullptr;
    joint = std::strtol(idx.c_str(), &end, 10);
    if (idx.empty() || *end != '\0' || joint < 0 || static_cast<std::size_t>(joint) >= joints)
      return "joint index must be 0.." + std::to_string(joints - 1);
  }
  f = find_family(fam);
  if (!f) return "unknown parameter (known: " + family_names() + ")";
  if (joint >= 0 && !f->per_joint) return fam + " is one value, not per joint";
  return "";
}

/// Why the search range [lo, hi] of family f is refused at sample period ts (s) and
/// sampled-time margin; "" when it is usable.
inline std::string check_bound(const Family& f, double lo, double hi, double ts, double margin) {
  const std::string nm = f.name;
  if (nm == "count") return "the network width is chosen from a set of choices (count=a,b,...)";
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "bounds must be finite numbers";
  if (lo > hi) return "lower bound above the upper bound";
  if (!valid(f, lo) || !valid(f, hi))
    return "outside the valid range " + validity_text(f) + " of " + nm + " (" + f.meaning + ")";
  if (f.scale == FamilyScale::Log && !(lo > 0)) return nm + " is searched on a log scale: the lower bound must be > 0";
  if (rule_family(f) && lo * ts > margin)
    return "every value breaks the sampled-time rule Ts * " + nm + " <= " + fmt(margin) + " at Ts = " + fmt(ts) +
           " s (upper limit " + fmt(margin / ts) + ")";
  return "";
}

/// Why fixing family f at `value` is refused (validity, (26), the sampled-time rule, an
/// integer l); "" when it is usable.
inline std::string check_fix(const Family& f, double value, double ts, double margin) {
  const std::string nm = f.name;
  if (!valid(f, value)) return "outside the valid range " + validity_text(f) + " of " + nm + " (" + f.meaning + ")";
  if (nm == "Lambda" && !(value > 0.5)) return "condition (26) needs Lambda > 0.5";
  if (rule_family(f) && value * ts > margin)
    return "breaks the sampled-time rule Ts * " + nm + " <= " + fmt(margin) + " at Ts = " + fmt(ts) + " s (at most " +
           fmt(margin / ts) + ")";
  if (nm == "count" && value != std::floor(value)) return "l must be an integer";
  return "";
}

/// Why a set of network widths is refused; "" when every one is an integer in [1, 256].
inline std::string check_choice(double c) {
  if (!(c >= 1 && c <= 256 && c == std::floor(c))) return fmt(c) + " is not an integer in [1, 256]";
  return "";
}

}  // namespace snarc::tune::vars
