// history.csv: every evaluation as one row, with values that read back exactly (17 digits), so
// that a resumed run replays the same points and reaches the same result.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "snarc/tune/tune.hpp"

namespace snarc::tune {
namespace {

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// A CSV field: quoted when it holds a comma or a quote.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

void per_joint(std::string& h, const char* name, std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) h += std::string(",") + name + "[" + std::to_string(j) + "]";
}

// Appends ",text" (two appends: GCC 12 warns falsely about "," + std::string).
void add(std::string& row, const std::string& text) {
  row += ',';
  row += text;
}

const char* kMagic = "# snarc tune history v1; ";

}  // namespace

std::string history_csv(const TuneResult& r, const std::string& fingerprint) {
  const std::size_t n = r.history.empty() ? 0 : r.history[0].e_f.size();
  const std::size_t ncoords = coordinates(r.space).size();
  std::string out = kMagic + fingerprint + "\n";
  std::string h = "eval,stage,rejected,reason,objective";
  for (const Variable& v : r.space) h += "," + v.name;
  per_joint(h, "M", n);
  per_joint(h, "w_bar", n);
  h += ",alpha_bar,sigma_sup";
  per_joint(h, "bound", n);
  per_joint(h, "e_f", n);
  per_joint(h, "rms_e", n);
  per_joint(h, "e_M", n);
  per_joint(h, "rms_u", n);
  per_joint(h, "tv", n);
  h += ",task_rms_mm,diverged";
  for (std::size_t k = 0; k < ncoords; ++k) h += ",u[" + std::to_string(k) + "]";
  out += h + "\n";
  for (const Evaluation& e : r.history) {
    std::string row = std::to_string(e.index) + "," + e.stage + "," + (e.rejected ? "1" : "0") + "," + field(e.reason) +
                      "," + num(e.objective);
    for (double v : e.values) add(row, num(v));
    auto vec = [&row, n](const std::vector<double>& v) {
      for (std::size_t j = 0; j < n; ++j) add(row, j < v.size() ? num(v[j]) : std::string());
    };
    vec(e.M);
    vec(e.w_bar);
    add(row, num(e.alpha_bar));
    add(row, num(e.sigma_sup));
    vec(e.bound);
    vec(e.e_f);
    vec(e.rms_e);
    vec(e.e_M);
    vec(e.rms_u);
    vec(e.tv);
    add(row, num(e.task_rms_mm));
    add(row, std::to_string(e.diverged));
    for (double u : e.u) add(row, num(u));
    out += row + "\n";
  }
  return out;
}

std::vector<Evaluation> parse_history_csv(const std::string& text, const std::string& fingerprint, std::size_t n) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind(kMagic, 0) != 0)
    throw std::invalid_argument("history.csv: not a snarc tune history (first line)");
  if (line.substr(std::string(kMagic).size()) != fingerprint)
    throw std::invalid_argument("history.csv: written with other options (" + line.substr(std::string(kMagic).size()) +
                                "); resume needs the same scenario and options as the first run");
  if (!std::getline(in, line)) throw std::invalid_argument("history.csv: no header");
  const std::vector<std::string> head = split_csv(line);
  std::size_t m0 = 0, u0 = head.size();
  for (std::size_t i = 0; i < head.size(); ++i) {
    if (head[i] == "M[0]" && m0 == 0) m0 = i;
    if (head[i] == "u[0]" && u0 == head.size()) u0 = i;
  }
  const std::size_t nvals = m0 > 5 ? m0 - 5 : 0;
  const std::size_t fixed_cols = 5 + nvals + 2 * n + 2 + n + 5 * n + 2;
  if (m0 == 0 || head.size() < fixed_cols) throw std::invalid_argument("history.csv: unexpected header");
  std::vector<Evaluation> out;
  std::size_t lineno = 2;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const auto f = split_csv(line);
    const std::string where = "history.csv:" + std::to_string(lineno) + ": ";
    if (f.size() != head.size()) throw std::invalid_argument(where + "expected " + std::to_string(head.size()) + " fields");
    auto d = [&](std::size_t i) {
      char* end = nullptr;
      const double v = std::strtod(f[i].c_str(), &end);
      if (f[i].empty() || *end != '\0') throw std::invalid_argument(where + head[i] + ": not a number: " + f[i]);
      return v;
    };
    Evaluation e;
    e.index = static_cast<std::size_t>(d(0));
    if (e.index != out.size()) throw std::invalid_argument(where + "evaluations out of order");
    e.stage = f[1];
    e.rejected = f[2] == "1";
    e.reason = f[3];
    e.objective = d(4);
    std::size_t c = 5;
    for (std::size_t k = 0; k < nvals; ++k) e.values.push_back(d(c++));
    auto vec = [&](std::vector<double>& v) {
      for (std::size_t j = 0; j < n; ++j, ++c)
        if (!f[c].empty()) v.push_back(d(c));
    };
    vec(e.M);
    vec(e.w_bar);
    e.alpha_bar = d(c++);
    e.sigma_sup = d(c++);
    vec(e.bound);
    vec(e.e_f);
    vec(e.rms_e);
    vec(e.e_M);
    vec(e.rms_u);
    vec(e.tv);
    e.task_rms_mm = d(c++);
    e.diverged = static_cast<std::size_t>(d(c++));
    for (; c < f.size(); ++c) e.u.push_back(d(c));
    out.push_back(e);
  }
  return out;
}

}  // namespace snarc::tune
