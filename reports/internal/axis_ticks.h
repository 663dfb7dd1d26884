// Tick spacing and tick labels chosen here rather than by PLplot, whose
// automatic labels use a detached "(x10^-2)" exponent that gets clipped and
// misread; knowing the labels also lets the layout size the margin for them.
#pragma once

#include <string>

#include "reports/internal/axis_range.h"

namespace lblcheck::reports {

struct Ticks {
  double step = 1.0;  // between major ticks: 1, 2 or 5 x 10^k
  int minor_per_major = 5;
};

// About `target` major ticks over the range.
Ticks nice_ticks(AxisRange range, int target = 6);

// The label of a tick at `value`: plain decimals with as many places as the
// step needs ("0.025", "500020"); %g exponent form for very large or small
// magnitudes. A value within rounding of zero prints as "0".
std::string tick_label(double value, double step);

// Length in characters of the longest label of the major ticks in `range`.
int longest_tick_label(AxisRange range, Ticks ticks);

}  // namespace lblcheck::reports
