// The compile-time sized implementations behind AnyController and AnyPlant. Included by one
// translation unit per joint count (controller_n2.cpp, controller_n6.cpp). Arguments are
// checked (type, dtype, shape, contiguity) and copied into the core's fixed-size arrays;
// everything else is the core's Controller, sim::build_snarc_params and the simulator's plant.
#pragma once

#include <cstring>
#include <limits>
#include <sstream>
#include <string>

#include "make_plant.hpp"  // src/sim: the simulator's plant factory and output limits
#include "bindings.hpp"
#include "sizes.hpp"
#include "snarc/core/controller.hpp"
#include "snarc/sim/reference.hpp"
#include "snarc/sim/snarc_builder.hpp"

namespace snarc::py {

namespace detail {

// NumPy's C layout of an ndarray and its descriptor (pybind11's proxies), for cheap checks.
inline const pyb::detail::PyArray_Proxy* arr(pyb::handle h) { return pyb::detail::array_proxy(h.ptr()); }

inline std::string shape_text(pyb::handle h) {
  return pyb::str(h.attr("shape")).cast<std::string>();
}

/// Checks `h` is a C-contiguous 1-D ndarray of n values of the native dtype of S; else
/// TypeError (not an array, wrong dtype) or ValueError (shape, layout), naming `what`.
template <class S>
const S* vector_data(pyb::handle h, const char* what, std::size_t n) {
  if (!pyb::isinstance<pyb::array>(h))
    throw pyb::type_error(std::string(what) + ": expected a numpy.ndarray of dtype " +
                          (sizeof(S) == 4 ? "float32" : "float64") + ", got " +
                          pyb::str(pyb::type::handle_of(h).attr("__name__")).cast<std::string>());
  const auto* a = arr(h);
  const auto* d = pyb::detail::array_descriptor_proxy(a->descr);
  const char want = sizeof(S) == 4 ? 'f' : 'd';
  if (d->type != want || d->byteorder == '>')
    throw pyb::type_error(std::string(what) + ": dtype " + pyb::str(h.attr("dtype")).cast<std::string>() +
                          ", expected " + (sizeof(S) == 4 ? "float32" : "float64") + " (the controller's scalar)");
  if (a->nd != 1 || static_cast<std::size_t>(a->dimensions[0]) != n)
    throw pyb::value_error(std::string(what) + ": shape " + shape_text(h) + ", expected (" + std::to_string(n) + ",)");
  if (!(a->flags & pyb::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_))
    throw pyb::value_error(std::string(what) + ": array is not contiguous (use numpy.ascontiguousarray)");
  return reinterpret_cast<const S*>(a->data);
}

template <class S, std::size_t N>
void read_vec(pyb::handle h, const char* what, core::Vec<S, N>& v) {
  std::memcpy(v.data(), vector_data<S>(h, what, N), N * sizeof(S));
}

template <class S, std::size_t N>
pyb::array_t<S> to_array(const core::Vec<S, N>& v) {
  pyb::array_t<S> a(static_cast<pyb::ssize_t>(N));
  std::memcpy(a.mutable_data(), v.data(), N * sizeof(S));
  return a;
}

// Parameter values from Python objects: numbers, per-joint vectors (a number broadcasts),
// matrices. Wrong shapes are ValueErrors naming the parameter.
inline pyb::array_t<double> as_doubles(pyb::handle h, const std::string& what) {
  try {
    return pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(h);
  } catch (const pyb::error_already_set&) {
    throw pyb::type_error(what + ": expected numbers");
  }
}

inline double number(pyb::handle h, const std::string& what) {
  if (!pyb::isinstance<pyb::float_>(h) && !pyb::isinstance<pyb::int_>(h) &&
      !pyb::hasattr(h, "__float__"))
    throw pyb::type_error(what + ": expected a number, got " +
                          pyb::str(pyb::type::handle_of(h).attr("__name__")).cast<std::string>());
  return h.cast<double>();
}

template <class S>
void per_joint(pyb::handle h, const std::string& what, std::size_t n, S* out) {
  const pyb::array_t<double> a = as_doubles(h, what);
  if (!a) throw pyb::type_error(what + ": expected a number or a sequence of numbers");
  if (a.ndim() == 0) {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<S>(*a.data());
    return;
  }
  if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n)
    throw pyb::value_error(what + ": shape " + shape_text(a) + ", expected a number or (" + std::to_string(n) + ",)");
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<S>(a.data()[i]);
}

template <class S>
void matrix(pyb::handle h, const std::string& what, std::size_t r, std::size_t c, S* out, std::size_t stride) {
  const pyb::array_t<double> a = as_doubles(h, what);
  if (!a) throw pyb::type_error(what + ": expected a matrix of numbers");
  if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(0)) != r || static_cast<std::size_t>(a.shape(1)) != c)
    throw pyb::value_error(what + ": shape " + shape_text(a) + ", expected (" + std::to_string(r) + ", " +
                           std::to_string(c) + ")");
  for (std::size_t i = 0; i < r; ++i)
    for (std::size_t j = 0; j < c; ++j) out[i * stride + j] = static_cast<S>(a.data()[i * c + j]);
}

// The names of the YAML schema (src/io/schema_snarc.cpp).
inline const char* sat_name(core::SaturationKind k) {
  switch (k) {
    case core::SaturationKind::Identity: return "identity";
    case core::SaturationKind::Tanh: return "tanh";
    case core::SaturationKind::LinearTanh: return "linear_tanh";
  }
  return "linear_tanh";
}
inline core::SaturationKind sat_kind(pyb::handle h, const std::string& what) {
  const std::string s = pyb::str(h).cast<std::string>();
  if (s == "identity") return core::SaturationKind::Identity;
  if (s == "tanh") return core::SaturationKind::Tanh;
  if (s == "linear_tanh") return core::SaturationKind::LinearTanh;
  throw pyb::value_error(what + ".kind: found '" + s + "', allowed one of identity, tanh, linear_tanh");
}
inline const char* ws_name(core::WeightSetKind k) {
  return k == core::WeightSetKind::RowBall ? "row_ball" : (k == core::WeightSetKind::Box ? "box" : "frobenius");
}
inline core::WeightSetKind ws_kind(pyb::handle h) {
  const std::string s = pyb::str(h).cast<std::string>();
  if (s == "row_ball") return core::WeightSetKind::RowBall;
  if (s == "box") return core::WeightSetKind::Box;
  if (s == "frobenius") return core::WeightSetKind::Frobenius;
  throw pyb::value_error("weight_set.kind: found '" + s + "', allowed one of row_ball, box, frobenius");
}

// A dict argument whose keys must all be known.
inline pyb::dict keyed(pyb::handle h, const std::string& what, std::initializer_list<const char*> keys) {
  if (!pyb::isinstance<pyb::dict>(h)) throw pyb::type_error(what + ": expected a dict");
  pyb::dict d = pyb::reinterpret_borrow<pyb::dict>(h);
  for (auto item : d) {
    const std::string k = pyb::str(item.first).cast<std::string>();
    bool known = false;
    std::string allowed;
    for (const char* a : keys) {
      known = known || k == a;
      allowed += (allowed.empty() ? "" : ", ") + std::string(a);
    }
    if (!known) throw pyb::type_error(what + ": unknown key '" + k + "' (allowed: " + allowed + ")");
  }
  return d;
}

inline pyb::dict bad_names() { return {}; }

}  // namespace detail

/// One compiled controller size.
template <class S, std::size_t N, std::size_t L>
class ControllerImpl final : public AnyController {
 public:
  using Params = core::ControllerParams<S, N, L>;
  static constexpr std::size_t D = 3 * N;

  std::size_t joints() const override { return N; }
  std::size_t capacity() const override { return L; }
  bool single() const override { return sizeof(S) == 4; }
  bool configured() const override { return configured_; }
  int last_status() const override { return static_cast<int>(last_); }
  pyb::object last_u() const override { return detail::to_array<S, N>(ctl_.state().u_last); }

  Params& staged() { return staged_; }

  void set(const pyb::dict& kw) override {
    namespace d = detail;
    for (auto item : kw) {
      const std::string k = pyb::str(item.first).cast<std::string>();
      const pyb::handle v = item.second;
      if (k == "error_sat") sats(v, k, staged_.error_sat);
      else if (k == "control_sat") sats(v, k, staged_.control_sat);
      else if (k == "K1") {
        const pyb::array_t<double> a = d::as_doubles(v, k);
        if (a.ndim() < 2) {
          core::Vec<S, N> diag{};
          d::per_joint<S>(v, k, N, diag.data());
          staged_.K1 = core::diag(diag);
        } else {
          d::matrix<S>(v, k, N, N, &staged_.K1[0][0], N);
        }
      } else if (k == "Lambda") d::per_joint<S>(v, k, N, staged_.Lambda.data());
      else if (k == "Gamma_W") d::per_joint<S>(v, k, N, staged_.Gamma_W.data());
      else if (k == "output_limit") d::per_joint<S>(v, k, N, staged_.output_limit.data());
      else if (k == "kd") d::per_joint<S>(v, k, N, staged_.kd.data());
      else if (k == "gamma_alpha") staged_.gamma_alpha = static_cast<S>(d::number(v, k));
      else if (k == "nu") staged_.nu = static_cast<S>(d::number(v, k));
      else if (k == "alpha_bar") staged_.alpha_bar = static_cast<S>(d::number(v, k));
      else if (k == "alpha0") staged_.alpha0 = static_cast<S>(d::number(v, k));
      else if (k == "sigma_sup") staged_.sigma_sup = static_cast<S>(d::number(v, k));
      else if (k == "sigma_sup1") staged_.sigma_sup1 = static_cast<S>(d::number(v, k));
      else if (k == "allow_uncertified") {
        if (!pyb::isinstance<pyb::bool_>(v)) throw pyb::type_error("allow_uncertified: expected True or False");
        staged_.allow_uncertified = v.cast<bool>();
      }
      else if (k == "gamma_d") {
        if (!pyb::isinstance<pyb::dict>(v)) {
          staged_.gamma_d.gamma0 = staged_.gamma_d.gamma_inf = static_cast<S>(d::number(v, k));
          staged_.gamma_d.tau = S(0);
        } else {
          const pyb::dict g = d::keyed(v, k, {"gamma0", "gamma_inf", "tau"});
          if (g.contains("gamma0")) staged_.gamma_d.gamma0 = static_cast<S>(d::number(g["gamma0"], k + ".gamma0"));
          if (g.contains("gamma_inf")) staged_.gamma_d.gamma_inf = static_cast<S>(d::number(g["gamma_inf"], k + ".gamma_inf"));
          if (g.contains("tau")) staged_.gamma_d.tau = static_cast<S>(d::number(g["tau"], k + ".tau"));
        }
      } else if (k == "weight_set") {
        const pyb::dict w = d::keyed(v, k, {"kind", "bound"});
        if (w.contains("kind")) staged_.weight_set.kind = d::ws_kind(w["kind"]);
        if (w.contains("bound")) d::per_joint<S>(w["bound"], k + ".bound", N, staged_.weight_set.bound.data());
      } else if (k == "network") {
        network(v);
      } else if (k == "safety") {
        const pyb::dict s = d::keyed(v, k, {"input_limit", "jump_limit", "max_sample_period", "hold_limit"});
        auto& sf = staged_.safety;
        if (s.contains("input_limit")) sf.input_limit = static_cast<S>(d::number(s["input_limit"], k + ".input_limit"));
        if (s.contains("jump_limit")) sf.jump_limit = static_cast<S>(d::number(s["jump_limit"], k + ".jump_limit"));
        if (s.contains("max_sample_period"))
          sf.max_sample_period = static_cast<S>(d::number(s["max_sample_period"], k + ".max_sample_period"));
        if (s.contains("hold_limit")) {
          const long long h = pyb::int_(s["hold_limit"]).cast<long long>();
          if (h < 0 || h > static_cast<long long>(std::numeric_limits<std::uint32_t>::max()))
            throw pyb::value_error("safety.hold_limit: found " + std::to_string(h) + ", allowed 0..4294967295");
          sf.hold_limit = static_cast<std::uint32_t>(h);
        }
      } else {
        throw pyb::type_error("Controller: unknown parameter '" + k +
                              "' (allowed: error_sat, control_sat, K1, Lambda, kd, Gamma_W, gamma_alpha, gamma_d, nu, "
                              "network, weight_set, alpha_bar, alpha0, sigma_sup, sigma_sup1, output_limit, "
                              "allow_uncertified, safety)");
      }
    }
  }

  pyb::dict params() const override {
    const Params& p = staged_;
    pyb::dict out;
    auto sat_list = [](const std::array<core::Saturation<S>, N>& s) {
      pyb::list l;
      for (const auto& x : s) l.append(pyb::dict(pyb::arg("kind") = detail::sat_name(x.kind), pyb::arg("M") = x.M,
                                                 pyb::arg("L") = x.L));
      return l;
    };
    out["error_sat"] = sat_list(p.error_sat);
    out["control_sat"] = sat_list(p.control_sat);
    pyb::array_t<S> k1({static_cast<pyb::ssize_t>(N), static_cast<pyb::ssize_t>(N)});
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = 0; j < N; ++j) k1.mutable_data()[i * N + j] = p.K1[i][j];
    out["K1"] = k1;
    out["Lambda"] = detail::to_array<S, N>(p.Lambda);
    out["kd"] = detail::to_array<S, N>(p.kd);
    out["Gamma_W"] = detail::to_array<S, N>(p.Gamma_W);
    out["gamma_alpha"] = p.gamma_alpha;
    out["gamma_d"] = pyb::dict(pyb::arg("gamma0") = p.gamma_d.gamma0, pyb::arg("gamma_inf") = p.gamma_d.gamma_inf,
                               pyb::arg("tau") = p.gamma_d.tau);
    out["nu"] = p.nu;
    const std::size_t c = p.network.count;
    pyb::array_t<S> centres({static_cast<pyb::ssize_t>(c), static_cast<pyb::ssize_t>(D)});
    pyb::array_t<S> widths(static_cast<pyb::ssize_t>(c));
    for (std::size_t k = 0; k < c; ++k) {
      widths.mutable_data()[k] = p.network.width[k];
      for (std::size_t j = 0; j < D; ++j) centres.mutable_data()[k * D + j] = p.network.centre[k][j];
    }
    out["network"] = pyb::dict(pyb::arg("count") = c, pyb::arg("centres") = centres, pyb::arg("width") = widths,
                               pyb::arg("gain") = detail::to_array<S, D>(p.network.gain),
                               pyb::arg("offset") = detail::to_array<S, D>(p.network.offset));
    out["weight_set"] = pyb::dict(pyb::arg("kind") = detail::ws_name(p.weight_set.kind),
                                  pyb::arg("bound") = detail::to_array<S, N>(p.weight_set.bound));
    out["alpha_bar"] = p.alpha_bar;
    out["alpha0"] = p.alpha0;
    out["sigma_sup"] = p.sigma_sup;
    out["sigma_sup1"] = p.sigma_sup1;
    out["output_limit"] = detail::to_array<S, N>(p.output_limit);
    out["allow_uncertified"] = p.allow_uncertified;
    out["safety"] = pyb::dict(pyb::arg("input_limit") = p.safety.input_limit,
                              pyb::arg("jump_limit") = p.safety.jump_limit,
                              pyb::arg("max_sample_period") = p.safety.max_sample_period,
                              pyb::arg("hold_limit") = p.safety.hold_limit);
    return out;
  }

  void configure() override {
    std::size_t joint = 0;
    const core::Status s = ctl_.configure(staged_, &joint);
    if (!core::ok(s)) {
      std::ostringstream o;
      o << core::to_string(s) << " (joint " << joint << ")";
      throw pyb::value_error(o.str());
    }
    configured_ = true;
  }

  void reset(pyb::handle q0) override {
    if (!configured_) throw pyb::value_error("reset(): configure() the controller first");
    core::Vec<S, N> q{};
    detail::read_vec<S, N>(q0, "q0", q);
    ctl_.reset(q);
    last_ = core::Status::Ok;
  }

  pyb::object step(double t, double ts, pyb::handle q, pyb::handle q_d, pyb::handle qd_d, pyb::handle qdd_d,
                   pyb::handle out) override {
    core::Vec<S, N> a{}, b{}, c{}, e{}, u{};
    detail::read_vec<S, N>(q, "q", a);
    detail::read_vec<S, N>(q_d, "q_d", b);
    detail::read_vec<S, N>(qd_d, "qd_d", c);
    detail::read_vec<S, N>(qdd_d, "qdd_d", e);
    S* dst = nullptr;
    if (!out.is_none()) {
      detail::vector_data<S>(out, "out", N);
      if (!(detail::arr(out)->flags & pyb::detail::npy_api::NPY_ARRAY_WRITEABLE_))
        throw pyb::value_error("out: array is read-only");
      dst = reinterpret_cast<S*>(detail::arr(out)->data);
    }
    last_ = ctl_.step(static_cast<S>(t), static_cast<S>(ts), a, b, c, e, u);
    if (!core::ok(last_))
      throw SampleRejected(std::string("step(): sample rejected: ") + core::to_string(last_) +
                           "; the command is held (see last_u)");
    if (dst) {
      std::memcpy(dst, u.data(), N * sizeof(S));
      return pyb::reinterpret_borrow<pyb::object>(out);
    }
    return detail::to_array<S, N>(u);
  }

  pyb::dict terms() const override {
    const auto& tm = ctl_.terms();
    pyb::dict d;
    d["e"] = detail::to_array<S, N>(tm.e);
    d["z"] = detail::to_array<S, N>(tm.z);
    d["q_hat"] = detail::to_array<S, N>(tm.q_hat);
    d["q_hat_dot"] = detail::to_array<S, N>(tm.q_hat_dot);
    d["r_hat"] = detail::to_array<S, N>(tm.r_hat);
    d["u_feedback"] = detail::to_array<S, N>(tm.u_feedback);
    d["u_network"] = detail::to_array<S, N>(tm.u_network);
    d["u_robust"] = detail::to_array<S, N>(tm.u_robust);
    d["u_unclamped"] = detail::to_array<S, N>(tm.u_unclamped);
    d["w_row_norm"] = detail::to_array<S, N>(tm.w_row_norm);
    d["alpha_hat"] = tm.alpha_hat;
    d["sigma_norm"] = tm.sigma_norm;
    d["gamma_d"] = tm.gamma_d;
    return d;
  }

  pyb::dict certificate() const override {
    const core::Certificate<S, N> c = staged_.certificate();
    std::size_t bad = 0;
    pyb::dict d;
    d["bound"] = detail::to_array<S, N>(c.bound);
    d["feedback"] = detail::to_array<S, N>(c.feedback);
    d["network"] = detail::to_array<S, N>(c.network);
    d["robust"] = detail::to_array<S, N>(c.robust);
    d["bounded"] = c.bounded;
    d["within_limit"] = c.bounded && c.within(staged_.output_limit, &bad);
    return d;
  }

  pyb::dict counters() const override {
    const auto& st = ctl_.state();
    pyb::dict d;
    d["steps"] = st.steps;
    d["rejected"] = st.rejected;
    d["clamp_count"] = st.clamp_count;
    d["sigma_cap_count"] = st.sigma_cap_count;
    d["bad_in_row"] = st.bad_in_row;
    return d;
  }

 private:
  void sats(pyb::handle v, const std::string& what, std::array<core::Saturation<S>, N>& out) {
    namespace d = detail;
    if (pyb::isinstance<pyb::dict>(v)) {
      const pyb::dict m = d::keyed(v, what, {"kind", "M", "L"});
      std::array<S, N> x{};
      if (m.contains("kind")) {
        const core::SaturationKind k = d::sat_kind(m["kind"], what);
        for (auto& s : out) s.kind = k;
      }
      if (m.contains("M")) {
        d::per_joint<S>(m["M"], what + ".M", N, x.data());
        for (std::size_t i = 0; i < N; ++i) out[i].M = x[i];
      }
      if (m.contains("L")) {
        d::per_joint<S>(m["L"], what + ".L", N, x.data());
        for (std::size_t i = 0; i < N; ++i) out[i].L = x[i];
      }
      return;
    }
    if (!pyb::isinstance<pyb::sequence>(v) || pyb::isinstance<pyb::str>(v) || pyb::len(v) != N)
      throw pyb::type_error(what + ": expected a dict {kind, M, L} or a list of " + std::to_string(N) +
                            " of them (one per joint)");
    const pyb::sequence seq = pyb::reinterpret_borrow<pyb::sequence>(v);
    for (std::size_t i = 0; i < N; ++i) {
      const std::string w = what + "[" + std::to_string(i) + "]";
      const pyb::dict m = d::keyed(seq[i], w, {"kind", "M", "L"});
      if (m.contains("kind")) out[i].kind = d::sat_kind(m["kind"], w);
      if (m.contains("M")) out[i].M = static_cast<S>(d::number(m["M"], w + ".M"));
      if (m.contains("L")) out[i].L = static_cast<S>(d::number(m["L"], w + ".L"));
    }
  }

  void network(pyb::handle v) {
    namespace d = detail;
    const pyb::dict m = d::keyed(v, "network", {"count", "centres", "width", "gain", "offset"});
    auto& net = staged_.network;
    std::size_t count = net.count;
    if (m.contains("centres")) {
      const pyb::array_t<double> a = d::as_doubles(m["centres"], "network.centres");
      if (a.ndim() != 2 || a.shape(0) < 1 || static_cast<std::size_t>(a.shape(0)) > L ||
          static_cast<std::size_t>(a.shape(1)) != D)
        throw pyb::value_error("network.centres: shape " + d::shape_text(a) + ", expected (count, " +
                               std::to_string(D) + ") with 1 <= count <= " + std::to_string(L));
      count = static_cast<std::size_t>(a.shape(0));
    }
    if (m.contains("count")) {
      const long long c = pyb::int_(m["count"]).cast<long long>();
      if (c < 1 || c > static_cast<long long>(L))
        throw pyb::value_error("network.count: found " + std::to_string(c) + ", allowed 1.." + std::to_string(L));
      if (m.contains("centres") && static_cast<std::size_t>(c) != count)
        throw pyb::value_error("network.count: " + std::to_string(c) + " but centres has " + std::to_string(count) + " rows");
      count = static_cast<std::size_t>(c);
    }
    net.count = count;
    if (m.contains("centres")) d::matrix<S>(m["centres"], "network.centres", count, D, &net.centre[0][0], D);
    if (m.contains("width")) d::per_joint<S>(m["width"], "network.width", count, net.width.data());
    if (m.contains("gain")) d::per_joint<S>(m["gain"], "network.gain", D, net.gain.data());
    if (m.contains("offset")) d::per_joint<S>(m["offset"], "network.offset", D, net.offset.data());
  }

  Params staged_{};
  core::Controller<S, N, L> ctl_{};
  bool configured_ = false;
  core::Status last_ = core::Status::Ok;
};

template <std::size_t N>
std::unique_ptr<AnyController> make_controller_n(std::size_t capacity, bool single) {
  std::unique_ptr<AnyController> c;
  const bool found = dispatch_capacity_exact(capacity, [&](auto lc) {
    constexpr std::size_t L = decltype(lc)::value;
    if (single) c = std::make_unique<ControllerImpl<float, N, L>>();
    else c = std::make_unique<ControllerImpl<double, N, L>>();
  });
  if (!found)
    throw pyb::value_error("neurons: found " + std::to_string(capacity) + ", allowed one of " +
                           size_list(capacities()) + " (the compiled network capacities)");
  return c;
}

// The simulator's rule: the smallest capacity that holds the centre count.
template <std::size_t N>
std::unique_ptr<AnyController> from_scenario_n(const sim::Scenario& s, std::size_t index) {
  const sim::ControllerSpec& cs = s.controllers.at(index);
  const std::string who = "controllers[" + std::to_string(index) + "] (" + cs.name + "): ";
  if (cs.type != sim::ControllerType::Snarc)
    throw pyb::value_error(who + "not the paper's controller (type snarc); baselines run in simulate()");
  std::string err;
  const sim::ReferenceFn<N> ref(s.trajectory, s.plant.arm, err);
  if (!err.empty()) throw pyb::value_error(err);
  std::unique_ptr<AnyController> out;
  const bool found = sim::dispatch_network(cs.snarc.network.count, [&](auto lc) {
    constexpr std::size_t L = decltype(lc)::value;
    auto c = std::make_unique<ControllerImpl<double, N, L>>();
    const std::string e = sim::build_snarc_params<N, L>(cs.snarc, ref, sim::detail::output_limits(s), c->staged());
    if (!e.empty()) throw pyb::value_error(who + e);
    try {
      c->configure();
    } catch (const pyb::value_error& ve) {
      throw pyb::value_error(who + ve.what());
    }
    out = std::move(c);
  });
  if (!found)
    throw pyb::value_error(who + "network.count: " + std::to_string(cs.snarc.network.count) + ", allowed 1.." +
                           std::to_string(sim::max_network_size()));
  return out;
}

/// The scenario's plant (analytic arm or MuJoCo), as simulate() builds it.
template <std::size_t N>
class PlantImpl final : public AnyPlant {
 public:
  explicit PlantImpl(std::unique_ptr<plant::Plant<N>> p) : p_(std::move(p)) {}
  std::size_t joints() const override { return N; }
  void reset(pyb::handle q0, pyb::handle qd0) override {
    core::Vec<double, N> a{}, b{};
    detail::read_vec<double, N>(q0, "q0", a);
    detail::read_vec<double, N>(qd0, "qd0", b);
    p_->reset(a, b);
  }
  void advance(double t, double h, pyb::handle u) override {
    core::Vec<double, N> v{};
    detail::read_vec<double, N>(u, "u", v);
    if (!(h > 0) || !std::isfinite(h) || !std::isfinite(t))
      throw pyb::value_error("advance(): t must be finite and h finite and > 0");
    pyb::gil_scoped_release release;
    p_->advance(t, h, v);
  }
  pyb::array q() const override { return detail::to_array<double, N>(p_->q()); }
  pyb::array qd() const override { return detail::to_array<double, N>(p_->qd()); }
  pyb::array applied_torque() const override { return detail::to_array<double, N>(p_->applied_torque()); }

 private:
  std::unique_ptr<plant::Plant<N>> p_;
};

template <std::size_t N>
std::unique_ptr<AnyPlant> make_plant_n(const sim::Scenario& s) {
  std::string err;
  auto p = sim::detail::make_plant<N>(s, err);
  if (!p) throw pyb::value_error(err);
  return std::make_unique<PlantImpl<N>>(std::move(p));
}

template <std::size_t N>
class ReferenceImpl final : public AnyReference {
 public:
  explicit ReferenceImpl(const sim::Scenario& s) : ref_(s.trajectory, s.plant.arm, err_) {
    if (!err_.empty()) throw pyb::value_error(err_);
  }
  std::size_t joints() const override { return N; }
  double period() const override { return ref_.period(); }
  pyb::tuple at(double t) const override {
    const sim::Reference<N> r = ref_(t);
    return pyb::make_tuple(detail::to_array<double, N>(r.q), detail::to_array<double, N>(r.qd),
                           detail::to_array<double, N>(r.qdd));
  }

 private:
  std::string err_;
  sim::ReferenceFn<N> ref_;
};

template <std::size_t N>
std::unique_ptr<AnyReference> make_reference_n(const sim::Scenario& s) {
  return std::make_unique<ReferenceImpl<N>>(s);
}

}  // namespace snarc::py

namespace snarc::py {

template <std::size_t N>
std::unique_ptr<AnyController> make_controller(std::size_t capacity, bool single) {
  return make_controller_n<N>(capacity, single);
}
template <std::size_t N>
std::unique_ptr<AnyController> controller_from_scenario(const sim::Scenario& s, std::size_t index) {
  return from_scenario_n<N>(s, index);
}
template <std::size_t N>
std::unique_ptr<AnyPlant> make_plant(const sim::Scenario& s) {
  return make_plant_n<N>(s);
}
template <std::size_t N>
std::unique_ptr<AnyReference> make_reference(const sim::Scenario& s) {
  return make_reference_n<N>(s);
}

}  // namespace snarc::py

/// Instantiates the per-joint-count entry points for N (one translation unit each).
#define SNARC_PY_INSTANTIATE(N)                                                                                   \
  template std::unique_ptr<snarc::py::AnyController> snarc::py::make_controller<N>(std::size_t, bool);             \
  template std::unique_ptr<snarc::py::AnyController> snarc::py::controller_from_scenario<N>(const snarc::sim::Scenario&, \
                                                                                           std::size_t);           \
  template std::unique_ptr<snarc::py::AnyPlant> snarc::py::make_plant<N>(const snarc::sim::Scenario&);             \
  template std::unique_ptr<snarc::py::AnyReference> snarc::py::make_reference<N>(const snarc::sim::Scenario&);
