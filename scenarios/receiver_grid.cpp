#include <stdexcept>
#include <string>

#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

// Coordinate of point i of n along [lo, hi]. A single edge-inclusive point
// sits in the middle: with both edges asked for there is no better choice,
// and (nx - 1) would divide by zero.
double axis_m(double lo_m, double hi_m, int i, int n, bool cell_centred) {
  if (cell_centred) {
    return lo_m + (i + 0.5) * (hi_m - lo_m) / n;
  }
  if (n == 1) {
    return 0.5 * (lo_m + hi_m);
  }
  return lo_m + i * (hi_m - lo_m) / (n - 1);
}

}  // namespace

Vec3 ReceiverGrid::point(int index) const {
  // 64-bit product: an unvalidated grid must not overflow int here.
  if (nx < 1 || ny < 1 || index < 0 || index >= static_cast<long long>(nx) * ny) {
    throw std::out_of_range("ReceiverGrid::point: index " + std::to_string(index) + " outside a " +
                            std::to_string(nx) + " x " + std::to_string(ny) + " grid");
  }
  const int ix = index / ny;  // column-wise: index = ix * ny + iy
  const int iy = index % ny;
  return Vec3(axis_m(x0_m, x1_m, ix, nx, cell_centred), axis_m(y0_m, y1_m, iy, ny, cell_centred),
              depth_m);
}

}  // namespace lblcheck
