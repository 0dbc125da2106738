// snarc tune's options from text: flags parsed and named in every message.
#include "tune_options.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace snarc::app {

namespace {

[[noreturn]] void bad(const std::string& msg) { throw std::invalid_argument(msg); }

double number(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') bad(where + ": '" + text + "' is not a number");
  return v;
}

// "NAME=REST" -> (NAME, REST).
std::pair<std::string, std::string> name_value(const std::string& text, const char* flag, const char* form) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) bad(std::string(flag) + " " + text + ": expected " + form);
  return {text.substr(0, eq), text.substr(eq + 1)};
}

// The index of `v` in `allowed` (the command line's choices), else the message.
std::size_t choice(const std::string& v, const char* flag, const std::vector<std::string>& allowed) {
  std::string list;
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    if (v == allowed[i]) return i;
    list += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + allowed[i];
  }
  bad(std::string(flag) + ": found '" + v + "', allowed " + list);
}

std::string fnv_hex(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

// "K1[0]" -> "K1".
std::string family_of(const std::string& name) { return name.substr(0, name.find('[')); }

// Drops the entries named `cli_name`, or of its family when it names no joint.
template <class T>
void drop_overridden(std::vector<T>& v, const std::string& cli_name) {
  const bool whole = cli_name.find('[') == std::string::npos;
  std::erase_if(v, [&](const T& e) { return e.name == cli_name || (whole && family_of(e.name) == cli_name); });
}

}  // namespace

tune::TuneOptions to_options(const TuneCli& c, sim::TuneSpec t) {
  const auto given = [&c](const char* name) { return !c.given || c.given(name); };
  if (!c.base.controller.empty()) t.controller = c.base.controller;
  if (given("evals")) t.evals = c.evals;
  if (given("time")) t.time = c.time_s;
  if (given("draws")) t.draws = c.draws;
  if (given("holdout")) t.holdout = c.holdout;
  if (given("weight-rms")) t.weight_rms = c.weight_rms;
  if (given("weight-tv")) t.weight_tv = c.weight_tv;
  if (given("settle")) t.settle = c.settle;
  if (given("margin")) t.margin = c.margin;
  if (given("global-fraction")) t.global_fraction = c.global_fraction;
  if (given("seed")) t.seed = c.seed;
  // Choices are checked here too: the Python module passes them as text.
  const std::vector<std::string> robusts{"mean", "worst"}, objectives{"e_f", "task_rms", "e_M_after", "rms_u", "worst_e_f"},
      globals{"crs2", "esch", "mlsl", "none"}, locals{"bobyqa", "sbplx", "none"};
  if (given("robust")) t.robust = robusts[choice(c.robust, "--robust", robusts)];
  if (given("objective")) t.objective = objectives[choice(c.objective, "--objective", objectives)];
  if (given("global")) t.global = globals[choice(c.global, "--global", globals)];
  if (given("local")) t.local = locals[choice(c.local, "--local", locals)];
  for (const std::string& f : c.fixes) {
    const auto [n, v] = name_value(f, "--fix", "NAME=VALUE, e.g. kd=30");
    drop_overridden(t.fixes, n);
    drop_overridden(t.bounds, n);
    t.fixes.push_back({n, number(v, "--fix " + f)});
  }
  for (const std::string& b : c.bounds) {
    const auto [n, v] = name_value(b, "--bound", "NAME=LO:HI, e.g. Lambda=5:100");
    const auto colon = v.find(':');
    if (colon == std::string::npos) bad("--bound " + b + ": expected NAME=LO:HI, e.g. Lambda=5:100");
    drop_overridden(t.fixes, n);
    drop_overridden(t.bounds, n);
    t.bounds.push_back({n, number(v.substr(0, colon), "--bound " + b), number(v.substr(colon + 1), "--bound " + b)});
  }
  if (!c.choices.empty()) t.count_choices.clear();
  for (const std::string& ch : c.choices) {
    const auto [n, v] = name_value(ch, "--choices", "count=A,B,..., e.g. count=16,32,64");
    if (n != "count") bad("--choices " + ch + ": only the network width 'count' takes a set of choices");
    std::stringstream ss(v);
    std::string item;
    while (std::getline(ss, item, ',')) t.count_choices.push_back(number(item, "--choices " + ch));
    if (t.count_choices.empty()) bad("--choices " + ch + ": no values");
  }
  tune::TuneOptions o = tune::options_from_spec(t);
  // --tie K1,Lambda (repeatable); "none" unties every family; not given: the tuner's default.
  if (given("tie")) {
    o.tie.emplace();
    for (const std::string& item : c.tie) {
      std::stringstream ss(item);
      std::string name;
      while (std::getline(ss, name, ','))
        if (name != "none" && !name.empty()) o.tie->push_back(name);
    }
  }
  o.threads = static_cast<unsigned>(c.threads);
  return o;
}

std::string tune_fingerprint(const tune::TuneOptions& opt, const std::string& input_yaml) {
  return opt.fingerprint() + ";scenario=" + fnv_hex(input_yaml);
}

}  // namespace snarc::app
