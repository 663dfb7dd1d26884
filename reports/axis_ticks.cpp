#include "reports/internal/axis_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lblcheck::reports {

Ticks nice_ticks(AxisRange range, int target) {
  const double raw = range.span() / std::max(target, 1);
  if (!(raw > 0) || !std::isfinite(raw)) return {};
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / decade;
  if (m < 1.5) return {decade, 5};
  if (m < 3.5) return {2 * decade, 4};
  if (m < 7.5) return {5 * decade, 5};
  return {10 * decade, 5};
}

std::string tick_label(double value, double step) {
  char buf[48];
  if (std::abs(value) < step * 1e-6) value = 0.0;  // -0 and 1e-17 noise print as "0"
  const double magnitude = std::max(std::abs(value), step);
  if (magnitude >= 1e7 || step < 1e-5) {
    std::snprintf(buf, sizeof buf, "%.4g", value);
  } else {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  return buf;
}

int longest_tick_label(AxisRange range, Ticks ticks) {
  if (!(ticks.step > 0)) return 1;
  std::size_t longest = 1;
  const double first = std::ceil(range.lo / ticks.step - 1e-9);
  for (int k = 0; k < 100; ++k) {
    const double v = (first + k) * ticks.step;
    if (v > range.hi + ticks.step * 1e-9) break;
    longest = std::max(longest, tick_label(v, ticks.step).size());
  }
  return static_cast<int>(longest);
}

}  // namespace lblcheck::reports
