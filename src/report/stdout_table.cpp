// The terminal table (stdout_table.hpp): pivoted so its width does not grow with the joint
// count or the number of controllers; text cells shortened to fit.
#include "snarc/report/stdout_table.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "format.hpp"

namespace snarc::report {

namespace {

using Row = std::vector<std::string>;

// Code points of UTF-8 text (continuation bytes are not counted).
std::size_t cols(const std::string& t) {
  std::size_t n = 0;
  for (unsigned char c : t) n += (c & 0xC0) != 0x80;
  return n;
}

// The first `w` code points, the last one replaced by "…" when shortened.
std::string shorten(const std::string& t, std::size_t w) {
  if (cols(t) <= w) return t;
  if (w == 0) return "";
  std::string out;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto c = static_cast<unsigned char>(t[i]);
    if ((c & 0xC0) != 0x80) {
      if (n == w - 1) break;
      ++n;
    }
    out.push_back(t[i]);
  }
  return out + "…";
}

std::string cell_text(std::string t) { return detail::md_cell(std::move(t)); }

// A padded Markdown table. `flex` columns are shortened (widest first, never below 6) until
// every line fits `width`; `right` columns are right-aligned.
std::string layout(const Row& head, std::vector<Row> rows, const std::vector<bool>& right,
                   const std::vector<bool>& flex, std::size_t width) {
  const std::size_t nc = head.size();
  std::vector<std::size_t> w(nc, 3);
  for (std::size_t c = 0; c < nc; ++c) {
    w[c] = std::max(w[c], cols(head[c]));
    for (const Row& r : rows) w[c] = std::max(w[c], cols(r[c]));
  }
  const auto total = [&] {
    std::size_t t = 1;
    for (std::size_t x : w) t += x + 3;
    return t;
  };
  while (total() > width) {
    std::size_t best = nc;
    for (std::size_t c = 0; c < nc; ++c)
      if (flex[c] && w[c] > 6 && (best == nc || w[c] > w[best])) best = c;
    if (best == nc) break;  // nothing left to shorten (cannot happen with the columns used here)
    --w[best];
  }
  const auto line = [&](const Row& r) {
    std::string out = "|";
    for (std::size_t c = 0; c < nc; ++c) {
      const std::string t = shorten(r[c], w[c]);
      const std::string pad(w[c] - cols(t), ' ');
      // append(), not " " + ...: GCC 12 gives a false -Wrestrict warning for the latter.
      out.append(" ").append(right[c] ? pad : "").append(t).append(right[c] ? "" : pad).append(" |");
    }
    return out + "\n";
  };
  std::string out = line(head);
  out += "|";
  for (std::size_t c = 0; c < nc; ++c)
    out.append(" ").append(std::string(right[c] ? w[c] - 1 : w[c], '-')).append(right[c] ? ": |" : " |");
  out += "\n";
  for (const Row& r : rows) out += line(r);
  return out;
}

std::string mrad(double rad) { return detail::readable(rad * 1e3); }

}  // namespace

std::string joint_label(const sim::Scenario& s, std::size_t j) {
  std::string l = std::to_string(j + 1);
  if (j < s.plant.joints.size() && !s.plant.joints[j].mujoco_joint.empty()) l += " " + s.plant.joints[j].mujoco_joint;
  return l;
}

std::string stdout_table(const sim::Scenario& s, const std::vector<sim::RunResult>& runs, std::size_t width) {
  const std::string u = detail::u_unit(s);
  std::string out = shorten("## Indices: " + cell_text(s.name), width) + "\n\n";
  // The notes, wrapped at spaces.
  const std::string note = "e in mrad, u in " + u + ". e_f = max |e| over the final " + detail::readable(s.final_window) +
                           " s, e_M over the run; u_peak commanded; lim % = samples at the limit. TV(u) and the Table I layout: table.md (with -o).";
  std::string lineb;
  for (std::size_t a = 0; a < note.size();) {
    std::size_t b = note.find(' ', a);
    if (b == std::string::npos) b = note.size();
    const std::string word = note.substr(a, b - a);
    if (!lineb.empty() && cols(lineb) + 1 + cols(word) > width) {
      out += lineb + "\n";
      lineb.clear();
    }
    lineb += (lineb.empty() ? "" : " ") + word;
    a = b + 1;
  }
  out += lineb + "\n\n";

  // Per controller and joint.
  const Row head{"controller", "joint", "e_f", "e_M", "rms(e)", "rms(u)", "u_peak", "lim %"};
  std::vector<Row> rows;
  for (const sim::RunResult& r : runs)
    for (std::size_t j = 0; j < r.joints.size(); ++j) {
      const sim::JointIndices& x = r.joints[j];
      rows.push_back({cell_text(r.controller), cell_text(joint_label(s, j)), mrad(x.e_f), mrad(x.e_M), mrad(x.rms_e),
                      detail::readable(x.rms_u), detail::readable(x.u_peak_cmd), detail::readable(100.0 * x.frac_at_limit, 3)});
    }
  out += layout(head, rows, {false, false, true, true, true, true, true, true},
                {true, true, false, false, false, false, false, false}, width);
  out += "\n";

  // Per controller: the worst joint of the certificate (bound / limit), counters, completion.
  const bool task = std::any_of(runs.begin(), runs.end(), [](const sim::RunResult& r) { return r.has_task; });
  Row h2{"controller", "type", "cert.", "worst bound (" + u + ")", "clamped", "rejected"};
  if (task) h2.push_back("task rms (mm)");
  h2.push_back("completed");
  std::vector<Row> rows2;
  for (const sim::RunResult& r : runs) {
    std::string bound = "–";
    if (!r.certified_bound.empty()) {
      std::size_t worst = 0;
      double ratio = -1;
      for (std::size_t j = 0; j < r.certified_bound.size(); ++j) {
        const double q = r.certified_bound[j] / detail::u_limit(s, j);
        if (q > ratio) {
          ratio = q;
          worst = j;
        }
      }
      bound = detail::readable(r.certified_bound[worst]) + " of " + detail::readable(detail::u_limit(s, worst)) + " (j" +
              std::to_string(worst + 1) + ")";
    }
    Row row{cell_text(r.controller), cell_text(r.type), r.type != "snarc" ? "–" : r.certified ? "yes" : "no", bound,
            std::to_string(r.clamp_count), std::to_string(r.rejected_samples)};
    if (task) row.push_back(r.has_task ? detail::readable(r.task_rms_mm) : "–");
    row.push_back(r.completed ? "yes" : "no: " + cell_text(r.error));
    rows2.push_back(row);
  }
  std::vector<bool> right2{false, false, false, true, true, true}, flex2{true, true, false, true, false, false};
  if (task) {
    right2.push_back(true);
    flex2.push_back(false);
  }
  right2.push_back(false);
  flex2.push_back(true);
  out += layout(h2, rows2, right2, flex2, width);
  return out;
}

}  // namespace snarc::report
