// tune: what snarc tune searches and how (sim::TuneSpec). The decision variables are checked
// here with the tuner's own rules (snarc/tune/variables.hpp): name and joint, finite bounds,
// lower <= upper, validity, log scale, (26) and the sampled-time rule at this scenario's Ts.
#include <set>
#include <string>

#include "schema.hpp"
#include "snarc/tune/variables.hpp"

namespace snarc::io::detail {

namespace {

// "file:line: tune.bounds.NAME": where the tuner's own messages point.
std::string where_of(const Value& v) {
  const YAML::Mark mk = v.node().Mark();
  std::string w = v.context().file.empty() ? std::string("<scenario>") : v.context().file;
  if (!mk.is_null()) w += ":" + std::to_string(mk.line + 1);
  return w + ": " + v.path();
}

// Each entry of a NAME: value mapping, with the name checked (unknown, joint index) and once only.
template <class F>
void each_variable(const Value& v, std::size_t joints, F&& fn) {
  if (!v.is_map()) v.fail_allowed("a mapping NAME: value (NAME like Lambda or K1[0])");
  if (v.node().IsNull()) return;
  std::set<std::string> seen;
  for (auto it = v.node().begin(); it != v.node().end(); ++it) {
    const Value key(v.context(), it->first, v.path());
    if (!it->first.IsScalar()) key.fail("a non-scalar key", "a parameter name like Lambda or K1[0]");
    const std::string name = it->first.Scalar();
    const Value item(v.context(), it->second, child_path(v.path(), name));
    const tune::vars::Family* f = nullptr;
    long joint = -1;
    if (std::string why = tune::vars::parse_name(name, joints, f, joint); !why.empty()) item.fail_detail(why);
    if (!seen.insert(name).second) item.fail("'" + name + "' a second time", "each parameter once");
    fn(name, *f, item);
  }
}

}  // namespace

void read_tune(const Value& v, sim::Scenario& s) {
  sim::TuneSpec& t = s.tune;
  const Map m(v, {"controller", "fix", "bounds", "choices", "objective", "robust", "weight_rms", "weight_tv", "settle",
                   "draws", "holdout", "evals", "time", "seed", "margin", "global", "local", "global_fraction"});
  t.present = true;
  if (m.has("controller")) {
    const Value c = m.get("controller");
    t.controller = c.string();
    bool snarc = false, found = false;
    std::string names;
    for (const auto& spec : s.controllers) {
      names += std::string(names.empty() ? "" : ", ") + spec.name;
      if (spec.name == t.controller) {
        found = true;
        snarc = spec.type == sim::ControllerType::Snarc;
      }
    }
    if (!found) c.fail_allowed("the name of a controller of this scenario (" + names + ")");
    if (!snarc) c.fail_allowed("a snarc controller (only those are tuned)");
  }
  static const char* const kObjectives[] = {"e_f", "task_rms", "e_M_after", "rms_u", "worst_e_f"};
  static const char* const kRobust[] = {"mean", "worst"};
  static const char* const kGlobal[] = {"crs2", "esch", "mlsl", "none"};
  static const char* const kLocal[] = {"bobyqa", "sbplx", "none"};
  if (m.has("objective")) t.objective = kObjectives[m.get("objective").choice({"e_f", "task_rms", "e_M_after", "rms_u", "worst_e_f"})];
  if (m.has("robust")) t.robust = kRobust[m.get("robust").choice({"mean", "worst"})];
  if (m.has("global")) t.global = kGlobal[m.get("global").choice({"crs2", "esch", "mlsl", "none"})];
  if (m.has("local")) t.local = kLocal[m.get("local").choice({"bobyqa", "sbplx", "none"})];
  m.number("weight_rms", t.weight_rms, non_negative());
  m.number("weight_tv", t.weight_tv, non_negative());
  m.number("settle", t.settle, non_negative());
  m.number("time", t.time, non_negative());
  m.number("global_fraction", t.global_fraction, closed(0.0, 1.0));
  m.number("margin", t.margin, Range{0.0, 2.0, true, true, false});
  if (m.has("draws")) t.draws = static_cast<std::size_t>(m.get("draws").integer(1, 100000));
  if (m.has("holdout")) t.holdout = static_cast<std::size_t>(m.get("holdout").integer(0, 100000));
  if (m.has("evals")) t.evals = static_cast<std::size_t>(m.get("evals").integer(1, 100000000));
  m.uint64("seed", t.seed);

  const std::size_t n = s.joints();
  const double ts = s.sample_period;
  if (m.has("bounds"))
    each_variable(m.get("bounds"), n, [&](const std::string& name, const tune::vars::Family& f, const Value& item) {
      if (!item.is_seq() || item.size() != 2) item.fail_allowed("[lower, upper] (two numbers)");
      const double lo = item.at(0).number(any_number()), hi = item.at(1).number(any_number());
      if (std::string why = tune::vars::check_bound(f, lo, hi, ts, t.margin); !why.empty()) item.fail_detail(why);
      t.bounds.push_back({name, lo, hi, where_of(item)});
    });
  if (m.has("fix"))
    each_variable(m.get("fix"), n, [&](const std::string& name, const tune::vars::Family& f, const Value& item) {
      const double x = item.number(any_number());
      for (const auto& b : t.bounds)
        if (b.name == name) item.fail_detail("'" + name + "' is also in tune.bounds: a variable is either fixed or searched");
      if (std::string why = tune::vars::check_fix(f, x, ts, t.margin); !why.empty()) item.fail_detail(why);
      t.fixes.push_back({name, x, where_of(item)});
    });
  if (m.has("choices")) {
    const Map c(m.get("choices"), {"count"});
    if (c.has("count")) {
      const Value list = c.get("count");
      if (!list.is_seq() || list.size() == 0) list.fail_allowed("a non-empty sequence of network widths, e.g. [16, 32, 64]");
      for (std::size_t i = 0; i < list.size(); ++i)
        t.count_choices.push_back(static_cast<double>(list.at(i).integer(1, 256)));
    }
  }
}

}  // namespace snarc::io::detail
