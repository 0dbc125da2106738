// Output-size and free-space checks; the verdict on completed runs.
#include "preflight.hpp"

#include <sys/statvfs.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "snarc/sim/limits.hpp"

namespace snarc::app {

namespace {

double g_max_output = kDefaultMaxOutputBytes;

// Free bytes for an unprivileged writer on the file system of the nearest existing ancestor.
double free_bytes(const std::string& dir) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(dir, ec);
  while (!p.empty() && !std::filesystem::exists(p, ec) && p != p.parent_path()) p = p.parent_path();
  struct statvfs v {};
  if (::statvfs(p.c_str(), &v) != 0) return INFINITY;
  return static_cast<double>(v.f_bavail) * static_cast<double>(v.f_frsize);
}

std::string mb(double bytes) {
  std::ostringstream o;
  o.precision(3);
  o << bytes / 1e6 << " MB";
  return o.str();
}

}  // namespace

void set_max_output_bytes(double bytes) { g_max_output = bytes; }

void preflight_output(const sim::Scenario& s, const std::string& dir, double series_bytes) {
  // Series dominate; figures and JSON add about 1 MB per controller.
  const double series = series_bytes >= 0 ? series_bytes : sim::estimate_work(s).series_bytes;
  const double est = series + 1e6 * static_cast<double>(s.controllers.size() + 1);
  if (est > g_max_output)
    throw std::invalid_argument("-o " + dir + ": the output would be about " + mb(est) + ", above the ceiling of " +
                                mb(g_max_output) + "; raise it with --max-output BYTES, or shorten timing.duration");
  // Test hook (the full-disk test): skip the free-space check to reach the checked writes.
  if (std::getenv("SNARC_TEST_SKIP_FREE_CHECK") != nullptr) return;
  const double avail = free_bytes(dir);
  if (est * 1.1 > avail)
    throw std::runtime_error("-o " + dir + ": the output needs about " + mb(est) + " and the disk has " + mb(avail) +
                             " free; free some space or choose another folder");
}

int judge_runs(const sim::Scenario& s, const std::vector<sim::RunResult>& runs) {
  (void)s;
  int code = kOk;
  for (const auto& r : runs) {
    if (r.completed && !r.verdict.empty()) {
      std::cerr << "error: controller " << r.controller << ": " << r.verdict << " (results kept)\n";
      code = kDiverged;
    }
    if (!r.warning.empty()) std::cerr << "warning: controller " << r.controller << ": " << r.warning << "\n";
    if (r.plant_warnings > 0)
      std::cerr << "warning: controller " << r.controller << ": the plant's engine (MuJoCo) reported " << r.plant_warnings
                << " warning(s) during the run (printed above; counted in indices.json as plant_warnings)\n";
  }
  return code;
}

}  // namespace snarc::app
