// Number and name formatting shared by the report writers (internal to snarc::report).
#pragma once

#include <string>
#include <string_view>

#include "snarc/sim/scenario.hpp"

namespace snarc::report::detail {

/// Shortest text that reads back to exactly v ("1e-05", "0.1"); v must be finite.
std::string shortest(double v);

/// JSON number: shortest round-trip text, or null when v is NaN or infinite.
std::string json_number(double v);

/// CSV field: shortest round-trip text, "" for NaN, "inf" / "-inf" for infinities.
std::string csv_number(double v);

/// CSV field: the text as it is, or in double quotes (inner quotes doubled) when it holds a
/// comma, a quote or a line break.
std::string csv_text(const std::string& t);

/// Markdown table cell: '|' and line breaks replaced by spaces.
std::string md_cell(std::string t);

/// Human-readable: `digits` significant digits in fixed notation (exponent only when tiny or
/// huge), "n/a" for NaN, "inf" / "-inf" for infinities.
std::string readable(double v, int digits = 4);

/// A name safe in file names: [A-Za-z0-9_.-] kept, anything else becomes '_'.
std::string file_safe(std::string_view name);

/// Unit of the control signal: "V" when the motors are modelled, else "N m".
std::string u_unit(const sim::Scenario& s);

/// |u| limit of joint j (motor voltage limit or torque limit); NaN when j is out of range.
double u_limit(const sim::Scenario& s, std::size_t j);

}  // namespace snarc::report::detail
