// Paired ratios reference / other per cell, joint and index (geometric mean, Student t CI).
#include "snarc/studies/paired.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace snarc::studies {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Mean of the finite values (NaN when none).
double finite_mean(const std::vector<double>& v) {
  double s = 0;
  std::size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      s += x;
      ++n;
    }
  return n ? s / static_cast<double>(n) : kNaN;
}

std::string exact_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

double student_t975(std::size_t df) {
  static const double table[30] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
                                   2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
                                   2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (df == 0) return kNaN;
  if (df <= 30) return table[df - 1];
  // Cornish-Fisher expansion of the t quantile around the normal one.
  const double z = 1.959963984540054, n = static_cast<double>(df);
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

Ratio paired_ratio(const std::vector<double>& ref, const std::vector<double>& other) {
  if (ref.size() != other.size()) throw std::invalid_argument("paired_ratio: the two series differ in length");
  std::vector<double> lr;
  std::size_t zeros = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const double a = ref[k], b = other[k];
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    if (a > 0 && b > 0) lr.push_back(std::log(a / b));
    else if (a == 0 && b == 0) ++zeros;
  }
  if (lr.empty()) {
    if (zeros > 0) return {1.0, 1.0, 1.0, 0, zeros};
    return {kNaN, kNaN, kNaN, 0, zeros};
  }
  double m = 0;
  for (double x : lr) m += x;
  m /= static_cast<double>(lr.size());
  if (lr.size() < 2) return {std::exp(m), kNaN, kNaN, lr.size(), zeros};
  double ss = 0;
  for (double x : lr) ss += (x - m) * (x - m);
  const double sd = std::sqrt(ss / static_cast<double>(lr.size() - 1));
  const double h = student_t975(lr.size() - 1) * sd / std::sqrt(static_cast<double>(lr.size()));
  return {std::exp(m), std::exp(m - h), std::exp(m + h), lr.size(), zeros};
}

int paired_verdict(double lo, double hi, double tol) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return sim::kNotAvailable;
  if (hi < 1 - tol) return sim::kRefLower;
  if (lo > 1 + tol) return sim::kRefHigher;
  return sim::kWithin;
}

const std::vector<PairedIndex>& paired_indices() {
  static const std::vector<PairedIndex> v = {{kEF, "e_f", "rad"},
                                             {kRmsU, "rms_u", "u"},
                                             {kTvPerS, "tv_per_s", "u/s"},
                                             {kFracAtLimit, "frac_at_limit", "1"},
                                             {kEMSettled, "e_M_settled", "rad"},
                                             {kRmsE, "rms_e", "rad"}};
  return v;
}

std::string cell_label(const std::vector<sim::SweepAxis>& axes, std::size_t c) {
  const auto idx = cell_index(axes, c);
  std::string out;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (!out.empty()) out += ", ";
    out += axes[a].named() ? axes[a].labels[idx[a]] : axes[a].path + "=" + exact_text(axes[a].values[idx[a]]);
  }
  return out;
}

PairedSink::PairedSink(Sink& inner, const SweepSpec& spec, const RecordLayout& layout, const PairedSpec& p,
                       const std::string& u_unit)
    : inner_(inner), spec_(spec), L_(layout), p_(p) {
  res_.reference = p.names.at(p.reference);
  for (std::size_t o : p.others) res_.others.push_back(p.names.at(o));
  for (const PairedIndex& x : paired_indices()) {
    res_.indices.push_back(x.name);
    const std::string u = x.unit;
    res_.index_units.push_back(u == "u" ? u_unit : u == "u/s" ? u_unit + "/s" : u);
  }
  res_.tolerance = p.tolerance;
  res_.draws = std::max<std::size_t>(spec.draws, 1);
}

void PairedSink::consume(std::size_t item, const double* record) {
  inner_.consume(item, record);
  const std::size_t K = res_.draws;
  cell_.insert(cell_.end(), record, record + L_.size());
  if (item % K != K - 1) return;
  const std::size_t cell = item / K;
  res_.cell_labels.push_back(cell_label(spec_.axes, cell));
  // Values of controller c, joint j, field f over the cell's draws (NaN for a failed run).
  const auto series = [&](std::size_t c, std::size_t j, std::size_t f) {
    std::vector<double> v(K);
    for (std::size_t k = 0; k < K; ++k) {
      const double* r = cell_.data() + k * L_.size();
      v[k] = failed_run(L_, c, r) ? kNaN : r[L_.joint_at(c, j) + f];
    }
    return v;
  };
  const auto& ix = paired_indices();
  for (std::size_t o = 0; o < p_.others.size(); ++o)
    for (std::size_t j = 0; j < L_.joints; ++j)
      for (std::size_t i = 0; i < ix.size(); ++i) {
        const auto a = series(p_.reference, j, ix[i].field), b = series(p_.others[o], j, ix[i].field);
        const Ratio q = paired_ratio(a, b);
        sim::PairedRatio row;
        row.cell = cell;
        row.other = o;
        row.joint = j;
        row.index = i;
        row.ratio = q.ratio;
        row.lo = q.lo;
        row.hi = q.hi;
        row.pairs = q.pairs;
        row.zero_pairs = q.zero_pairs;
        row.ref_mean = finite_mean(a);
        row.other_mean = finite_mean(b);
        row.verdict = paired_verdict(q.lo, q.hi, p_.tolerance);
        res_.rows.push_back(row);
      }
  for (std::size_t c = 0; c <= p_.others.size(); ++c) {
    const std::size_t ctrl = c == 0 ? p_.reference : p_.others[c - 1];
    for (std::size_t j = 0; j < L_.joints; ++j) {
      sim::PairedTerms t;
      t.cell = cell;
      t.controller = c;
      t.joint = j;
      const std::size_t fields[4] = {kRmsUFeedback, kRmsUNetwork, kRmsURobust, kRmsU};
      for (std::size_t k = 0; k < 4; ++k) t.rms[k] = finite_mean(series(ctrl, j, fields[k]));
      res_.terms.push_back(t);
    }
  }
  cell_.clear();
}

}  // namespace snarc::studies
