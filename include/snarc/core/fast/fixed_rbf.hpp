// Fixed-point Gaussian RBF layer for the fast controller: the same sigma_k(x) =
// exp(-||x~ - mu_k||^2 / lambda_k^2) as snarc::core::RbfNetwork (3)-(4), evaluated with integer
// arithmetic and only for the centres whose sigma is not negligible.
//
// Method. At configure time a quantum h (scaled input units) is chosen,
//   h = max(lambda_min 2^-22, 2 max|mu| / B, 2 r_cut lambda_max / B),  B = kCoordLimit,
// centres are stored as round(mu / h), and per centre the squared-distance threshold
// thresh_k = 31 ln2 (lambda_k / h)^2. At run time the scaled input becomes round(x~ / h)
// (saturated at +-B), and for every centre the exact integer d2 = ||x - mu||^2 (int64) is
// compared with thresh_k: at or above it, sigma_k < 2^-31 and is set to 0 (the "neglected"
// neurons); below it, b = d2 log2(e) / lambda_k^2 in Q24 and sigma_k = 2^-b (fixed::exp2_neg_q24)
// in Q30. The test is exact for any input, so the neglected mass is bounded for any input:
//   each neglected sigma_k < 2^-31 = 4.7e-10.
// Error of an evaluated sigma_k (tests/core/fast/test_fixed_rbf.cpp, against double):
//   quantisation of x~ and mu (h/2 each) <= 2 sqrt(3N) (h / lambda) max sqrt(a) e^-a
//   = 2.5e-7 for the default h = lambda 2^-22, plus 2^-29 from 2^-b; documented bound
//   kSigmaAbsError = 1e-6 on top of the float rounding of x~ itself.
#pragma once

#include <array>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "snarc/core/fast/fixed.hpp"
#include "snarc/core/rbf.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core::fast {

/// Documented (and tested) absolute error of one sigma_k against double evaluation.
inline constexpr double kSigmaAbsError = 1e-6;

template <std::size_t N, std::size_t L>
class FixedRbf {
 public:
  static constexpr std::size_t kInputs = 3 * N;
  static_assert(L <= 65535, "active indices are 16-bit");
  /// Coordinate saturation B: (2B)^2 3N < 2^63, so d2 never overflows int64.
  static constexpr int kCoordBits = (63 - static_cast<int>(std::bit_width(3 * N - 1))) / 2 - 1;
  static constexpr std::int32_t kCoordLimit = std::int32_t{1} << kCoordBits;
  /// sigma is neglected (set to 0) when its exponent b = -log2 sigma reaches this.
  static constexpr int kCutExponent = 31;
  /// 2^30 - 1: added before >> 30 to round a Q60 square up.
  static constexpr std::uint64_t kQ30Round = (std::uint64_t{1} << 30) - 1;

  /// Converts `net` (already validated); InvalidNetwork if a centre's scale cannot be held.
  [[nodiscard]] Status configure(const RbfNetwork<float, N, L>& net) {
    count_ = net.count;
    double lmin = 1e300, lmax = 0.0, cmax = 0.0;
    for (std::size_t k = 0; k < count_; ++k) {
      const double w = static_cast<double>(net.width[k]);
      lmin = w < lmin ? w : lmin;
      lmax = w > lmax ? w : lmax;
      for (std::size_t j = 0; j < kInputs; ++j) {
        const double c = std::fabs(static_cast<double>(net.centre[k][j]));
        cmax = c > cmax ? c : cmax;
      }
    }
    // Quantum: fine against lambda, coarse enough that centres and cut radii fit +-B/2.
    const double r_cut = std::sqrt(kCutExponent * 0.6931471805599453);
    const double b = static_cast<double>(kCoordLimit);
    double h = lmin * 0x1p-22;
    h = 2.0 * cmax / b > h ? 2.0 * cmax / b : h;
    h = 2.0 * r_cut * lmax * 1.001 / b > h ? 2.0 * r_cut * lmax * 1.001 / b : h;
    h_ = h;
    // Input coordinate j: v to Q(frac_j) saturated at 2^30, minus the offset, times mul_j
    // 2^-shift_j gives x~ / h; frac_j is chosen so that a saturated v lands beyond 2B.
    for (std::size_t j = 0; j < kInputs; ++j) {
      const double scale = static_cast<double>(net.gain[j]) / h;
      const double off = std::fabs(static_cast<double>(net.offset[j]));
      const int f = static_cast<int>(std::floor(std::log2(0x1p30 / (4.0 * b / scale + 2.0 * off))));
      if (f < -100 || f > 100) return Status::InvalidNetwork;
      frac_[j] = static_cast<std::int8_t>(f);
      const double g = scale * std::ldexp(1.0, -f);  // x~/h per unit of v in Q(f)
      const int e = std::ilogb(g);
      const int sh = 30 - e;  // mul in [2^30, 2^31)
      if (sh < 0 || sh > 62) return Status::InvalidNetwork;
      shift_in_[j] = static_cast<std::uint8_t>(sh);
      mul_[j] = static_cast<std::int32_t>(std::min(std::llround(std::ldexp(g, sh)), 0x7FFFFFFFll));
      off_[j] = static_cast<std::int32_t>(std::llround(std::ldexp(static_cast<double>(net.offset[j]), f)));
    }
    for (std::size_t k = 0; k < count_; ++k) {
      Neuron& c = neuron_[k];
      for (std::size_t j = 0; j < kInputs; ++j)
        c.centre[j] = static_cast<std::int32_t>(std::llround(static_cast<double>(net.centre[k][j]) / h));
      const double ratio = static_cast<double>(net.width[k]) / h;
      const double t = kCutExponent * 0.6931471805599453 * ratio * ratio;
      c.thresh = static_cast<std::int64_t>(std::ceil(t));
      const int len = static_cast<int>(std::bit_width(static_cast<std::uint64_t>(c.thresh)));
      c.shift = static_cast<std::uint32_t>(len > 32 ? len - 32 : 0);
      const double m = std::ldexp(1.4426950408889634 / (ratio * ratio), 56 + static_cast<int>(c.shift));
      if (!(m < 4294967296.0)) return Status::InvalidNetwork;
      c.mult = static_cast<std::uint32_t>(std::llround(m));
    }
    return Status::Ok;
  }

  /// sigma of x_d = [q_d; qd_d; qdd_d]: indices of the evaluated centres in `idx[a]`, their
  /// sigma in Q30 in `sigma[a]` (a < the count returned), sum sigma (Q30) in s1 and
  /// sum ceil(sigma^2 2^-30) (Q30, as sum2) in s2. Returns the number of evaluated centres.
  std::size_t evaluate(const Vec<float, N>& q_d, const Vec<float, N>& qd_d, const Vec<float, N>& qdd_d,
                       std::uint16_t* idx, std::uint32_t* sigma, std::uint64_t& s1, std::uint64_t& s2) const {
    // Scaled input in units of h, saturated at +-B.
    std::array<std::int32_t, kInputs> x{};
    for (std::size_t i = 0; i < N; ++i) {
      x[i] = coord(i, q_d[i]);
      x[N + i] = coord(N + i, qd_d[i]);
      x[2 * N + i] = coord(2 * N + i, qdd_d[i]);
    }
    // Pass 1: exact squared distances; neurons beyond the cut radius are skipped, the others
    // get their exponent b = d2 log2(e) / lambda_k^2 (Q24), kept in sigma[n] for pass 2.
    std::size_t n = 0;
    const Neuron* c = neuron_.data();
    for (std::size_t k = 0; k < count_; ++k, ++c) {
      std::int64_t d2 = 0;
#pragma GCC unroll 12
      for (std::size_t j = 0; j < kInputs; ++j) {
        const std::int32_t d = x[j] - c->centre[j];
        d2 += static_cast<std::int64_t>(d) * d;
      }
      if (d2 >= c->thresh) continue;
      // d2 < thresh_k <= 2^(32 + shift_k) (shift_k <= 31): d2 >> shift_k fits 32 bits, so two
      // 32-bit shifts of its words give it.
      const auto u2 = static_cast<std::uint64_t>(d2);
      const unsigned sh = c->shift;
      const std::uint32_t dd = (static_cast<std::uint32_t>(u2) >> sh) | ((static_cast<std::uint32_t>(u2 >> 32) << 1) << (31 - sh));
      sigma[n] = static_cast<std::uint32_t>((static_cast<std::uint64_t>(dd) * c->mult) >> 32);
      idx[n++] = static_cast<std::uint16_t>(k);
    }
    // Pass 2: sigma_k = 2^-b in Q30 and the sums (two short loops keep the M3's registers).
    std::uint64_t a1 = 0, a2 = 0;
    for (std::size_t a = 0; a < n; ++a) {
      const std::uint32_t s = fx::exp2_neg_q24(sigma[a]);
      sigma[a] = s;
      a1 += s;
      a2 += (static_cast<std::uint64_t>(s) * s + kQ30Round) >> 30;
    }
    s1 = a1;
    s2 = a2;
    return n;
  }

  /// sum ceil(sigma_a^2 2^-30) over sigma[0..n-1] (Q30; at or above ||sigma||^2, by < n 2^-30).
  static std::uint64_t sum2(const std::uint32_t* sigma, std::size_t n) {
    std::uint64_t a2 = 0;
    for (std::size_t a = 0; a < n; ++a) a2 += (static_cast<std::uint64_t>(sigma[a]) * sigma[a] + kQ30Round) >> 30;
    return a2;
  }

  std::size_t count() const { return count_; }
  /// The quantum h of the scaled input (scaled units).
  double quantum() const { return h_; }

 private:
  // Coordinate j of the input in units of h, saturated at +-B; integer only. |v| <= 2^30 in
  // Q(frac_j) and |off_j| <= 2^29 (frac_j's choice), so d fits 32 bits: one 32 x 32 multiply.
  std::int32_t coord(std::size_t j, float v) const {
    const std::int32_t d = fx::to_fixed(v, frac_[j], 1 << 30) - off_[j];
    const std::int64_t x = (static_cast<std::int64_t>(d) * mul_[j]) >> shift_in_[j];
    return static_cast<std::int32_t>(x > kCoordLimit ? kCoordLimit : (x < -kCoordLimit ? -kCoordLimit : x));
  }

  std::size_t count_ = 0;
  double h_ = 1.0;
  std::array<std::int32_t, kInputs> mul_{}, off_{};
  std::array<std::int8_t, kInputs> frac_{};
  std::array<std::uint8_t, kInputs> shift_in_{};
  // Per centre, together so that the distance pass walks one pointer: the centre in units of
  // h, the cut threshold on d2, and b = (d2 >> shift) mult 2^-32.
  struct Neuron {
    std::array<std::int32_t, kInputs> centre{};
    std::int64_t thresh = 0;
    std::uint32_t mult = 0, shift = 0;
  };
  std::array<Neuron, L> neuron_{};
};

}  // namespace snarc::core::fast
