// Grid parsing, cells, the sweep plan (cached cell scenarios per thread) and its sink.
#include "snarc/studies/sweep.hpp"

#include <atomic>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "snarc/sim/simulator.hpp"

namespace snarc::studies {

namespace {

[[noreturn]] void bad(const std::string& text, const std::string& why) {
  throw std::invalid_argument("--grid '" + text + "': " + why);
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// A finite number, all of `t` (else the message names it).
double number(const std::string& text, const std::string& t, const char* what) {
  const std::string v = trim(t);
  double x = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || p != v.data() + v.size() || !std::isfinite(x))
    bad(text, std::string(what) + ": found '" + v + "', allowed a finite number");
  return x;
}

// Shortest text that reads back to exactly v.
std::string exact_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t a = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      out.push_back(s.substr(a, i - a));
      a = i + 1;
    }
  return out;
}

std::atomic<std::uint64_t> g_plan_ids{1};

}  // namespace

sim::SweepAxis parse_grid(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) bad(text, "expected path=lo:hi:count, path=lo:hi:count:log or path=[v1,v2,...]");
  sim::SweepAxis a;
  a.path = trim(text.substr(0, eq));
  a.spec = trim(text.substr(eq + 1));
  if (a.path.empty()) bad(text, "no path before '='");
  const std::string& v = a.spec;
  if (!v.empty() && v.front() == '[') {
    if (v.back() != ']') bad(text, "a list must end with ']'");
    const std::string inner = trim(v.substr(1, v.size() - 2));
    if (inner.empty()) bad(text, "empty list");
    for (const std::string& e : split(inner, ',')) a.values.push_back(number(text, e, "list value"));
  } else {
    const auto parts = split(v, ':');
    if (parts.size() != 3 && parts.size() != 4) bad(text, "expected lo:hi:count or lo:hi:count:log, found '" + v + "'");
    const bool log = parts.size() == 4;
    if (log && trim(parts[3]) != "log") bad(text, "the 4th field may only be 'log', found '" + trim(parts[3]) + "'");
    const double lo = number(text, parts[0], "lo"), hi = number(text, parts[1], "hi");
    const std::string c = trim(parts[2]);
    long long n = 0;
    const auto [p, ec] = std::from_chars(c.data(), c.data() + c.size(), n);
    if (c.empty() || ec != std::errc() || p != c.data() + c.size())
      bad(text, "count: found '" + c + "', allowed an integer >= 1");
    if (n < 1) bad(text, "count: found " + c + ", allowed >= 1");
    if (static_cast<unsigned long long>(n) > kMaxAxisValues)
      bad(text, "count: found " + c + ", allowed <= " + std::to_string(kMaxAxisValues));
    if (n == 1 && lo != hi) bad(text, "count 1 needs lo == hi (a single value); use a list [v] or count >= 2");
    if (n > 1 && !(lo < hi)) bad(text, "empty range: lo must be < hi, found " + exact_text(lo) + ":" + exact_text(hi));
    if (log && !(lo > 0)) bad(text, "log spacing needs lo > 0, found " + exact_text(lo));
    for (long long i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
      double x = log ? lo * std::pow(hi / lo, f) : lo + f * (hi - lo);
      if (i == n - 1) x = hi;  // the end exactly
      a.values.push_back(x);
    }
  }
  return a;
}

std::size_t cell_count(const std::vector<sim::SweepAxis>& axes, bool force) {
  if (axes.empty()) throw std::invalid_argument("sweep: give at least one --grid path=values");
  std::size_t n = 1;
  for (const auto& a : axes) {
    if (a.values.empty()) throw std::invalid_argument("--grid " + a.path + ": no values");
    if (n > std::numeric_limits<std::size_t>::max() / a.values.size())
      throw std::invalid_argument("sweep: the number of cells overflows");
    n *= a.values.size();
  }
  if (n > kMaxCells && !force)
    throw std::invalid_argument("sweep: " + std::to_string(n) + " cells, more than the maximum " +
                                std::to_string(kMaxCells) + " (give --force to run it anyway)");
  return n;
}

std::vector<std::size_t> cell_index(const std::vector<sim::SweepAxis>& axes, std::size_t c) {
  std::vector<std::size_t> idx(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    idx[a] = c % axes[a].values.size();
    c /= axes[a].values.size();
  }
  return idx;
}

std::vector<std::string> cell_sets(const std::vector<sim::SweepAxis>& axes, std::size_t c) {
  const auto idx = cell_index(axes, c);
  std::vector<std::string> sets;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].named())
      sets.insert(sets.end(), axes[a].sets[idx[a]].begin(), axes[a].sets[idx[a]].end());
    else
      sets.push_back(axes[a].path + "=" + exact_text(axes[a].values[idx[a]]));
  }
  return sets;
}

sim::Scenario validate_sweep(const SweepSpec& spec, const ScenarioMaker& make) {
  cell_count(spec.axes, spec.force);
  for (std::size_t i = 0; i < spec.axes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (spec.axes[i].path == spec.axes[j].path)
        throw std::invalid_argument("--grid " + spec.axes[i].path + ": the same path is swept twice");
  // Each value alone on the base scenario: an unknown path or a value out of range is refused
  // here, before any run.
  for (const auto& a : spec.axes) {
    if (a.named()) {
      if (a.sets.size() != a.labels.size() || a.values.size() != a.labels.size())
        throw std::invalid_argument("sweep: named axis " + a.path + ": one label and one set list per cell");
      for (std::size_t i = 0; i < a.labels.size(); ++i) {
        try {
          make(a.sets[i]);
        } catch (const std::exception& e) {
          throw std::invalid_argument(a.path + " '" + a.labels[i] + "': " + e.what());
        }
      }
      continue;
    }
    for (double v : a.values) {
      try {
        make({a.path + "=" + exact_text(v)});
      } catch (const std::exception& e) {
        throw std::invalid_argument("--grid '" + a.path + "=" + a.spec + "' (value " + exact_text(v) + "): " + e.what());
      }
    }
  }
  return make({});
}

StudyPlan sweep_plan(const SweepSpec& spec, const ScenarioMaker& make, const sim::Scenario& base,
                     const std::string& identity_extra) {
  const std::size_t cells = cell_count(spec.axes, spec.force);
  const std::size_t K = std::max<std::size_t>(spec.draws, 1);
  if (cells > std::numeric_limits<std::size_t>::max() / K) throw std::invalid_argument("sweep: too many items");
  const RecordLayout L{base.controllers.size(), base.joints()};
  StudyPlan p;
  p.items = cells * K;
  p.record_size = L.size();
  // Each thread keeps the scenario of the cell it last built (cells are handed out in order).
  struct Cache {
    std::uint64_t plan = 0;
    std::size_t cell = std::numeric_limits<std::size_t>::max();
    std::unique_ptr<sim::Scenario> s;  // null: the cell's scenario could not be built
  };
  const std::uint64_t id = g_plan_ids++;
  p.compute = [spec, make, L, K, id](std::size_t item, double* out) {
    thread_local Cache cache;
    const std::size_t cell = item / K, draw = item % K;
    if (cache.plan != id || cache.cell != cell) {
      cache.plan = id;
      cache.cell = cell;
      cache.s.reset();
      try {
        sim::Scenario s = make(cell_sets(spec.axes, cell));
        if (s.controllers.size() == L.controllers && s.joints() == L.joints && sim::check_scenario(s).empty())
          cache.s = std::make_unique<sim::Scenario>(std::move(s));
      } catch (const std::exception&) {
      }
    }
    if (!cache.s) {
      encode_unbuildable(L, out);
      return;
    }
    if (spec.draws == 0) {
      simulate_into(*cache.s, L, out);
    } else {
      simulate_into(sim::draw_scenario(*cache.s, spec.seed, draw), L, out);
    }
  };
  p.failed = [L](const double* r) { return failed_any(L, r); };
  std::string grids;
  for (const auto& a : spec.axes) {
    grids += "grid " + a.path + "=" + a.spec + "\n";
    for (std::size_t i = 0; i < a.labels.size(); ++i) {
      grids += "cell " + a.labels[i];
      for (const std::string& x : a.sets[i]) grids += " " + x;
      grids += "\n";
    }
  }
  p.identity = "snarc sweep v1\ndraws " + std::to_string(spec.draws) + "\nseed " + std::to_string(spec.seed) + "\n" +
               grids + identity_extra;
  return p;
}

SweepSink::SweepSink(const SweepSpec& spec, const ScenarioMaker& make, const sim::Scenario& base)
    : spec_(spec), make_(make), agg_(RecordLayout{base.controllers.size(), base.joints()}) {
  MonteCarloSink names(base);
  res_.types = names.result().types;
  for (const auto& c : base.controllers) names_.push_back(c.name);
  res_.axes = spec.axes;
  res_.draws = spec.draws;
  res_.seed = spec.seed;
}

void SweepSink::consume(std::size_t item, const double* record) {
  const std::size_t K = std::max<std::size_t>(spec_.draws, 1);
  agg_.add(record);
  failed_ += failed_any(agg_.layout(), record) ? 1 : 0;
  if (item % K != K - 1) return;
  // The cell is complete: one row per controller.
  const std::size_t cell = item / K;
  const RecordLayout& L = agg_.layout();
  std::string note;
  if (agg_.unbuildable(0) > 0) {
    try {
      note = sim::check_scenario(make_(cell_sets(spec_.axes, cell)));
    } catch (const std::exception& e) {
      note = e.what();
    }
    if (note.empty()) note = "the scenario could not be built";
  }
  for (std::size_t c = 0; c < L.controllers; ++c) {
    sim::SweepRow row;
    row.cell = cell;
    row.index = cell_index(spec_.axes, cell);
    row.controller = c;
    row.note = note;
    sim::ControllerStats& cs = row.stats;
    cs.name = names_[c];
    cs.runs = agg_.runs();
    cs.runs_at_limit = agg_.at_limit(c);
    cs.diverged = agg_.diverged(c);
    cs.nonfinite = agg_.nonfinite(c);
    cs.unbuildable = agg_.unbuildable(c);
    for (std::size_t j = 0; j < L.joints; ++j) {
      const auto st = [&](std::size_t f) {
        res_.exact_quantiles = res_.exact_quantiles && agg_.at(c, j, f).exact();
        return RunAggregate::stat(agg_.at(c, j, f));
      };
      cs.joints.push_back({st(kRmsE), st(kRmsU), st(kEM), st(kEF), st(kUPeakCmd)});
    }
    res_.rows.push_back(std::move(row));
  }
  agg_.reset();
}

}  // namespace snarc::studies
