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

}  // namespace

tune::TuneOptions to_options(const TuneCli& c) {
  tune::TuneOptions o;
  o.controller = c.base.controller;
  o.max_evals = c.evals;
  o.max_time_s = c.time_s;
  o.draws = c.draws;
  o.holdout = c.holdout;
  o.weight_rms = c.weight_rms;
  o.weight_tv = c.weight_tv;
  o.settle_time = c.settle;
  o.stability_margin = c.margin;
  o.global_fraction = c.global_fraction;
  o.seed = c.seed;
  o.threads = static_cast<unsigned>(c.threads);
  o.robust = choice(c.robust, "--robust", {"mean", "worst"}) == 1 ? tune::Robust::Worst : tune::Robust::Mean;
  const tune::Objective objectives[] = {tune::Objective::FinalError, tune::Objective::TaskRms,
                                        tune::Objective::PeakAfter, tune::Objective::RmsU};
  o.objective = objectives[choice(c.objective, "--objective", {"e_f", "task_rms", "e_M_after", "rms_u"})];
  const tune::GlobalAlgo globals[] = {tune::GlobalAlgo::Crs2, tune::GlobalAlgo::Esch, tune::GlobalAlgo::Mlsl,
                                      tune::GlobalAlgo::None};
  o.global = globals[choice(c.global, "--global", {"crs2", "esch", "mlsl", "none"})];
  const tune::LocalAlgo locals[] = {tune::LocalAlgo::Bobyqa, tune::LocalAlgo::Sbplx, tune::LocalAlgo::None};
  o.local = locals[choice(c.local, "--local", {"bobyqa", "sbplx", "none"})];
  for (const std::string& f : c.fixes) {
    const auto [n, v] = name_value(f, "--fix", "NAME=VALUE, e.g. kd=30");
    o.fixes.push_back({n, number(v, "--fix " + f)});
  }
  for (const std::string& b : c.bounds) {
    const auto [n, v] = name_value(b, "--bound", "NAME=LO:HI, e.g. Lambda=5:100");
    const auto colon = v.find(':');
    if (colon == std::string::npos) bad("--bound " + b + ": expected NAME=LO:HI, e.g. Lambda=5:100");
    o.bounds.push_back({n, number(v.substr(0, colon), "--bound " + b), number(v.substr(colon + 1), "--bound " + b)});
  }
  for (const std::string& ch : c.choices) {
    const auto [n, v] = name_value(ch, "--choices", "count=A,B,..., e.g. count=16,32,64");
    if (n != "count") bad("--choices " + ch + ": only the network width 'count' takes a set of choices");
    std::stringstream ss(v);
    std::string item;
    while (std::getline(ss, item, ',')) o.count_choices.push_back(number(item, "--choices " + ch));
    if (o.count_choices.empty()) bad("--choices " + ch + ": no values");
  }
  return o;
}

std::string tune_fingerprint(const tune::TuneOptions& opt, const std::string& input_yaml) {
  return opt.fingerprint() + ";scenario=" + fnv_hex(input_yaml);
}

}  // namespace snarc::app
