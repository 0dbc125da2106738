// Paired-comparison reports: compare.csv, terms.csv, compare.md.
#include "snarc/report/paired_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "format.hpp"

namespace snarc::report {

namespace {

const char* verdict_word(int v) {
  switch (v) {
    case sim::kRefLower: return "lower";
    case sim::kRefHigher: return "higher";
    case sim::kWithin: return "within";
    default: return "n/a";
  }
}

const char* verdict_mark(int v) {
  switch (v) {
    case sim::kRefLower: return "<";
    case sim::kRefHigher: return ">";
    case sim::kWithin: return "~";
    default: return "?";
  }
}

// Three decimals ("nan" when undefined).
std::string fixed3(double v) {
  if (!std::isfinite(v)) return "nan";
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

std::string controller_name(const sim::PairedResult& r, std::size_t c) {
  return c == 0 ? r.reference : r.others[c - 1];
}

}  // namespace

std::string paired_csv(const sim::PairedResult& r) {
  std::string out = "cell,label,other,joint,index,unit,ratio,lo,hi,verdict,pairs,zero_pairs,draws,ref_mean,other_mean\n";
  for (const sim::PairedRatio& x : r.rows) {
    out += std::to_string(x.cell) + "," + detail::csv_text(r.cell_labels[x.cell]) + "," + detail::csv_text(r.others[x.other]) + "," +
           std::to_string(x.joint + 1) + "," + r.indices[x.index] + "," + r.index_units[x.index] + "," +
           detail::csv_number(x.ratio) + "," + detail::csv_number(x.lo) + "," + detail::csv_number(x.hi) + "," +
           verdict_word(x.verdict) + "," + std::to_string(x.pairs) + "," + std::to_string(x.zero_pairs) + "," +
           std::to_string(r.draws) + "," + detail::csv_number(x.ref_mean) + "," + detail::csv_number(x.other_mean) +
           "\n";
  }
  return out;
}

std::string paired_terms_csv(const sim::PairedResult& r, const std::string& u_unit) {
  std::string out = "cell,label,controller,joint,rms_u_feedback[" + u_unit + "],rms_u_network[" + u_unit +
                    "],rms_u_robust[" + u_unit + "],rms_u[" + u_unit + "]\n";
  for (const sim::PairedTerms& t : r.terms) {
    out += std::to_string(t.cell) + "," + detail::csv_text(r.cell_labels[t.cell]) + "," +
           detail::csv_text(controller_name(r, t.controller)) + "," + std::to_string(t.joint + 1);
    for (double v : t.rms) {
      out += ',';
      out += detail::csv_number(v);
    }
    out += "\n";
  }
  return out;
}

std::string paired_table(const sim::PairedResult& r, const std::string& u_unit) {
  std::size_t joints = 0;
  for (const auto& x : r.rows) joints = std::max(joints, x.joint + 1);
  char tol[32];
  std::snprintf(tol, sizeof tol, "%g", r.tolerance);
  std::string out = "## Paired comparison: " + detail::md_cell(r.reference) + " / other\n\n" +
                    "Geometric mean over " + std::to_string(r.draws) + " paired draws per cell, 95 % CI " +
                    "(Student t on the log-ratios). Below 1 favours " + detail::md_cell(r.reference) + ". `<` CI below " +
                    "1 - " + tol + ", `>` above 1 + " + tol + ", `~` neither, `?` undefined.\n";
  for (std::size_t o = 0; o < r.others.size(); ++o) {
    out += "\n### " + detail::md_cell(r.reference) + " / " + detail::md_cell(r.others[o]) + "\n\n| cell |";
    std::string rule = "|---|";
    for (const auto& n : r.indices)
      for (std::size_t j = 0; j < joints; ++j) {
        out += ' ';
        out += n + " j" + std::to_string(j + 1) + " |";
        rule += "---|";
      }
    out += "\n" + rule + "\n";
    for (std::size_t c = 0; c < r.cell_labels.size(); ++c) {
      out += "| ";
      out += detail::md_cell(r.cell_labels[c]) + " |";
      for (std::size_t i = 0; i < r.indices.size(); ++i)
        for (std::size_t j = 0; j < joints; ++j)
          for (const sim::PairedRatio& x : r.rows)
            if (x.cell == c && x.other == o && x.index == i && x.joint == j) {
              out += std::string(" ") + verdict_mark(x.verdict) + " " + fixed3(x.ratio);
              if (std::isfinite(x.lo)) {
                out += " [";
                out += fixed3(x.lo) + ", " + fixed3(x.hi) + "]";
              }
              out += " |";
            }
      out += "\n";
    }
  }
  // The terms of (10): rms of each over rms(u), per controller that has them.
  out += "\n### Terms of (10): rms(term) / rms(u), mean over the draws (rms(u) in " + u_unit + ")\n\n" +
         "| cell | controller | joint | feedback | network | robust | rms(u) |\n|---|---|---|---|---|---|---|\n";
  for (const sim::PairedTerms& t : r.terms) {
    if (!std::isfinite(t.rms[0])) continue;
    out += "| " + detail::md_cell(r.cell_labels[t.cell]) + " | " + detail::md_cell(controller_name(r, t.controller)) + " | " +
           std::to_string(t.joint + 1) + " |";
    for (std::size_t k = 0; k < 3; ++k) {
      out += ' ';
      out += detail::readable(t.rms[k] / t.rms[3], 3) + " |";
    }
    out += ' ';
    out += detail::readable(t.rms[3]) + " |\n";
  }
  return out;
}

}  // namespace snarc::report
