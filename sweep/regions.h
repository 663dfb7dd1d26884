// Failure regions: connected components (leaves touching at an edge or a
// corner, across refinement levels) of failing leaves that share one
// attribution, each summarised by
// its extent, its verdicts and its worst cell (the reproducer's ping).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sweep/cell_result.h"
#include "sweep/grid.h"

namespace lblcheck::sweep {

struct Region {
  int id = 0;  // 1-based, in report order
  Attribution attribution = Attribution::kNone;
  std::array<int, kVerdictCount> verdict_counts{};  // leaves per verdict
  std::array<double, 4> bbox_m{};                   // x0, y0, x1, y1 of the leaves' extents
  double area_m2 = 0.0;                             // sum of leaf areas
  std::array<double, 2> centroid_m{};               // area-weighted leaf centres
  size_t worst_cell = 0;                            // index into the sweep's cells
  std::vector<size_t> cells;                        // indices into the sweep's cells
  std::string name() const { return "R" + std::to_string(id); }
};

// Ordered: ESTIMATOR_DEFECT first, then SIGNAL, then GEOMETRY_LIMIT; larger
// area first; ties by centroid. The worst cell: the most severe verdict
// (CRASH, TIMEOUT, INVALID, WRONG_FIX, NO_FIX), then the largest error, then
// the closest to the centroid (the ping deepest inside the region).
std::vector<Region> find_regions(const SweepGrid& grid, const std::vector<CellResult>& cells);

// The region's boundary as line segments {x0, y0, x1, y1} (m): every leaf
// side that does not border another leaf of the region (holes included).
std::vector<std::array<double, 4>> region_outline(const SweepGrid& grid,
                                                  const std::vector<CellResult>& cells,
                                                  const Region& region);

}  // namespace lblcheck::sweep
