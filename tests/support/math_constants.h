// Constants the numeric tests share (a test file of its own would redefine
// them, and a test's files are compiled together in batches).
#pragma once

#include <limits>
#include <numbers>

namespace lblcheck::test_support {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = std::numbers::pi / 180.0;  // one degree in radians
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace lblcheck::test_support
