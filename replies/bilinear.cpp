#include "replies/bilinear.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/ping.h"

namespace lblcheck {
namespace {

// Cell index and fraction along one axis, or false when outside.
bool locate_axis(double v, double from_m, double to_m, int count, int& cell, double& frac) {
  if (!(v >= from_m && v <= to_m)) return false;  // also refuses NaN
  const double u = (v - from_m) / (to_m - from_m) * (count - 1);
  double k = std::floor(u);
  double f = u - k;
  if (f < 1e-9) f = 0.0;
  if (f > 1.0 - 1e-9) {
    f = 0.0;
    k += 1.0;
  }
  if (k >= count - 1) {  // the far edge: the last cell at s = 1
    k = count - 2;
    f = 1.0;
  }
  cell = static_cast<int>(k);
  frac = f;
  return true;
}

}  // namespace

std::optional<CellPosition> locate_cell(const TableGrid& grid, double x_m, double y_m) {
  if (grid.nx < 2 || grid.ny < 2) return std::nullopt;  // not a grid of cells
  CellPosition cell;
  if (!locate_axis(x_m, grid.x0_m, grid.x1_m, grid.nx, cell.ix, cell.s)) return std::nullopt;
  if (!locate_axis(y_m, grid.y0_m, grid.y1_m, grid.ny, cell.iy, cell.t)) return std::nullopt;
  return cell;
}

BeaconReply interpolate_reply(const ReplyTable& table, std::size_t beacon, double x_m, double y_m) {
  BeaconReply out;
  if (beacon >= table.beacons.size()) return out;
  const std::optional<CellPosition> cell = locate_cell(table.grid, x_m, y_m);
  if (!cell) return out;
  const BeaconReply* corner[4] = {
      &table.at(cell->ix, cell->iy, beacon), &table.at(cell->ix + 1, cell->iy, beacon),
      &table.at(cell->ix, cell->iy + 1, beacon), &table.at(cell->ix + 1, cell->iy + 1, beacon)};
  const double s = cell->s, t = cell->t;
  const double weight[4] = {(1.0 - s) * (1.0 - t), s * (1.0 - t), (1.0 - s) * t, s * t};
  double value[4] = {0.0, 0.0, 0.0, 0.0};
  int bounces = 0;
  for (int k = 0; k < 4; ++k) {
    if (weight[k] == 0.0) continue;  // an unweighted "none" corner does not matter
    if (!corner[k]->replied) return out;
    value[k] = corner[k]->one_way_s;
    bounces = std::max(bounces, corner[k]->bounces);
  }
  out.replied = true;
  out.bounces = bounces;
  out.one_way_s = bilinear(value[0], value[1], value[2], value[3], s, t);
  return out;
}

double table_round_trip_s(const ReplyTable& table, std::size_t beacon, double x_m, double y_m,
                          double turnaround_s) {
  const BeaconReply reply = interpolate_reply(table, beacon, x_m, y_m);
  if (!reply.replied) return std::numeric_limits<double>::quiet_NaN();
  return round_trip_s(reply.one_way_s, turnaround_s);
}

}  // namespace lblcheck
