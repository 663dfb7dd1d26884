#include "sweep/grid.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.h"

namespace lblcheck::sweep {

namespace {
// Bounds that keep every lattice index well inside int64 and memory sane.
constexpr int kMaxLevel = 6;
constexpr double kMaxBaseCells = 25e6;
}  // namespace

int64_t SweepGrid::split(int levels) {
  int64_t s = 1;
  for (int i = 0; i < levels; ++i) s *= 3;
  return s;
}

SweepGrid SweepGrid::make(double x0_m, double y0_m, double x1_m, double y1_m, double spacing_m,
                          int max_level) {
  for (double v : {x0_m, y0_m, x1_m, y1_m}) {
    if (!std::isfinite(v)) throw InputError::option("area", "area corners must be finite numbers");
  }
  if (!(x1_m > x0_m) || !(y1_m > y0_m)) {
    throw InputError::option("area", "area must be X0,Y0,X1,Y1 with X1 > X0 and Y1 > Y0");
  }
  if (!std::isfinite(spacing_m) || spacing_m <= 0.0) {
    throw InputError::option("spacing_m", "spacing must be a finite number > 0 m");
  }
  if (max_level < 0 || max_level > kMaxLevel) {
    throw InputError::option("refine_levels",
                     "refinement levels must be 0.." + std::to_string(kMaxLevel));
  }
  const double nx_real = std::max(1.0, std::round((x1_m - x0_m) / spacing_m));
  const double ny_real = std::max(1.0, std::round((y1_m - y0_m) / spacing_m));
  if (nx_real * ny_real > kMaxBaseCells) {
    char cells[32];
    std::snprintf(cells, sizeof cells, "%.3g", nx_real * ny_real);
    throw InputError::option("spacing_m",
                             std::string("spacing too fine for the area: ") + cells +
                                 " cells (max 25e6); use a wider spacing or a smaller area");
  }
  SweepGrid g;
  g.x0_m = x0_m, g.y0_m = y0_m, g.x1_m = x1_m, g.y1_m = y1_m;
  g.nx = static_cast<int>(nx_real);
  g.ny = static_cast<int>(ny_real);
  g.dx_m = (x1_m - x0_m) / g.nx;
  g.dy_m = (y1_m - y0_m) / g.ny;
  g.max_level = max_level;
  return g;
}

double SweepGrid::x_centre(const CellKey& k) const {
  return x0_m + (static_cast<double>(k.ix) + 0.5) * dx_at(k.level);
}
double SweepGrid::y_centre(const CellKey& k) const {
  return y0_m + (static_cast<double>(k.iy) + 0.5) * dy_at(k.level);
}

std::array<double, 4> SweepGrid::box(const CellKey& k) const {
  const double dx = dx_at(k.level), dy = dy_at(k.level);
  return {x0_m + static_cast<double>(k.ix) * dx, y0_m + static_cast<double>(k.iy) * dy,
          x0_m + static_cast<double>(k.ix + 1) * dx, y0_m + static_cast<double>(k.iy + 1) * dy};
}

CellKey SweepGrid::ancestor(const CellKey& k, int level) {
  const int64_t s = split(k.level - level);
  return {level, k.ix / s, k.iy / s};
}

}  // namespace lblcheck::sweep
