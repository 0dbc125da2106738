// The pieces every report.html shares (internal to snarc::report): escaping, the page head and
// style, number cells that carry their place in the output's JSON, figures inlined as SVG
// data: URIs, the scenario summary, the index definitions and the definitions list.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "snarc/report/report.hpp"
#include "snarc/sim/montecarlo.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::report::html {

/// Text safe inside HTML elements and attribute values.
std::string esc(std::string_view t);

/// An SVG as a data: URI for a double-quoted attribute (the figures travel as data: URIs, so
/// their ids cannot clash in the page): percent-encoded where the URL or the attribute needs it
/// (% # " & < > and the ':' of URLs, so the page names no address), line breaks as spaces (the
/// same to XML), everything else as it is: about the size of the SVG, where base64 is 4/3 of it.
std::string svg_data_uri(std::string_view svg);

/// The style sheet of every page (inline: the page loads nothing).
extern const char* const kStyle;

/// "<!DOCTYPE html>" up to and including "<h1>title</h1>" (title escaped).
std::string page_head(const std::string& title);

/// "</body></html>".
std::string page_end();

/// A number cell: readable text of v * scale, its JSON path (data-path) and the exact value as
/// the JSON writes it (data-raw).
std::string num_cell(double v, double scale, const std::string& path);

/// A count cell (data-path, data-raw the integer); marked "bad" when flag_nonzero and n > 0.
std::string count_cell(std::uint64_t n, const std::string& path, bool flag_nonzero = false);

/// "<th><a href=\"#def-id\">label</a></th>" (label escaped).
std::string th_link(const std::string& id, const std::string& label);

/// One figure: the SVG as a data: URI, the title as caption.
std::string figure_tag(const HtmlFigure& f);

/// The joint's display name: "joint j" (1-based), with the model's joint name when there is one.
std::string joint_label(const sim::Scenario& s, std::size_t j);

/// The scenario facts a reader needs to interpret the numbers (<h2 id="scenario">).
std::string scenario_section(const sim::Scenario& s);

/// One index of the per-joint tables: its key in the JSON, label, unit and definition.
struct IndexDef {
  const char* key;      ///< member of a joint object in indices.json
  const char* label;    ///< column heading
  double scale;         ///< display = value * scale
  const char* unit;     ///< display unit ("u" = the command's unit)
  const char* meaning;  ///< one-line definition (docs/outputs.md says the same)
};

inline constexpr IndexDef kJointIndices[] = {
    {"rms_e", "rms(e)", 1e3, "mrad", "root mean square of the tracking error e_j = q_j - q_d,j over the run"},
    {"rms_u", "rms(u)", 1.0, "u", "root mean square of the commanded control u_j over the run"},
    {"e_M", "e_M", 1e3, "mrad", "largest |e_j| over the run (includes the initial offset)"},
    {"e_f", "e_f", 1e3, "mrad", "largest |e_j| over the final window T_L"},
    {"u_peak", "u_peak", 1.0, "u", "largest |u_j| commanded"},
    {"u_peak_applied", "u_peak applied", 1.0, "u", "largest |u_j| applied, after the clamp and PWM"},
    {"frac_at_limit", "at limit", 100.0, "%", "share of samples with |u_j applied| at the actuator limit"},
    {"tv_per_s", "TV(u)/s", 1.0, "u/s", "total variation of u_cmd,j per second (smoothness)"},
};

/// The entry of kJointIndices with this key (it must be one of them).
const IndexDef& index_def(std::string_view key);

/// The display unit of an index: "u" and "u/s" in the command's unit u_unit.
std::string unit_of(const IndexDef& d, const std::string& u_unit);

/// The indices a study summarizes per joint (montecarlo.json, sweep.json), in their order.
struct StudyIndex {
  const char* key;
  sim::Stat sim::JointStats::*stat;
};
inline constexpr StudyIndex kStudyIndices[] = {{"rms_e", &sim::JointStats::rms_e},
                                               {"rms_u", &sim::JointStats::rms_u},
                                               {"e_M", &sim::JointStats::e_M},
                                               {"e_f", &sim::JointStats::e_f},
                                               {"u_peak", &sim::JointStats::u_peak}};

/// The statistics of a sim::Stat, as the JSON names them.
struct StatColumn {
  const char* key;
  double sim::Stat::*value;
};
inline constexpr StatColumn kStatColumns[] = {{"mean", &sim::Stat::mean},
                                              {"std", &sim::Stat::std},
                                              {"median", &sim::Stat::median},
                                              {"p95", &sim::Stat::p95},
                                              {"worst", &sim::Stat::worst}};

/// The heading of an index's table: "<h3 id=\"idx-key\">" linked to its definition, with the unit.
std::string index_heading(const IndexDef& d, const std::string& u_unit);

/// The head cells of a study's per-controller counters (runs, at limit, diverged, non-finite,
/// unbuildable, failed verdict), and one controller's cells at `base` + the JSON member names.
std::string counter_heads();
std::string counter_cells(const sim::ControllerStats& cs, const std::string& base);

/// One entry of a page's definitions: anchor "def-<id>".
struct Definition {
  std::string id, label, meaning;
};

/// The definitions of the indices with these keys (kJointIndices' meanings).
std::vector<Definition> index_definitions(const std::vector<std::string>& keys);

/// The study indices (kStudyIndices), the statistics over a study's runs and its
/// per-controller counters (docs/outputs.md).
std::vector<Definition> study_definitions();

/// <h2 id="definitions">, one sentence naming the docs section, then the list.
std::string definitions_section(const std::string& intro, const std::vector<Definition>& defs);

}  // namespace snarc::report::html
