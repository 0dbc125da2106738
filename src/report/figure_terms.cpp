// terms.png / .svg: the share of each term of (10) (docs/outputs.md "Figures").
#include "figure_terms.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "format.hpp"
#include "snarc/report/stdout_table.hpp"

namespace snarc::report::detail {

std::vector<const sim::RunResult*> runs_with_terms(const std::vector<sim::RunResult>& runs) {
  std::vector<const sim::RunResult*> out;
  for (const sim::RunResult& r : runs) {
    bool ok = !r.joints.empty();
    for (const sim::JointIndices& j : r.joints)
      ok = ok && std::isfinite(j.rms_u_feedback) && std::isfinite(j.rms_u_network) && std::isfinite(j.rms_u_robust);
    if (ok) out.push_back(&r);
  }
  return out;
}

FigureParts terms_figure(const sim::Scenario& s, const std::vector<const sim::RunResult*>& runs) {
  FigureParts f;
  const std::size_t nj = runs.front()->joints.size();
  const std::size_t cols = std::min<std::size_t>(nj, 4), rows = (nj + cols - 1) / cols;
  f.width = static_cast<int>(std::max<std::size_t>(700, 420 * cols));
  f.height = static_cast<int>(420 * rows + 60);
  const std::string unit = u_unit(s);
  // Zero or negative values cannot sit on a log axis: they are left out (1/0).
  double lo = 1e300, hi = 0;
  for (std::size_t j = 0; j < nj; ++j) {
    f.data += "$terms" + std::to_string(j + 1) + " << EOD\n";
    for (const sim::RunResult* r : runs) {
      const sim::JointIndices& x = r->joints[j];
      // A datablock column in double quotes (names with spaces); quotes inside become '.
      std::string name = r->controller;
      std::replace(name.begin(), name.end(), '"', '\'');
      f.data += "\"" + name + "\"";
      for (double v : {x.rms_u_feedback, x.rms_u_network, x.rms_u_robust}) {
        f.data += ' ';
        f.data += shortest(v);
        if (v > 0) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      }
      f.data += '\n';
    }
    f.data += "EOD\n";
  }
  if (!(hi > 0)) {
    lo = 1e-6;
    hi = 1;
  }
  const double ylo = std::pow(10.0, std::floor(std::log10(lo)) - 0.5), yhi = std::pow(10.0, std::ceil(std::log10(hi)) + 0.5);
  f.body = "set multiplot layout " + std::to_string(rows) + "," + std::to_string(cols) + " title " +
           gp_quote("rms of the terms of (10) per controller (log scale; a dead term sits near the bottom)") + "\n";
  f.body += "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
            "set logscale y\nset format y '%.0e'\nset grid ytics\nset key outside bottom center horizontal\nset xtics rotate by -20\n";
  f.body += "set yrange [" + shortest(ylo) + ":" + shortest(yhi) + "]\nset ylabel " + gp_quote("rms (" + unit + ")") + "\n";
  for (std::size_t j = 0; j < nj; ++j) {
    const std::string b = "$terms" + std::to_string(j + 1);
    f.body += "set title " + gp_quote("joint " + joint_label(s, j)) + "\n";
    f.body += "plot " + b + " using ($2 > 0 ? $2 : 1/0):xtic(1) title 'feedback' lc rgb '" + std::string(series_color(1)) +
              "', '' using ($3 > 0 ? $3 : 1/0) title 'network' lc rgb '" + series_color(0) +
              "', '' using ($4 > 0 ? $4 : 1/0) title 'robust' lc rgb '" + series_color(3) + "'\n";
  }
  f.body += "unset multiplot\n";
  return f;
}

}  // namespace snarc::report::detail
