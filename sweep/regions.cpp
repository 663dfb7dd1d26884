#include "sweep/regions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sweep/leaf_index.h"

namespace lblcheck::sweep {

namespace {

int attribution_rank(Attribution a) {
  switch (a) {
    case Attribution::kEstimatorDefect:
      return 0;
    case Attribution::kSignal:
      return 1;
    case Attribution::kGeometryLimit:
      return 2;
    case Attribution::kNone:
      return 3;
  }
  return 3;
}

void summarise(const SweepGrid& grid, const std::vector<CellResult>& cells, Region& r) {
  r.bbox_m = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  double cx = 0, cy = 0;
  for (size_t i : r.cells) {
    const CellResult& c = cells[i];
    const auto box = grid.box(c.key);
    r.bbox_m[0] = std::min(r.bbox_m[0], box[0]);
    r.bbox_m[1] = std::min(r.bbox_m[1], box[1]);
    r.bbox_m[2] = std::max(r.bbox_m[2], box[2]);
    r.bbox_m[3] = std::max(r.bbox_m[3], box[3]);
    const double a = grid.area_m2(c.key.level);
    r.area_m2 += a;
    cx += a * c.x_m;
    cy += a * c.y_m;
    ++r.verdict_counts[static_cast<int>(c.verdict)];
  }
  r.centroid_m = {cx / r.area_m2, cy / r.area_m2};
  auto worse = [&](size_t a, size_t b) {  // true when a is worse than b
    const CellResult &ca = cells[a], &cb = cells[b];
    if (verdict_severity(ca.verdict) != verdict_severity(cb.verdict))
      return verdict_severity(ca.verdict) > verdict_severity(cb.verdict);
    const double ea = std::isfinite(ca.err_m) ? ca.err_m : -1.0;
    const double eb = std::isfinite(cb.err_m) ? cb.err_m : -1.0;
    if (ea != eb) return ea > eb;
    const double da = std::hypot(ca.x_m - r.centroid_m[0], ca.y_m - r.centroid_m[1]);
    const double db = std::hypot(cb.x_m - r.centroid_m[0], cb.y_m - r.centroid_m[1]);
    if (da != db) return da < db;
    return a < b;
  };
  r.worst_cell = r.cells.front();
  for (size_t i : r.cells) {
    if (worse(i, r.worst_cell)) r.worst_cell = i;
  }
}

}  // namespace

std::vector<Region> find_regions(const SweepGrid& grid, const std::vector<CellResult>& cells) {
  LeafIndex leaves(grid);
  for (size_t i = 0; i < cells.size(); ++i) leaves.set(cells[i].key, static_cast<int64_t>(i));
  std::vector<char> seen(cells.size(), 0);
  std::vector<Region> regions;
  std::vector<size_t> stack;
  for (size_t seed = 0; seed < cells.size(); ++seed) {
    if (seen[seed] || !cells[seed].failing()) continue;
    Region r;
    r.attribution = cells[seed].attribution;
    seen[seed] = 1;
    stack.push_back(seed);
    while (!stack.empty()) {
      const size_t s = stack.back();
      stack.pop_back();
      r.cells.push_back(s);
      leaves.for_each_touching_neighbour(cells[s].key, [&](int64_t n) {
        const auto ni = static_cast<size_t>(n);
        if (!seen[ni] && cells[ni].failing() && cells[ni].attribution == r.attribution) {
          seen[ni] = 1;
          stack.push_back(ni);
        }
      });
    }
    std::sort(r.cells.begin(), r.cells.end());
    summarise(grid, cells, r);
    regions.push_back(std::move(r));
  }
  std::sort(regions.begin(), regions.end(), [](const Region& a, const Region& b) {
    if (a.attribution != b.attribution) {
      return attribution_rank(a.attribution) < attribution_rank(b.attribution);
    }
    if (a.area_m2 != b.area_m2) return a.area_m2 > b.area_m2;
    if (a.centroid_m[0] != b.centroid_m[0]) return a.centroid_m[0] < b.centroid_m[0];
    return a.centroid_m[1] < b.centroid_m[1];
  });
  for (size_t i = 0; i < regions.size(); ++i) regions[i].id = static_cast<int>(i) + 1;
  return regions;
}

std::vector<std::array<double, 4>> region_outline(const SweepGrid& grid,
                                                  const std::vector<CellResult>& cells,
                                                  const Region& region) {
  LeafIndex leaves(grid);
  for (size_t i = 0; i < cells.size(); ++i) leaves.set(cells[i].key, static_cast<int64_t>(i));
  std::vector<char> member(cells.size(), 0);
  for (size_t i : region.cells) member[i] = 1;
  const int L = grid.max_level;
  const double fdx = grid.dx_at(L), fdy = grid.dy_at(L);
  std::vector<std::array<double, 4>> segments;
  for (size_t i : region.cells) {
    const CellKey& k = cells[i].key;
    const auto box = grid.box(k);
    leaves.for_each_side_run(k, [&](int side, int64_t t0, int64_t t1, int64_t sample) {
      if (sample >= 0 && member[static_cast<size_t>(sample)]) return;
      if (side < 2) {
        const double y = side == 0 ? box[1] : box[3];
        const double xa = grid.x0_m + static_cast<double>(t0) * fdx;
        const double xb = grid.x0_m + static_cast<double>(t1) * fdx;
        if (!segments.empty() && segments.back()[1] == y && segments.back()[3] == y &&
            std::abs(segments.back()[2] - xa) < 1e-9 * (1 + std::abs(xa))) {
          segments.back()[2] = xb;  // extend the run
        } else {
          segments.push_back({xa, y, xb, y});
        }
      } else {
        const double x = side == 2 ? box[0] : box[2];
        const double ya = grid.y0_m + static_cast<double>(t0) * fdy;
        const double yb = grid.y0_m + static_cast<double>(t1) * fdy;
        if (!segments.empty() && segments.back()[0] == x && segments.back()[2] == x &&
            std::abs(segments.back()[3] - ya) < 1e-9 * (1 + std::abs(ya))) {
          segments.back()[3] = yb;
        } else {
          segments.push_back({x, ya, x, yb});
        }
      }
    });
  }
  return segments;
}

}  // namespace lblcheck::sweep
