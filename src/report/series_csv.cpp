// One run's time series as CSV: a header naming each column with its unit, one line per sample.
// The reference (t, q_d, x_d, y_d), the same for every controller, is a file of its own.
#include <cstdio>
#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include "format.hpp"
#include "snarc/report/report.hpp"

namespace snarc::report {

namespace {

// A per-joint (or per-axis) column: values at col[k * stride + index].
struct Column {
  std::string name;
  const std::vector<double>* data;
  std::size_t stride;
  std::size_t index;
};

// Every column of the controller's series, in the documented order (names from series_csv_header).
std::vector<Column> columns(const sim::Series& s, std::string_view u_unit) {
  const std::size_t n = s.joints;
  const std::vector<std::string> names = series_csv_header(n, s.has_task, u_unit);
  std::vector<Column> cols{{names[0], &s.t, 1, 0}};
  for (const std::vector<double>* v : {&s.q, &s.e, &s.q_meas, &s.q_hat, &s.q_hat_dot, &s.u_cmd, &s.u_applied, &s.w_norm})
    for (std::size_t i = 0; i < n; ++i) cols.push_back({names[cols.size()], v, n, i});
  cols.push_back({names[cols.size()], &s.alpha, 1, 0});
  if (s.has_task)
    for (std::size_t i = 0; i < 2; ++i) cols.push_back({names[cols.size()], &s.p, 2, i});
  return cols;
}

// The reference columns (names from reference_csv_header).
std::vector<Column> reference_columns(const sim::Series& s) {
  const std::size_t n = s.joints;
  const std::vector<std::string> names = reference_csv_header(n, s.has_task);
  std::vector<Column> cols{{names[0], &s.t, 1, 0}};
  for (std::size_t i = 0; i < n; ++i) cols.push_back({names[cols.size()], &s.q_d, n, i});
  if (s.has_task)
    for (std::size_t i = 0; i < 2; ++i) cols.push_back({names[cols.size()], &s.p_d, 2, i});
  return cols;
}

// Header, then the samples; a value missing from a short column is an empty field too.
// emit(text) receives the text in pieces of about 1 MB; false stops early.
template <class Emit>
bool emit_csv(const sim::RunResult& run, const std::vector<Column>& cols, Emit&& emit) {
  std::string out;
  for (std::size_t c = 0; c < cols.size(); ++c) out += (c > 0 ? "," : "") + cols[c].name;
  out += "\n";
  for (std::size_t k = 0; k < run.series.t.size(); ++k) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (c > 0) out.push_back(',');
      const std::size_t at = k * cols[c].stride + cols[c].index;
      if (at < cols[c].data->size()) out += detail::csv_number((*cols[c].data)[at]);
    }
    out.push_back('\n');
    if (out.size() >= (1u << 20)) {
      if (!emit(out)) return false;
      out.clear();
    }
  }
  return emit(out);
}

}  // namespace

std::vector<std::string> series_csv_header(std::size_t joints, bool has_task, std::string_view u_unit,
                                           const std::vector<std::string>& joint_names) {
  std::vector<std::string> h{"t[s]"};
  const std::string u(u_unit);
  const std::pair<const char*, std::string> per_joint[] = {{"q", "rad"},      {"e", "rad"},         {"q_meas", "rad"},
                                                           {"q_hat", "rad"},  {"q_hat_dot", "rad/s"}, {"u_cmd", u},
                                                           {"u_applied", u},  {"w_norm", "1"}};
  for (const auto& [base, unit] : per_joint)
    for (std::size_t i = 0; i < joints; ++i) h.push_back(joint_column_name(base, i, unit, joint_names));
  h.emplace_back("alpha[1]");
  if (has_task)
    for (const char* c : {"x[m]", "y[m]"}) h.emplace_back(c);
  return h;
}

std::vector<std::string> reference_csv_header(std::size_t joints, bool has_task, const std::vector<std::string>& joint_names) {
  std::vector<std::string> h{"t[s]"};
  for (std::size_t i = 0; i < joints; ++i) h.push_back(joint_column_name("q_d", i, "rad", joint_names));
  if (has_task)
    for (const char* c : {"x_d[m]", "y_d[m]"}) h.emplace_back(c);
  return h;
}

std::string series_csv(const sim::RunResult& run, std::string_view u_unit) {
  std::string all;
  emit_csv(run, columns(run.series, u_unit), [&all](const std::string& piece) {
    all += piece;
    return true;
  });
  return all;
}

std::string reference_csv(const sim::RunResult& run) {
  std::string all;
  emit_csv(run, reference_columns(run.series), [&all](const std::string& piece) {
    all += piece;
    return true;
  });
  return all;
}

bool write_series_csv_to(std::FILE* f, const sim::RunResult& run, std::string_view u_unit) {
  return emit_csv(run, columns(run.series, u_unit), [f](const std::string& piece) {
    return std::fwrite(piece.data(), 1, piece.size(), f) == piece.size();
  });
}

}  // namespace snarc::report
