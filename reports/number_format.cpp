#include "reports/number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace lblcheck::reports {
namespace {

// Spelled out rather than left to to_chars/printf so every writer agrees.
const char* non_finite(double v) {
  if (std::isnan(v)) return "";
  return v > 0 ? "inf" : "-inf";
}

}  // namespace

std::string format_round_trip(double v) {
  if (!std::isfinite(v)) return non_finite(v);
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

std::string format_significant(double v, int digits) {
  if (!std::isfinite(v)) return non_finite(v);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", std::clamp(digits, 1, 17), v);
  return buf;
}

}  // namespace lblcheck::reports
