// The name of a per-joint series column: "q_2[rad]", or "q_2(shoulder_lift)[rad]" when the
// scenario maps the joint to a named model joint (the number stays first, so a parser keyed on
// "q_2" keeps working).
#include <string>
#include <string_view>
#include <vector>

#include "snarc/report/report.hpp"

namespace snarc::report {

std::string joint_column_name(std::string_view base, std::size_t i, std::string_view unit,
                              const std::vector<std::string>& names) {
  std::string c = std::string(base) + "_" + std::to_string(i + 1);
  if (i < names.size() && !names[i].empty()) c += "(" + names[i] + ")";
  return c + "[" + std::string(unit) + "]";
}

std::vector<std::string> joint_names(const sim::Scenario& s) {
  std::vector<std::string> v;
  for (const auto& j : s.plant.joints) v.push_back(j.mujoco_joint);
  return v;
}

}  // namespace snarc::report
