// The quiet NaN that marks "not measured" in results (a missing fix's error,
// a cell without a reply), under one name for every library.
#pragma once

#include <limits>

namespace lblcheck {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace lblcheck
