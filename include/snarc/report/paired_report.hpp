// Reports of a study's paired comparison (sim::PairedResult): ratios reference / other as CSV
// and Markdown, and the per-term rms of (10) of the compared controllers as CSV.
#pragma once

#include <string>

#include "snarc/sim/paired.hpp"

namespace snarc::report {

/// compare.csv: cell,label,other,joint,index,unit,ratio,lo,hi,verdict,pairs,zero_pairs,draws,
/// ref_mean,other_mean (one row per cell x other x joint x index; joint 1-based; verdict
/// "lower" / "higher" / "within" / "n/a" for the reference against the other).
std::string paired_csv(const sim::PairedResult& r);

/// terms.csv: cell,label,controller,joint,rms_u_feedback,rms_u_network,rms_u_robust,rms_u
/// (means over the draws, units of u).
std::string paired_terms_csv(const sim::PairedResult& r, const std::string& u_unit);

/// compare.md: one table per other controller (rows = cells, columns = index x joint, each
/// "mark ratio [lo, hi]" with mark < lower, > higher, ~ within, ? n/a), then the share of each
/// term of (10) in rms(u) of the reference.
std::string paired_table(const sim::PairedResult& r, const std::string& u_unit);

}  // namespace snarc::report
