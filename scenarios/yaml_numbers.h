// Numbers as scenario files spell them. Parsing is strict (the whole scalar
// must be a number) and locale-independent; printing is the shortest text that
// reads back to the same double, so scenario_to_yaml round-trips exactly.
#pragma once

#include <string>
#include <string_view>

namespace lblcheck {

enum class NumberStatus {
  kOk,          // a finite number
  kNotFinite,   // .nan / .inf / -.inf (value set to NaN or +-inf)
  kOutOfRange,  // too large for a double (1e999) or for the integer type
  kNotANumber,  // anything else
};

// YAML 1.2 core-schema floats: 12, -1.5, 1e-6, +3, .5, .nan, .inf, -.Inf.
NumberStatus parse_yaml_double(std::string_view text, double& value);
// Whole numbers only: 10, -3, +7 (no 10.0, no 1e1).
NumberStatus parse_yaml_int(std::string_view text, long long& value);

// Shortest round-trip text (std::to_chars): 20, 0.005, 1e-06, .nan, .inf, -.inf.
std::string format_yaml_double(double value);

}  // namespace lblcheck
