#include "sweep/refinement.h"

namespace lblcheck::sweep {

namespace {
bool same_class(const CellResult& a, const CellResult& b) {
  return a.verdict == b.verdict && a.attribution == b.attribution;
}
}  // namespace

CellTask base_task(const SweepGrid& grid, int64_t index) {
  const CellKey k{0, index / grid.ny, index % grid.ny};
  return {k, grid.x_centre(k), grid.y_centre(k)};
}

std::vector<CellTask> base_tasks(const SweepGrid& grid) {
  const int64_t n = static_cast<int64_t>(grid.nx) * grid.ny;
  std::vector<CellTask> tasks;
  tasks.reserve(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) tasks.push_back(base_task(grid, i));
  return tasks;
}

std::vector<CellTask> refine_tasks(const SweepGrid& grid, int level, std::vector<CellResult>& cells,
                                   LeafIndex& leaves) {
  // At this point no leaf is finer than `level`, so each side of a leaf of
  // `level` has exactly one neighbour: same level or coarser.
  std::vector<size_t> marked;
  for (size_t s = 0; s < cells.size(); ++s) {
    const CellKey& k = cells[s].key;
    if (k.level != level) continue;
    const CellKey sides[4] = {{level, k.ix - 1, k.iy},
                              {level, k.ix + 1, k.iy},
                              {level, k.ix, k.iy - 1},
                              {level, k.ix, k.iy + 1}};
    for (const CellKey& n : sides) {
      const int64_t other = leaves.containing(n);
      if (other >= 0 && !same_class(cells[s], cells[static_cast<size_t>(other)])) {
        marked.push_back(s);
        break;
      }
    }
  }
  std::vector<CellTask> tasks;
  tasks.reserve(marked.size() * 8);
  for (size_t s : marked) {
    const CellKey parent = cells[s].key;
    const CellKey middle = SweepGrid::middle_child(parent);
    leaves.erase(parent);
    leaves.set(middle, static_cast<int64_t>(s));
    cells[s].key = middle;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        const CellKey child{level + 1, 3 * parent.ix + a, 3 * parent.iy + b};
        if (child == middle) continue;
        tasks.push_back({child, grid.x_centre(child), grid.y_centre(child)});
      }
    }
  }
  return tasks;
}

}  // namespace lblcheck::sweep
