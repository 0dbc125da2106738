// Reports of a Monte Carlo study: summary as JSON and Markdown, every run's indices as CSV.
#include "snarc/report/montecarlo_report.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "format.hpp"
#include "json_writer.hpp"

namespace snarc::report {

namespace {

// The summarized indices, in output order: name, member of JointStats, unit kind.
struct IndexField {
  const char* name;
  sim::Stat sim::JointStats::*stat;
  bool is_error;  ///< rad (shown in mrad); otherwise u units
};
constexpr IndexField kFields[] = {
    {"rms_e", &sim::JointStats::rms_e, true}, {"rms_u", &sim::JointStats::rms_u, false},
    {"e_M", &sim::JointStats::e_M, true},     {"e_f", &sim::JointStats::e_f, true},
    {"u_peak", &sim::JointStats::u_peak, false}};

// Controller type of column c ("" when unknown).
std::string type_of(const sim::MonteCarloResult& r, std::size_t c) {
  return c < r.types.size() ? r.types[c] : std::string();
}

// {"mean", "std", "median", "p95", "worst"}.
void write_stat(detail::JsonWriter& w, const sim::Stat& s) {
  w.begin_object();
  w.member("mean", s.mean);
  w.member("std", s.std);
  w.member("median", s.median);
  w.member("p95", s.p95);
  w.member("worst", s.worst);
  w.end_object();
}

// The uncertainty ranges the runs were drawn from.
void write_uncertainty(detail::JsonWriter& w, const sim::UncertaintySpec& u) {
  w.begin_object();
  w.member("mass", u.mass);
  w.member("friction", u.friction);
  w.member("damping", u.damping);
  w.member("motor", u.motor);
  w.member("initial_q", u.initial_q);
  w.member("disturbance", u.disturbance);
  w.member("reseed_disturbance", u.reseed_disturbance);
  w.end_object();
}

// One controller: identity, counters, per-joint statistics.
void write_controller(detail::JsonWriter& w, const sim::ControllerStats& cs, const std::string& type) {
  w.begin_object();
  w.member("name", cs.name);
  w.member("type", type);
  w.member("runs", static_cast<std::uint64_t>(cs.runs));
  w.member("runs_at_limit", static_cast<std::uint64_t>(cs.runs_at_limit));
  w.member("diverged", static_cast<std::uint64_t>(cs.diverged));
  w.member("nonfinite", static_cast<std::uint64_t>(cs.nonfinite));
  w.member("unbuildable", static_cast<std::uint64_t>(cs.unbuildable));
  w.key("joints");
  w.begin_array();
  for (const sim::JointStats& j : cs.joints) {
    w.begin_object();
    for (const IndexField& f : kFields) {
      w.key(f.name);
      write_stat(w, j.*f.stat);
    }
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

// CSV fields and Markdown cells (format.hpp).
using detail::csv_text;
std::string cell_text(std::string t) { return detail::md_cell(std::move(t)); }

// A Markdown table row from its cells.
std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

}  // namespace

// The whole summary document.
std::string montecarlo_json(const sim::Scenario& s, const sim::MonteCarloResult& r, std::uint64_t seed) {
  const std::string u = detail::u_unit(s);
  detail::JsonWriter w;
  w.begin_object();
  w.member("scenario", s.name);
  w.member("runs", static_cast<std::uint64_t>(r.runs));
  w.member("seed", seed);
  w.member("quantiles", r.exact_quantiles ? "exact" : "sketch");
  w.member("final_window_s", s.final_window);
  w.key("units");
  w.begin_object();
  w.member("e", "rad");
  w.member("u", u);
  w.end_object();
  w.key("uncertainty");
  write_uncertainty(w, s.uncertainty);
  w.key("controllers");
  w.begin_array();
  for (std::size_t c = 0; c < r.controllers.size(); ++c) write_controller(w, r.controllers[c], type_of(r, c));
  w.end_array();
  w.end_object();
  std::string out = w.text();
  out.push_back('\n');
  return out;
}

// Header with units.
std::string montecarlo_csv_header(const sim::Scenario& s) {
  const std::string u = detail::u_unit(s);
  return "run,controller,joint,rms_e[rad],rms_u[" + u + "],e_M[rad],e_f[rad],u_peak[" + u + "],u_peak_applied[" + u +
         "],frac_at_limit[1],tv_per_s[" + u + "/s],completed,t_end[s],e_M_settled[rad],rms_u_feedback[" + u +
         "],rms_u_network[" + u + "],rms_u_robust[" + u + "]\n";
}

// One run x controller x joint line.
void append_montecarlo_csv_row(std::string& out, std::size_t run, const std::string& controller, std::size_t joint,
                               const double* indices, bool completed, double t_end) {
  out += std::to_string(run) + "," + csv_text(controller) + "," + std::to_string(joint + 1);
  for (std::size_t i = 0; i < 8; ++i) {
    out.push_back(',');
    out += detail::csv_number(indices[i]);
  }
  out += completed ? ",1," : ",0,";
  out += detail::csv_number(t_end);
  for (std::size_t i = 8; i < 12; ++i) {
    out.push_back(',');
    out += detail::csv_number(indices[i]);
  }
  out.push_back('\n');
}

// Heading, units note, the statistics table, the counters table.
std::string montecarlo_table(const sim::Scenario& s, const sim::MonteCarloResult& r, std::uint64_t seed) {
  const std::string u = detail::u_unit(s);
  std::string out = "## Monte Carlo: " + cell_text(s.name) + "\n\n";
  out += std::to_string(r.runs) + " runs, seed " + std::to_string(seed) + ". Errors in mrad, control in " + u +
         "; e_M = max |e| over a run, e_f = max |e| over the final " + detail::readable(s.final_window) +
         " s, u_peak = max |u| commanded. Statistics over the runs; p95 = 95th percentile, worst = largest" +
         std::string(r.exact_quantiles ? "" : "; median and p95 from a streaming sketch (within 0.5 %)") + ".\n\n";
  out += row({"controller", "joint", "index", "mean", "std", "median", "p95", "worst"});
  out += row({"---", "---:", "---", "---:", "---:", "---:", "---:", "---:"});
  for (const sim::ControllerStats& cs : r.controllers)
    for (std::size_t j = 0; j < cs.joints.size(); ++j)
      for (const IndexField& f : kFields) {
        const sim::Stat& st = cs.joints[j].*f.stat;
        const double k = f.is_error ? 1e3 : 1.0;
        const std::string label = std::string(f.name) + (f.is_error ? " (mrad)" : " (" + u + ")");
        out += row({cell_text(cs.name), std::to_string(j + 1), label, detail::readable(k * st.mean),
                    detail::readable(k * st.std), detail::readable(k * st.median), detail::readable(k * st.p95),
                    detail::readable(k * st.worst)});
      }
  // Per controller: how many runs reached the actuator limit, how many stopped early.
  out.push_back('\n');
  out += row({"controller", "type", "runs", "at limit", "diverged", "non-finite", "unbuildable"});
  out += row({"---", "---", "---:", "---:", "---:", "---:", "---:"});
  for (std::size_t c = 0; c < r.controllers.size(); ++c) {
    const sim::ControllerStats& cs = r.controllers[c];
    out += row({cell_text(cs.name), cell_text(type_of(r, c)), std::to_string(cs.runs), std::to_string(cs.runs_at_limit),
                std::to_string(cs.diverged), std::to_string(cs.nonfinite), std::to_string(cs.unbuildable)});
  }
  return out;
}

}  // namespace snarc::report
