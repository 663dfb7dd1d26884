// Number formatting for result files and report tables.
#pragma once

#include <string>

namespace lblcheck::reports {

// Shortest text that parses back to exactly `v` (std::to_chars): "0.0282",
// "1e-07". NaN gives "" (a missing value); infinities give "inf" / "-inf".
std::string format_round_trip(double v);

// For people: `digits` significant digits (%.*g), "" for NaN, "inf"/"-inf".
std::string format_significant(double v, int digits = 4);

}  // namespace lblcheck::reports
