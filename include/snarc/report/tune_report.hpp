// Reports of a tuning run (snarc tune): tune.json, the before/after table in the Table I
// layout (start, tuned; nominal, search draws, held-out draws), and the convergence figure.
#pragma once

#include <string>
#include <vector>

#include "snarc/report/report.hpp"
#include "snarc/tune/tune.hpp"

namespace snarc::report {

/// tune.json: options, parameter space, best values, counts (simulated, rejected and why),
/// stop reason, wall and CPU time, indices of start and tuned (nominal, search, held-out),
/// the best objective after each evaluation. `threads` is the count actually used.
std::string tune_json(const tune::TuneResult& r, const tune::TuneOptions& o, const std::string& fingerprint,
                      unsigned threads);

/// The objective as tune.json names it: "e_f", "task_rms", "e_M_after", "rms_u".
const char* objective_name(tune::Objective o);

/// report.html: one self-contained page (as html_report): the scenario, the search (objective,
/// evaluations, rejected and why, stop reason), start and tuned in the Table I layout (nominal,
/// search draws, held-out draws), the certificate and budget of the tuned controller, every
/// variable's start and tuned value, the figures inline (convergence.svg) and the definitions.
/// Each number carries data-path (its place in tune.json) and data-raw (its exact value there).
std::string tune_html(const tune::TuneResult& r, const tune::TuneOptions& o, const std::vector<HtmlFigure>& figures);

/// Markdown: the nominal runs of start and tuned as in Table I, then the same layout for the
/// search draws (mean) and held-out draws (mean and worst), then the best values.
std::string tune_table(const sim::Scenario& tuned, const tune::TuneResult& r);

/// convergence.png / .svg in dir: every evaluation's objective and the best so far against
/// the evaluation count (log scale). Never throws for a missing gnuplot.
FigureResult tune_convergence_figure(const std::string& dir, const tune::TuneResult& r);

}  // namespace snarc::report
