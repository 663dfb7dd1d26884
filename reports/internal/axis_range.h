// Axis limits from data: finite values only, a readable margin, never an
// empty or inverted range (PLplot rejects those and would draw nothing).
#pragma once

#include <optional>
#include <span>
#include <string>

namespace lblcheck::reports {

struct AxisRange {
  double lo = 0.0, hi = 1.0;
  double span() const { return hi - lo; }
};

// Running min/max over the finite values seen.
class RangeAccumulator {
 public:
  void add(double v);
  void add(std::span<const double> values);
  std::optional<AxisRange> range() const;

 private:
  double lo_ = 0.0, hi_ = 0.0;
  bool any_ = false;
};

// The limits to draw: explicit bounds win; the others come from the data
// widened by `margin` x span on each side. A single value (or no data) gets a
// unit-sized range around it. Throws InputError naming `what` if explicit
// bounds are non-finite or lo >= hi.
AxisRange resolve_range(std::optional<AxisRange> data, std::optional<double> lo,
                        std::optional<double> hi, double margin, const std::string& what);

}  // namespace lblcheck::reports
