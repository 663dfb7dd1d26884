// Adaptive refinement: a leaf whose (verdict, attribution) differs from an
// edge neighbour's is split 3 x 3. Its own sample becomes the middle child
// (same centre, not recomputed); the 8 others are new tasks. Repeated level
// by level, this outlines a hole far smaller than the base spacing at the
// cost of its boundary only.
#pragma once

#include <vector>

#include "sweep/cell_result.h"
#include "sweep/grid.h"
#include "sweep/leaf_index.h"

namespace lblcheck::sweep {

struct CellTask {
  CellKey key;
  double x_m = 0, y_m = 0;
};

// The base level's tasks, column-wise from the lower-left (as the paper
// numbers its receivers): task i is column i / ny, row i % ny.
CellTask base_task(const SweepGrid& grid, int64_t index);
std::vector<CellTask> base_tasks(const SweepGrid& grid);

// Marks the leaves of `level` to split, re-keys their samples to their middle
// child (in `cells` and `leaves`) and returns the new tasks of level + 1, in
// a deterministic order (sample order, then child column-wise).
std::vector<CellTask> refine_tasks(const SweepGrid& grid, int level, std::vector<CellResult>& cells,
                                   LeafIndex& leaves);

}  // namespace lblcheck::sweep
