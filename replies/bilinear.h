// The paper's bilinear interpolation in a reply-time table:
//   T = [T1 (1 - s) + T2 s] (1 - t) + [T3 (1 - s) + T4 s] t,
//   s = (x - x1) / (x2 - x1), t = (y - y1) / (y2 - y1),
// with X1 = (x1, y1), X2 = (x2, y1), X3 = (x1, y2), X4 = (x2, y2) the cell's
// corners. Only positions inside the table are interpolated: outside is "no
// reply", never an extrapolation.
#pragma once

#include <cstddef>
#include <optional>

#include "replies/reply_source.h"
#include "replies/reply_table.h"

namespace lblcheck {

// The paper's equation, as written (s, t in [0, 1]).
inline double bilinear(double t1, double t2, double t3, double t4, double s, double t) {
  return (t1 * (1.0 - s) + t2 * s) * (1.0 - t) + (t3 * (1.0 - s) + t4 * s) * t;
}

// Where a horizontal position falls in a table: the cell's lower-left node
// (ix, iy) and the fractions s, t. A fraction within 1e-9 of 0 or 1 is
// snapped to it, so a position on a node reads that node's value exactly.
struct CellPosition {
  int ix = 0, iy = 0;
  double s = 0.0, t = 0.0;
};

// nullopt when (x_m, y_m) is outside the grid's x0..x1, y0..y1 (edges are inside).
std::optional<CellPosition> locate_cell(const TableGrid& grid, double x_m, double y_m);

// The interpolated reply of `beacon` at (x_m, y_m). No reply when the
// position is outside the table or when a corner that carries weight (s or t
// not 0 / 1 on its side) has no reply: a "none" is never blended in. The
// arrival reported is the latest among the weighted corners (direct only when
// all of them are direct).
BeaconReply interpolate_reply(const ReplyTable& table, std::size_t beacon, double x_m, double y_m);

// Round trip the estimator is given: 2 x one-way + turnaround (core/ping.h),
// NaN for no reply.
double table_round_trip_s(const ReplyTable& table, std::size_t beacon, double x_m, double y_m,
                          double turnaround_s);

}  // namespace lblcheck
