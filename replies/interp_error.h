// The error bilinear interpolation in a reply-time table makes (the paper's
// Figure 11): the interpolated one-way time against the exact time
// (distance / c) on a grid `refine` times finer than the table's. The range
// function r(x, y) is convex with curvature ~ 1 / r, so the bilinear error
// (<= h^2 / 8 x curvature, h the spacing) peaks in the cells next to each
// beacon and fades as 1 / r away from it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "replies/reply_table.h"

namespace lblcheck {

struct InterpErrorMap {
  Beacon beacon;
  // error_s[iy * fine.nx + ix] = interpolated - exact at fine.node(ix, iy);
  // NaN where the table gives no reply there.
  std::vector<double> error_s;
  double max_abs_error_s = 0.0;  // over the points with a reply
  double rms_error_s = 0.0;
  double max_x_m = 0.0, max_y_m = 0.0;    // where |error| is largest
  double max_distance_to_beacon_m = 0.0;  // horizontal+vertical distance of that point
  std::size_t no_reply_points = 0;
};

struct InterpErrorResult {
  TableGrid fine;  // the table's area, spacing / refine
  double sound_speed_mps = 0.0;
  std::vector<InterpErrorMap> beacons;  // table order
};

// `refine` >= 1 (the paper-style study uses 10); `threads` <= 0: all cores.
// The result is identical for any thread count. Throws InputError when the
// finer grid would exceed kMaxTableEntries points.
InterpErrorResult interpolation_error(const ReplyTable& table, int refine, int threads);

}  // namespace lblcheck
