// Performance indices of the paper's section 4-3, per joint: rms(e) and rms(u) over the run,
// e_M = max |e| over the run, e_f = max |e| over the final T_L seconds. The same definitions
// as the host's snarc::sim::IndexAccumulator, without its heap-allocated storage.
#pragma once

#include <cmath>
#include <cstddef>

namespace snarc::fw {

template <std::size_t N>
class Indices {
 public:
  /// Run length and final window T_L, s.
  Indices(double duration, double final_window) : final_from_(duration - final_window) {}

  /// One sample at time t (s): tracking errors e (rad) and commands u (V).
  void add(double t, const double* e, const double* u) {
    ++n_;
    for (std::size_t i = 0; i < N; ++i) {
      const double ae = std::fabs(e[i]);
      se2_[i] += e[i] * e[i];
      su2_[i] += u[i] * u[i];
      e_max_[i] = ae > e_max_[i] ? ae : e_max_[i];
      if (t >= final_from_) e_final_[i] = ae > e_final_[i] ? ae : e_final_[i];
    }
  }

  double rms_e(std::size_t i) const { return n_ ? std::sqrt(se2_[i] / static_cast<double>(n_)) : 0.0; }
  double rms_u(std::size_t i) const { return n_ ? std::sqrt(su2_[i] / static_cast<double>(n_)) : 0.0; }
  double e_max(std::size_t i) const { return e_max_[i]; }
  double e_final(std::size_t i) const { return e_final_[i]; }
  unsigned long samples() const { return n_; }

 private:
  double final_from_;
  unsigned long n_ = 0;
  double se2_[N] = {}, su2_[N] = {}, e_max_[N] = {}, e_final_[N] = {};
};

}  // namespace snarc::fw
