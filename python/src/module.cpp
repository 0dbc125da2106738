// snarc._snarc: the Python face of the library. Controller (the core, any compiled size),
// Scenario (snarc::io), simulate / montecarlo / sweep / tune (the library functions the CLI
// calls, GIL released), Plant (the simulator's plant, stepped from Python), report texts (snarc::report).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cstring>
#include <exception>
#include <memory>
#include <thread>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "commands.hpp"
#include "sizes.hpp"
#include "snarc/io/scenario_io.hpp"
#include "snarc/report/montecarlo_report.hpp"
#include "snarc/report/report.hpp"
#include "snarc/report/sweep_report.hpp"
#include "snarc/report/tune_report.hpp"
#include "snarc/sim/montecarlo.hpp"
#include "snarc/studies/montecarlo.hpp"
#include "snarc/studies/records.hpp"
#include "snarc/studies/runner.hpp"
#include "snarc/studies/sweep.hpp"
#include "snarc/sim/simulator.hpp"
#include "snarc/tune/tune.hpp"
#include "tune_options.hpp"

namespace snarc::py {
namespace {

using pyb::arg;

// ---- Controller ------------------------------------------------------------------------

[[noreturn]] void bad_joints(std::size_t n) {
  throw pyb::value_error("n_joints: found " + std::to_string(n) + ", allowed one of " + size_list(joint_counts()) +
                         " (the compiled joint counts)");
}

std::unique_ptr<AnyController> new_controller(std::size_t n, std::size_t neurons, bool single) {
  std::unique_ptr<AnyController> c;
  if (!sim::dispatch_joints(n, [&](auto nc) { c = make_controller<decltype(nc)::value>(neurons, single); }))
    bad_joints(n);
  return c;
}

// The scenario-sized objects: controller of an entry, plant, reference.
template <class T, class F>
std::unique_ptr<T> for_scenario(const sim::Scenario& s, F&& make) {
  std::unique_ptr<T> out;
  if (!sim::dispatch_joints(s.joints(), [&](auto nc) { out = make(nc); })) bad_joints(s.joints());
  return out;
}

bool scalar_single(const std::string& scalar) {
  if (scalar == "float64" || scalar == "double") return false;
  if (scalar == "float32" || scalar == "float") return true;
  throw pyb::value_error("scalar: found '" + scalar + "', allowed float64 or float32");
}

struct Controller {
  std::unique_ptr<AnyController> impl;
};

// The index of a controller entry named by None (the first snarc entry), a name or an index.
std::size_t controller_index(const sim::Scenario& s, pyb::handle which, bool snarc_only) {
  std::string names;
  for (const auto& c : s.controllers) names += (names.empty() ? "" : ", ") + c.name;
  if (which.is_none()) {
    for (std::size_t i = 0; i < s.controllers.size(); ++i)
      if (!snarc_only || s.controllers[i].type == sim::ControllerType::Snarc) return i;
    throw pyb::value_error("controller: the scenario has no controller of type snarc (it has " + names + ")");
  }
  if (pyb::isinstance<pyb::int_>(which)) {
    const long long i = which.cast<long long>();
    if (i < 0 || static_cast<std::size_t>(i) >= s.controllers.size())
      throw pyb::value_error("controller: index " + std::to_string(i) + " out of range 0.." +
                             std::to_string(static_cast<long long>(s.controllers.size()) - 1));
    return static_cast<std::size_t>(i);
  }
  const std::string want = pyb::str(which).cast<std::string>();
  for (std::size_t i = 0; i < s.controllers.size(); ++i)
    if (s.controllers[i].name == want) return i;
  // The CLI's wording (snarc run --controller).
  throw pyb::value_error("--controller: found '" + want + "', allowed one of " + names);
}

void bind_controller(pyb::module_& m) {
  pyb::class_<Controller>(m, "Controller", R"doc(
The paper's saturated neural adaptive robust output-feedback controller (10)-(16), one sample
per step() call, run by the header-only C++ core at a compiled size.

Controller(n_joints, neurons, scalar="float64", **params)
  n_joints: N, one of snarc.joint_counts; neurons: network capacity l, one of
  snarc.capacities; scalar: "float64" or "float32" (arrays passed to step() must have it).
  params: staged parameters (see set()); call configure() to validate and take them.
)doc")
      .def(pyb::init([](std::size_t n, std::size_t neurons, const std::string& scalar, const pyb::kwargs& kw) {
             auto c = std::make_unique<Controller>();
             c->impl = new_controller(n, neurons, scalar_single(scalar));
             c->impl->set(kw);
             return c;
           }),
           arg("n_joints"), arg("neurons"), arg("scalar") = "float64")
      .def_static(
          "from_scenario",
          [](const sim::Scenario& s, pyb::handle which, const std::string& scalar) {
            const std::size_t i = controller_index(s, which, true);
            auto c = std::make_unique<Controller>();
            c->impl = for_scenario<AnyController>(
                s, [&](auto nc) { return controller_from_scenario<decltype(nc)::value>(s, i); });
            if (scalar_single(scalar)) {
              // The same parameters, converted to float32 entry by entry.
              auto f = new_controller(c->impl->joints(), c->impl->capacity(), true);
              f->set(c->impl->params());
              f->configure();
              c->impl = std::move(f);
            }
            return c;
          },
          arg("scenario"), arg("controller") = pyb::none(), arg("scalar") = "float64", R"doc(
The controller of a scenario entry (None: the first of type snarc; a name; an index), with the
parameters the simulator builds from it (network designed along the reference, certificate),
configured. Capacity: the smallest compiled one holding network.count.)doc")
      .def_property_readonly("n_joints", [](const Controller& c) { return c.impl->joints(); }, "N")
      .def_property_readonly("neurons", [](const Controller& c) { return c.impl->capacity(); }, "network capacity l")
      .def_property_readonly("scalar", [](const Controller& c) { return c.impl->single() ? "float32" : "float64"; })
      .def_property_readonly("dtype",
                             [](const Controller& c) {
                               return c.impl->single() ? pyb::dtype::of<float>() : pyb::dtype::of<double>();
                             })
      .def_property_readonly("configured", [](const Controller& c) { return c.impl->configured(); })
      .def(
          "set", [](Controller& c, const pyb::kwargs& kw) { c.impl->set(kw); },
          R"doc(Stage parameters (names and units as the scenario file's snarc entry):
error_sat, control_sat: {kind, M, L} (M, L a number or one per joint) or a list of N such dicts;
  kind identity | tanh | linear_tanh; error_sat in rad, control_sat in output units (V).
K1: number, (N,) diagonal or (N, N) SPD; Lambda, kd (1/s), Gamma_W, output_limit (V): number or (N,);
gamma_alpha, nu, alpha_bar, alpha0, sigma_sup, sigma_sup1: numbers;
gamma_d: number or {gamma0, gamma_inf, tau (s)}; weight_set: {kind row_ball|box|frobenius, bound};
network: {count, centres (count, 3N) scaled coordinates, width (count,) or number, gain (3N,),
  offset (3N,)}; safety: {input_limit, jump_limit (rad), max_sample_period (s), hold_limit};
allow_uncertified: bool. Takes effect at configure().)doc")
      .def_property_readonly("params", [](const Controller& c) { return c.impl->params(); },
                             "The staged parameters as a dict accepted by set() / the constructor.")
      .def(
          "configure",
          [](Controller& c, const pyb::kwargs& kw) {
            c.impl->set(kw);
            c.impl->configure();
          },
          "Stage **params (if any), then validate and take them: ValueError with the core's validate() message.")
      .def(
          "reset", [](Controller& c, pyb::handle q0) { c.impl->reset(q0); }, arg("q0"),
          "Start at the measured position q0 (rad), ndarray (N,) of the controller's dtype.")
      .def(
          "step",
          [](Controller& c, double t, double ts, pyb::handle q, pyb::handle q_d, pyb::handle qd_d, pyb::handle qdd_d,
             pyb::handle out) { return c.impl->step(t, ts, q, q_d, qd_d, qdd_d, out); },
          arg("t"), arg("ts"), arg("q"), arg("q_d"), arg("qd_d"), arg("qdd_d"), arg("out") = pyb::none(),
          R"doc(
One sample: t (s, non-decreasing), ts (s, sample period), measured q (rad), desired q_d (rad),
qd_d (rad/s), qdd_d (rad/s^2): C-contiguous ndarrays (N,) of the controller's dtype (TypeError
for another type or dtype, ValueError for another shape or layout). Returns u (N,) in output
units, |u_i| <= output_limit_i; written into `out` when given. A sample the core rejects (NaN,
out of range, time backwards, jump, bad ts) raises snarc.SampleRejected (a ValueError) with the
core's message after the core's own bookkeeping; the command it holds is last_u.)doc")
      .def_property_readonly("terms", [](const Controller& c) { return c.impl->terms(); },
                             "The last step's StepTerms: e, z, q_hat (rad), q_hat_dot (rad/s), r_hat, u_feedback, "
                             "u_network, u_robust, u_unclamped (V), w_row_norm (N,) and alpha_hat, sigma_norm, "
                             "gamma_d (numbers).")
      .def("certificate", [](const Controller& c) { return c.impl->certificate(); },
           "The a priori output bound of the staged parameters: bound, feedback, network, robust (N,) in output "
           "units; bounded, within_limit.")
      .def_property_readonly("counters", [](const Controller& c) { return c.impl->counters(); },
                             "steps, rejected, clamp_count, sigma_cap_count, bad_in_row.")
      .def_property_readonly("last_u", [](const Controller& c) { return c.impl->last_u(); },
                             "The last command output (N,), held after a rejected sample.")
      .def_property_readonly("last_status", [](const Controller& c) { return c.impl->last_status(); },
                             "The last step's core status code (0 = ok).")
      .def("__repr__", [](const Controller& c) {
        return "snarc.Controller(n_joints=" + std::to_string(c.impl->joints()) +
               ", neurons=" + std::to_string(c.impl->capacity()) + ", scalar=\"" +
               (c.impl->single() ? "float32" : "float64") + "\")";
      });
}

// ---- Scenario, simulate, montecarlo -------------------------------------------------------

// The CLI's scenario source (apps/snarc/scenario_source.cpp): a file, "builtin:<name>" or ""
// for the built-in paper scenario; and, for Python, YAML text (anything with a newline).
sim::Scenario load(const std::string& source, const std::vector<std::string>& sets) {
  if (source.find('\n') != std::string::npos) return io::load_scenario_text(source, "<text>", sets);
  app::Options o;
  o.scenario = source;
  o.sets = sets;
  return app::load(o);
}

// A finished simulation: the scenario it ran and every run, owned together.
struct Simulation {
  sim::Scenario scenario;
  std::vector<sim::RunResult> runs;
};

struct Run {
  std::shared_ptr<const Simulation> owner;
  std::size_t index = 0;
  const sim::RunResult& r() const { return owner->runs[index]; }
};

// A read-only array over `v` (no copy), kept alive by `base`.
pyb::array view(const std::vector<double>& v, std::size_t cols, bool matrix, pyb::handle base) {
  const auto rows = static_cast<pyb::ssize_t>(cols ? v.size() / cols : 0);
  pyb::array a = matrix ? pyb::array(pyb::dtype::of<double>(), {rows, static_cast<pyb::ssize_t>(cols)},
                                     {static_cast<pyb::ssize_t>(cols * sizeof(double)), pyb::ssize_t(sizeof(double))},
                                     v.data(), base)
                        : pyb::array(pyb::dtype::of<double>(), {rows}, {pyb::ssize_t(sizeof(double))}, v.data(), base);
  pyb::detail::array_proxy(a.ptr())->flags &= ~pyb::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// The series fields, named as the CSV columns (without joint suffix and unit).
const std::vector<double>& field(const sim::Series& s, const std::string& name, std::size_t& cols, bool& matrix) {
  matrix = true;
  cols = s.joints;
  if (name == "t" || name == "alpha") {
    matrix = false;
    cols = 1;
    return name == "t" ? s.t : s.alpha;
  }
  if (name == "p" || name == "p_d") {
    cols = 2;
    return name == "p" ? s.p : s.p_d;
  }
  const std::pair<const char*, const std::vector<double>*> per_joint[] = {
      {"q", &s.q},         {"q_d", &s.q_d},     {"e", &s.e},           {"q_meas", &s.q_meas},
      {"q_hat", &s.q_hat}, {"q_hat_dot", &s.q_hat_dot}, {"u_cmd", &s.u_cmd}, {"u_applied", &s.u_applied},
      {"w_norm", &s.w_norm}};
  for (const auto& [n, v] : per_joint)
    if (name == n) return *v;
  throw pyb::key_error(name);
}

const char* const kSeriesNames[] = {"t",      "q",     "q_d",       "e",     "q_meas",    "q_hat", "q_hat_dot",
                                    "u_cmd",  "u_applied", "w_norm", "alpha", "p",      "p_d"};

void bind_results(pyb::module_& m) {
  pyb::class_<Run>(m, "Run", R"doc(
One controller's closed-loop run. Series are read-only ndarrays over the C++ results (no copy),
named as the CSV columns (docs/outputs.md): t (K,) s; q, q_d, e, q_meas, q_hat (K, N) rad;
q_hat_dot (K, N) rad/s; u_cmd, u_applied (K, N) V (N m without motors); w_norm (K, N) and
alpha (K,) (NaN for baselines); p, p_d (K, 2) m (planar arms; else (0, 2)).)doc")
      .def_property_readonly("name", [](const Run& r) { return r.r().controller; })
      .def_property_readonly("type", [](const Run& r) { return r.r().type; })
      .def_property_readonly("completed", [](const Run& r) { return r.r().completed; })
      .def_property_readonly("error", [](const Run& r) { return r.r().error; })
      .def_property_readonly("t_end", [](const Run& r) { return r.r().t_end; }, "s")
      .def_property_readonly("joints", [](const Run& r) { return r.r().series.joints; })
      .def_property_readonly("has_task", [](const Run& r) { return r.r().has_task; })
      .def_property_readonly("index", [](const Run& r) { return r.index; }, "position in the simulation's runs")
      .def("series_csv", [](const Run& r) {
        return report::series_csv(r.r(), r.owner->scenario.plant.motors_enabled ? "V" : "N m");
      }, "The CSV text `snarc run -o` writes as series_<name>.csv (the reference is reference_csv()).")
      .def("reference_csv", [](const Run& r) { return report::reference_csv(r.r()); },
           "The CSV text of the reference this run followed (t, q_d, x_d, y_d): `snarc run -o`'s reference.csv.")
      .def_property_readonly_static("series_names", [](pyb::handle) {
        std::vector<std::string> v(std::begin(kSeriesNames), std::end(kSeriesNames));
        return v;
      })
      .def("__getitem__", [](pyb::object self, const std::string& name) {
        const Run& r = self.cast<const Run&>();
        std::size_t cols = 0;
        bool matrix = false;
        const std::vector<double>& v = field(r.r().series, name, cols, matrix);
        return view(v, cols, matrix, self);
      }, "A series by its CSV name, e.g. run['u_cmd'].");
  // Each series also as an attribute.
  auto cls = pyb::reinterpret_borrow<pyb::object>(m.attr("Run"));
  for (const char* n : kSeriesNames) {
    const std::string name = n;
    cls.attr(n) = pyb::module_::import("builtins").attr("property")(pyb::cpp_function([name](pyb::object self) {
      const Run& r = self.cast<const Run&>();
      std::size_t cols = 0;
      bool matrix = false;
      const std::vector<double>& v = field(r.r().series, name, cols, matrix);
      return view(v, cols, matrix, self);
    }));
  }

  pyb::class_<Simulation, std::shared_ptr<Simulation>>(m, "_Simulation")
      .def_property_readonly("runs", [](const std::shared_ptr<Simulation>& s) {
        std::vector<Run> out;
        for (std::size_t i = 0; i < s->runs.size(); ++i) out.push_back(Run{s, i});
        return out;
      })
      .def("indices_json", [](const Simulation& s) { return report::indices_json(s.scenario, s.runs); },
           "The text `snarc run -o` writes as indices.json.")
      .def("markdown_table", [](const Simulation& s) { return report::markdown_table(s.scenario, s.runs); },
           "The Table-I-like Markdown table `snarc run` prints.")
      .def_property_readonly("scenario", [](const Simulation& s) { return s.scenario; });
}

// A Python progress callback called from C++ work that runs with the GIL released: each call
// re-acquires the GIL. An exception it raises (or a KeyboardInterrupt: pending signals are
// checked at every call, with or without a callback) sets the stop flag the work polls, and
// rethrow() raises it once the work has returned. The work's threads are joined in between,
// so nothing unwinds through them.
class Callback {
 public:
  explicit Callback(pyb::object f) : f_(std::move(f)) {}
  template <class... A>
  void operator()(A... a) {
    if (stop_.load()) return;
    pyb::gil_scoped_acquire g;
    try {
      if (PyErr_CheckSignals() != 0) throw pyb::error_already_set();
      if (!f_.is_none()) f_(a...);
    } catch (...) {
      err_ = std::current_exception();
      stop_.store(true);
    }
  }
  const std::atomic<bool>* stop_flag() const { return &stop_; }
  /// With the GIL held.
  void rethrow() const {
    if (err_) std::rethrow_exception(err_);
  }

 private:
  pyb::object f_;
  std::atomic<bool> stop_{false};
  std::exception_ptr err_;
};

// Runs a study on `threads` threads with the GIL released; progress(done, total).
studies::StudyOutcome run_study(const char* verb, const studies::StudyPlan& plan, unsigned threads,
                                const pyb::object& progress, studies::Sink& sink) {
  Callback cb(progress);
  studies::StudyOptions opt;
  opt.threads = threads;
  opt.stop = cb.stop_flag();
  opt.progress = [&cb](const studies::Progress& p) { cb(p.done, p.total); };
  studies::StudyOutcome r;
  {
    pyb::gil_scoped_release release;
    r = studies::run(plan, opt, sink);
  }
  cb.rethrow();
  if (!r.complete) throw std::runtime_error(std::string(verb) + ": the study stopped before every item was folded");
  return r;
}

void bind_scenario_fns(pyb::module_& m) {
  pyb::class_<sim::Scenario>(m, "Scenario", R"doc(
A validated scenario (snarc::io): every default filled in. show() is the YAML `snarc show` prints;
to_dict() the same as a dict.)doc")
      .def_readonly("name", &sim::Scenario::name)
      .def_readonly("source", &sim::Scenario::source)
      .def_property_readonly("joints", &sim::Scenario::joints, "N")
      .def_readonly("sample_period", &sim::Scenario::sample_period, "s")
      .def_readonly("duration", &sim::Scenario::duration, "s")
      .def_readonly("final_window", &sim::Scenario::final_window, "s")
      .def_property_readonly("controllers",
                             [](const sim::Scenario& s) {
                               std::vector<std::string> v;
                               for (const auto& c : s.controllers) v.push_back(c.name);
                               return v;
                             }, "controller names, in order")
      .def("show", [](const sim::Scenario& s) { return io::dump_scenario(s); })
      .def("check", [](const sim::Scenario& s) { return sim::check_scenario(s); },
           "\"\" when every part can be built, else the message simulate() would raise.")
      .def(
          "reference",
          [](const sim::Scenario& s, double t) {
            std::vector<double> q, qd, qdd;
            sim::reference_at(s, t, q, qd, qdd);
            return pyb::make_tuple(pyb::array_t<double>(static_cast<pyb::ssize_t>(q.size()), q.data()),
                                   pyb::array_t<double>(static_cast<pyb::ssize_t>(qd.size()), qd.data()),
                                   pyb::array_t<double>(static_cast<pyb::ssize_t>(qdd.size()), qdd.data()));
          },
          arg("t"), "The desired trajectory at t (s): (q_d rad, qd_d rad/s, qdd_d rad/s^2), each (N,).")
      .def("__repr__", [](const sim::Scenario& s) {
        return "snarc.Scenario('" + s.name + "', joints=" + std::to_string(s.joints()) + ")";
      });

  m.def("_load_scenario", &load, arg("source"), arg("overrides") = std::vector<std::string>{});

  m.def(
      "_simulate",
      [](const sim::Scenario& s, pyb::handle which, bool record_series, const pyb::object& progress) {
        auto out = std::make_shared<Simulation>();
        out->scenario = s;
        if (!which.is_none()) {
          const std::size_t i = controller_index(s, which, false);
          out->scenario.controllers = {s.controllers[i]};
        }
        sim::RunOptions opt;
        opt.record_series = record_series;
        if (!progress.is_none())
          opt.progress = [progress](double f) {
            pyb::gil_scoped_acquire g;
            progress(f);
          };
        {
          pyb::gil_scoped_release release;
          out->runs = sim::simulate_all(out->scenario, opt);
        }
        return out;
      },
      arg("scenario"), arg("controller") = pyb::none(), arg("record_series") = true, arg("progress") = pyb::none());

  // snarc montecarlo's library calls (apps/snarc/cmd_montecarlo.cpp): the studies engine's
  // Monte Carlo plan and sink; the CSV rows as the CLI streams them, kept in memory.
  m.def(
      "_montecarlo",
      [](const sim::Scenario& s, std::size_t runs, std::uint64_t seed, unsigned threads, const pyb::object& progress) {
        if (runs < 1) throw pyb::value_error("runs: found 0, allowed >= 1");
        const std::string yaml = io::dump_scenario(s);
        const studies::StudyPlan plan = studies::montecarlo_plan(s, runs, seed, yaml);
        const studies::RecordLayout L{s.controllers.size(), s.joints()};
        std::string csv = report::montecarlo_csv_header(s), line;
        studies::MonteCarloSink sink(s, [&](std::size_t k, const double* rec) {
          line.clear();
          for (std::size_t c = 0; c < L.controllers; ++c)
            for (std::size_t j = 0; j < L.joints; ++j)
              report::append_montecarlo_csv_row(line, k, s.controllers[c].name, j, rec + L.joint_at(c, j),
                                                studies::status_of(L, c, rec) == studies::kCompleted,
                                                rec[L.at(c) + 2]);
          csv += line;
        });
        const studies::StudyOutcome r = run_study("montecarlo", plan, threads, progress, sink);
        const sim::MonteCarloResult res = sink.result();
        return pyb::make_tuple(report::montecarlo_json(s, res, seed), report::montecarlo_table(s, res, seed), csv,
                               r.failed);
      },
      arg("scenario"), arg("runs"), arg("seed") = 1, arg("threads") = 0, arg("progress") = pyb::none());

  // snarc sweep's library calls (apps/snarc/cmd_sweep.cpp): every cell is the source loaded
  // with the overrides and the cell's grid values, as on the command line.
  m.def(
      "_sweep",
      [](const std::string& source, const std::vector<std::string>& sets, const std::vector<std::string>& grids,
         std::size_t draws, std::uint64_t seed, unsigned threads, bool force, const pyb::object& progress) {
        studies::SweepSpec spec;
        for (const std::string& g : grids) spec.axes.push_back(studies::parse_grid(g));
        spec.draws = draws;
        spec.seed = seed;
        spec.force = force;
        const studies::ScenarioMaker make = [source, sets](const std::vector<std::string>& extra) {
          std::vector<std::string> all = sets;
          all.insert(all.end(), extra.begin(), extra.end());
          return load(source, all);
        };
        sim::Scenario base;
        studies::StudyPlan plan;
        {
          // Every grid value is loaded once before any run: long for big grids.
          pyb::gil_scoped_release release;
          base = studies::validate_sweep(spec, make);
          if (std::string e = sim::check_scenario(base); !e.empty()) throw std::invalid_argument(e);
          plan = studies::sweep_plan(spec, make, base, io::dump_scenario(base));
        }
        studies::SweepSink sink(spec, make, base);
        const studies::StudyOutcome r = run_study("sweep", plan, threads, progress, sink);
        const sim::SweepResult& res = sink.result();
        return pyb::make_tuple(report::sweep_json(base, res), report::sweep_table(base, res),
                               report::sweep_csv(base, res), r.failed, base);
      },
      arg("source"), arg("overrides"), arg("grids"), arg("draws") = 0, arg("seed") = 1, arg("threads") = 0,
      arg("force") = false, arg("progress") = pyb::none());

  // snarc tune's library call (apps/snarc/cmd_tune.cpp) with the options as the CLI's text.
  m.def(
      "_tune",
      [](const sim::Scenario& s, const pyb::dict& kw, const pyb::object& progress) {
        app::TuneCli c;
        const auto text = [&kw](const char* k, std::string& v) {
          if (kw.contains(k)) v = kw[k].cast<std::string>();
        };
        const auto list = [&kw](const char* k, std::vector<std::string>& v) {
          if (kw.contains(k)) v = kw[k].cast<std::vector<std::string>>();
        };
        text("controller", c.base.controller);
        text("robust", c.robust);
        text("objective", c.objective);
        text("global", c.global);
        text("local", c.local);
        list("fix", c.fixes);
        list("bound", c.bounds);
        list("choices", c.choices);
        list("tie", c.tie);
        if (kw.contains("evals")) c.evals = kw["evals"].cast<std::size_t>();
        if (kw.contains("draws")) c.draws = kw["draws"].cast<std::size_t>();
        if (kw.contains("holdout")) c.holdout = kw["holdout"].cast<std::size_t>();
        if (kw.contains("seed")) c.seed = kw["seed"].cast<std::uint64_t>();
        if (kw.contains("threads")) c.threads = kw["threads"].cast<int>();
        const std::pair<const char*, double*> numbers[] = {
            {"time", &c.time_s},        {"weight_rms", &c.weight_rms}, {"weight_tv", &c.weight_tv},
            {"settle", &c.settle},      {"margin", &c.margin},         {"global_fraction", &c.global_fraction}};
        for (const auto& [k, v] : numbers)
          if (kw.contains(k)) *v = kw[k].cast<double>();
        // A keyword given replaces the scenario's tune: value, as a flag does on the command line.
        c.given = [&kw](const char* name) {
          std::string k(name);
          for (char& ch : k)
            if (ch == '-') ch = '_';
          return kw.contains(k.c_str());
        };
        tune::TuneOptions opt = app::to_options(c, s.tune);
        if (std::string e = opt.validate(); !e.empty()) throw std::invalid_argument(e);
        const std::string input_yaml = io::dump_scenario(s);
        const std::string fingerprint = app::tune_fingerprint(opt, input_yaml);
        Callback cb(progress);
        opt.stop = cb.stop_flag();
        opt.progress = [&cb](const tune::Progress& p) { cb(p.evals, p.max_evals, p.best); };
        tune::TuneResult r;
        {
          pyb::gil_scoped_release release;
          r = tune::tune(s, opt);
        }
        cb.rethrow();
        const unsigned threads = opt.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : opt.threads;
        const std::size_t n = r.history.size(), nv = r.space.size();
        const auto sn = static_cast<pyb::ssize_t>(n);
        pyb::array_t<double> values({sn, static_cast<pyb::ssize_t>(nv)}), objective(sn), best_at(sn);
        pyb::array_t<bool> rejected(sn);
        std::vector<std::string> names, stages;
        for (const auto& v : r.space) names.push_back(v.name);
        for (std::size_t i = 0; i < n; ++i) {
          const tune::Evaluation& e = r.history[i];
          for (std::size_t k = 0; k < nv; ++k) values.mutable_at(i, k) = k < e.values.size() ? e.values[k] : 0.0;
          objective.mutable_at(i) = e.objective;
          best_at.mutable_at(i) = i < r.best_objective_at.size() ? r.best_objective_at[i] : e.objective;
          rejected.mutable_at(i) = e.rejected;
          stages.push_back(e.stage);
        }
        pyb::dict out;
        out["json"] = report::tune_json(r, opt, fingerprint, threads);
        out["table"] = report::tune_table(r.tuned, r);
        out["history_csv"] = tune::history_csv(r, fingerprint);
        out["tuned"] = r.tuned;
        out["controller"] = r.controller;
        out["names"] = names;
        out["values"] = values;
        out["objective"] = objective;
        out["best_objective"] = best_at;
        out["rejected"] = rejected;
        out["stage"] = stages;
        out["best"] = r.best;
        out["stop_reason"] = r.stop_reason;
        return out;
      },
      arg("scenario"), arg("options"), arg("progress") = pyb::none());

  pyb::class_<AnyPlant>(m, "Plant", R"doc(
The scenario's simulated plant, built by the simulator's own code (analytic arm, or MuJoCo),
stepped from Python: reset(q0, qd0), advance(t, h, u) holding u (V, or N m without motors) for
h s, then read q (rad), qd (rad/s), applied_torque (N m). True state: no encoder, no PWM.)doc")
      .def(pyb::init([](const sim::Scenario& s) -> std::unique_ptr<AnyPlant> {
             if (std::string e = sim::check_scenario(s); !e.empty()) throw pyb::value_error(e);
             return for_scenario<AnyPlant>(s, [&](auto nc) { return make_plant<decltype(nc)::value>(s); });
           }),
           arg("scenario"))
      .def_property_readonly("n_joints", &AnyPlant::joints)
      .def("reset", &AnyPlant::reset, arg("q0"), arg("qd0"), "q0 (rad), qd0 (rad/s): float64 ndarrays (N,)")
      .def("advance", &AnyPlant::advance, arg("t"), arg("h"), arg("u"), "From t (s) by h (s) holding u (N,).")
      .def_property_readonly("q", &AnyPlant::q)
      .def_property_readonly("qd", &AnyPlant::qd)
      .def_property_readonly("applied_torque", &AnyPlant::applied_torque);

  pyb::class_<AnyReference>(m, "Reference", R"doc(
The scenario's desired trajectory, built once (the simulator's ReferenceFn): ref(t) returns
(q_d rad, qd_d rad/s, qdd_d rad/s^2), float64 ndarrays (N,). period: s.)doc")
      .def(pyb::init([](const sim::Scenario& s) -> std::unique_ptr<AnyReference> {
             return for_scenario<AnyReference>(s, [&](auto nc) { return make_reference<decltype(nc)::value>(s); });
           }),
           arg("scenario"))
      .def_property_readonly("n_joints", &AnyReference::joints)
      .def_property_readonly("period", &AnyReference::period)
      .def("__call__", &AnyReference::at, arg("t"));
}

}  // namespace
}  // namespace snarc::py

PYBIND11_MODULE(_snarc, m) {
  namespace sp = snarc::py;
  m.doc() = "snarc: the saturated neural adaptive robust controller, simulator and studies (C++ core)";
  pybind11::register_exception<sp::SampleRejected>(m, "SampleRejected", PyExc_ValueError);
  static pybind11::exception<snarc::io::ScenarioError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const snarc::io::ScenarioError& e) {
      scenario_error(e.what());
    }
  });
  m.attr("joint_counts") = sp::joint_counts();
  m.attr("capacities") = sp::capacities();
  sp::bind_controller(m);
  sp::bind_results(m);
  sp::bind_scenario_fns(m);
}
