// Parsing of command-line values with errors that name the option.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/geometry.h"

namespace lblcheck {

// "X,Y,Z" in metres; finite values only. Throws InputError(option, ...).
Vec3 parse_vec3(std::string_view text, const std::string& option);

// "DX,DY" or "DX,DY,DZ" in metres (DZ 0 when left out): an offset, finite
// values only. Throws InputError(option, ...).
Vec3 parse_offset_m(std::string_view text, const std::string& option);

// Comma-separated doubles; `nan` (any case) is allowed when allow_nan is set
// and means "no reply". Throws InputError(option, ...).
std::vector<double> parse_double_list(std::string_view text, const std::string& option,
                                      bool allow_nan);

// One finite double. Throws InputError(option, ...).
double parse_finite_double(std::string_view text, const std::string& option);

}  // namespace lblcheck
