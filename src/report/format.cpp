// Number and name formatting shared by the report writers.
#include "format.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace snarc::report::detail {

// std::to_chars without a precision gives the shortest text that round-trips.
std::string shortest(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

// JSON has no NaN or infinity: those become null.
std::string json_number(double v) { return std::isfinite(v) ? shortest(v) : std::string("null"); }

// CSV: empty field for NaN (read as missing by spreadsheets, pandas and R).
std::string csv_number(double v) {
  if (std::isnan(v)) return {};
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return shortest(v);
}

std::string csv_text(const std::string& t) {
  if (t.find_first_of(",\"\n\r") == std::string::npos) return t;
  std::string out = "\"";
  for (char c : t) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string md_cell(std::string t) {
  for (char& c : t)
    if (c == '|' || c == '\n' || c == '\r') c = ' ';
  return t;
}

// Fixed notation with as many decimals as the significant digits need.
std::string readable(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::array<char, 64> buf{};
  const double a = std::fabs(v);
  if (a != 0.0 && (a < 1e-3 || a >= 1e7)) {
    std::snprintf(buf.data(), buf.size(), "%.*e", digits - 1, v);
    return buf.data();
  }
  int decimals = 0;
  if (a != 0.0) decimals = digits - 1 - static_cast<int>(std::floor(std::log10(a)));
  if (a == 0.0) decimals = 0;
  if (decimals < 0) decimals = 0;
  std::snprintf(buf.data(), buf.size(), "%.*f", decimals, v);
  return buf.data();
}

// Keep portable file-name characters only.
std::string file_safe(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    out.push_back(ok ? c : '_');
  }
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  return out;
}

// The command is a motor voltage, or a joint torque when the motors are disabled.
std::string u_unit(const sim::Scenario& s) { return s.plant.motors_enabled ? "V" : "N m"; }

// The limit the applied command is clamped to.
double u_limit(const sim::Scenario& s, std::size_t j) {
  if (j >= s.plant.joints.size()) return std::numeric_limits<double>::quiet_NaN();
  const sim::JointSpec& js = s.plant.joints[j];
  return s.plant.motors_enabled ? js.motor.u_max : js.torque_limit;
}

}  // namespace snarc::report::detail
