// One run's time series as CSV: a header naming each column with its unit, one line per sample.
#include <cstdio>
#include <string>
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

// Every column of the series, in the documented order.
std::vector<Column> columns(const sim::Series& s, std::string_view u_unit, const std::vector<std::string>& names) {
  const std::size_t n = s.joints;
  std::vector<Column> cols{{"t[s]", &s.t, 1, 0}};
  const auto per_joint = [&](const std::string& base, const std::vector<double>& v, const std::string& unit) {
    for (std::size_t i = 0; i < n; ++i)
      cols.push_back({joint_column_name(base, i, unit, names), &v, n, i});
  };
  const std::string u(u_unit);
  per_joint("q", s.q, "rad");
  per_joint("q_d", s.q_d, "rad");
  per_joint("e", s.e, "rad");
  per_joint("q_meas", s.q_meas, "rad");
  per_joint("q_hat", s.q_hat, "rad");
  per_joint("q_hat_dot", s.q_hat_dot, "rad/s");
  per_joint("u_cmd", s.u_cmd, u);
  per_joint("u_applied", s.u_applied, u);
  per_joint("w_norm", s.w_norm, "1");
  cols.push_back({"alpha[1]", &s.alpha, 1, 0});
  if (s.has_task) {
    cols.push_back({"x[m]", &s.p, 2, 0});
    cols.push_back({"y[m]", &s.p, 2, 1});
    cols.push_back({"x_d[m]", &s.p_d, 2, 0});
    cols.push_back({"y_d[m]", &s.p_d, 2, 1});
  }
  return cols;
}

// Header, then the samples; a value missing from a short column is an empty field too.
// emit(text) receives the text in pieces of about 1 MB; false stops early.
template <class Emit>
bool emit_csv(const sim::RunResult& run, std::string_view u_unit, const std::vector<std::string>& names, Emit&& emit) {
  const std::vector<Column> cols = columns(run.series, u_unit, names);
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

std::string series_csv(const sim::RunResult& run, std::string_view u_unit, const std::vector<std::string>& names) {
  std::string all;
  emit_csv(run, u_unit, names, [&all](const std::string& piece) {
    all += piece;
    return true;
  });
  return all;
}

bool write_series_csv_to(std::FILE* f, const sim::RunResult& run, std::string_view u_unit,
                         const std::vector<std::string>& names) {
  return emit_csv(run, u_unit, names, [f](const std::string& piece) {
    return std::fwrite(piece.data(), 1, piece.size(), f) == piece.size();
  });
}

}  // namespace snarc::report
