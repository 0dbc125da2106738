// Instruction counts of the reference per sample, both ways the loop can get it: the double
// reference (IK and Jacobians, Figure8) and the tabulated one (ReferenceTable), over the same
// samples of the first period; also the table's maximum deviation from the double reference
// there (rad, rad/s, rad/s^2), so that the bench shows what the saving costs.
#pragma once

#include <cmath>
#include <cstdint>

#include "control_loop.hpp"
#include "control_setup.hpp"
#include "instr_count.hpp"
#include "line.hpp"
#include "reference_table.hpp"

namespace snarc::fw::reference_bench {

/// Prints "ref.double: mean .. max ..", "ref.table: mean .. max .. knots .. bytes .." and
/// "ref.table_error: q .. qd .. qdd .."; false if the table cannot be built.
inline bool run_and_report(ReferenceTable<kReferenceKnots>& table) {
  constexpr double kTs = 1e-3;
  constexpr int kSamples = 1024;
  constexpr int kStride = 6;  // 1024 samples spread over 6.1 s, most of one period
  const Figure8 ref{};
  if (!table.build(ref, kTs)) return false;
  CountStats dbl{}, tab{};
  double eq = 0, eqd = 0, eqdd = 0;
  for (int n = 0; n < kSamples; ++n) {
    const auto k = static_cast<std::uint64_t>(n * kStride);
    ScalarReference a, b;
    bool ok = true;
    auto by_ik = [&] { ok = reference_at(ref, static_cast<double>(k) * kTs, a); };
    auto by_table = [&] { table.at_sample(k, b); };
    dbl.add(icount::measure_instructions(by_ik));
    tab.add(icount::measure_instructions(by_table));
    if (!ok) return false;
    for (std::size_t i = 0; i < kN; ++i) {
      const double dq = std::fabs(static_cast<double>(b.q[i]) - a.q_exact[i]);
      const double dqd = std::fabs(static_cast<double>(b.qd[i] - a.qd[i]));
      const double dqdd = std::fabs(static_cast<double>(b.qdd[i] - a.qdd[i]));
      eq = dq > eq ? dq : eq;
      eqd = dqd > eqd ? dqd : eqd;
      eqdd = dqdd > eqdd ? dqdd : eqdd;
    }
  }
  Line{}.str("ref.double: mean ").fixed(dbl.mean(), 1).str(" max ").num(dbl.max).emit();
  Line{}.str("ref.table: mean ").fixed(tab.mean(), 1).str(" max ").num(tab.max).str(" knots ")
      .num(static_cast<std::int64_t>(kReferenceKnots)).str(" bytes ")
      .num(static_cast<std::int64_t>(ReferenceTable<kReferenceKnots>::table_bytes())).emit();
  Line{}.str("ref.table_error_e9: q ").fixed(eq * 1e9, 1).str(" qd ").fixed(eqd * 1e9, 1).str(" qdd ")
      .fixed(eqdd * 1e9, 1).emit();
  return true;
}

}  // namespace snarc::fw::reference_bench
