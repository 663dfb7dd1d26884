// The sweep's sampling lattice: a base grid of cells over the area, each of
// which adaptive refinement may split 3 x 3 (so the parent's centre stays
// the centre of its middle child and is never recomputed), down to
// max_level. A cell is named by (level, ix, iy) in that level's lattice.
#pragma once

#include <array>
#include <cstdint>

namespace lblcheck::sweep {

struct CellKey {
  int level = 0;
  int64_t ix = 0, iy = 0;
  bool operator==(const CellKey&) const = default;
};

struct SweepGrid {
  double x0_m = 0, y0_m = 0, x1_m = 100, y1_m = 100;
  int nx = 50, ny = 50;       // base cells
  double dx_m = 2, dy_m = 2;  // base cell size: the area divided evenly, close to the spacing asked
  int max_level = 0;

  // Validates the area and spacing; throws InputError naming `option`.
  static SweepGrid make(double x0_m, double y0_m, double x1_m, double y1_m, double spacing_m,
                        int max_level);

  static int64_t split(int levels);  // 3^levels
  int64_t nx_at(int level) const { return nx * split(level); }
  int64_t ny_at(int level) const { return ny * split(level); }
  double dx_at(int level) const { return dx_m / static_cast<double>(split(level)); }
  double dy_at(int level) const { return dy_m / static_cast<double>(split(level)); }
  double x_centre(const CellKey& k) const;
  double y_centre(const CellKey& k) const;
  std::array<double, 4> box(const CellKey& k) const;  // x0, y0, x1, y1
  double area_m2(int level) const { return dx_at(level) * dy_at(level); }
  bool contains(const CellKey& k) const {
    return k.ix >= 0 && k.iy >= 0 && k.ix < nx_at(k.level) && k.iy < ny_at(k.level);
  }
  // The cell of `level` that contains cell k (k.level >= level).
  static CellKey ancestor(const CellKey& k, int level);
  static CellKey middle_child(const CellKey& k) {
    return {k.level + 1, 3 * k.ix + 1, 3 * k.iy + 1};
  }
};

}  // namespace lblcheck::sweep
