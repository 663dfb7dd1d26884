#include "sweep/leaf_index.h"

namespace lblcheck::sweep {

LeafIndex::LeafIndex(const SweepGrid& grid)
    : grid_(grid), base_(static_cast<size_t>(grid.nx) * grid.ny, -1) {}

void LeafIndex::set(const CellKey& key, int64_t sample) {
  if (key.level == 0) {
    base_[key.ix * grid_.ny + key.iy] = sample;
  } else {
    fine_[pack(key)] = sample;
  }
}

void LeafIndex::erase(const CellKey& key) {
  if (key.level == 0) {
    base_[key.ix * grid_.ny + key.iy] = -1;
  } else {
    fine_.erase(pack(key));
  }
}

int64_t LeafIndex::at(const CellKey& key) const {
  if (!grid_.contains(key)) return -1;
  if (key.level == 0) return base_[key.ix * grid_.ny + key.iy];
  const auto it = fine_.find(pack(key));
  return it == fine_.end() ? -1 : it->second;
}

int64_t LeafIndex::containing(const CellKey& key) const {
  if (!grid_.contains(key)) return -1;
  for (int level = key.level; level >= 0; --level) {
    const int64_t sample = at(SweepGrid::ancestor(key, level));
    if (sample >= 0) return sample;
  }
  return -1;
}

int64_t LeafIndex::finest_leaf(int64_t fx, int64_t fy, CellKey* leaf) const {
  const CellKey finest{grid_.max_level, fx, fy};
  for (int level = grid_.max_level; level >= 0; --level) {
    const CellKey k = SweepGrid::ancestor(finest, level);
    const int64_t sample = at(k);
    if (sample >= 0) {
      *leaf = k;
      return sample;
    }
  }
  return -1;
}

}  // namespace lblcheck::sweep
