// Which sample is the leaf at each place of the multi-level lattice: the
// base level is dense (a million cells need no hashing), finer levels are
// sparse (only around verdict boundaries).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sweep/grid.h"

namespace lblcheck::sweep {

class LeafIndex {
 public:
  explicit LeafIndex(const SweepGrid& grid);

  void set(const CellKey& key, int64_t sample);
  void erase(const CellKey& key);
  // The sample whose leaf is exactly `key`, or -1.
  int64_t at(const CellKey& key) const;
  // The sample whose leaf contains cell `key` (that cell or a coarser
  // ancestor), or -1 when outside the grid or covered by finer leaves.
  int64_t containing(const CellKey& key) const;

  // Calls fn(sample) once per distinct leaf sharing an edge with leaf `key`
  // (finer, equal or coarser leaves alike).
  template <typename Fn>
  void for_each_edge_neighbour(const CellKey& key, Fn&& fn) const;

  // The same, plus the leaves touching only a corner of leaf `key` (a leaf
  // may be reported twice; callers keep a seen set).
  template <typename Fn>
  void for_each_touching_neighbour(const CellKey& key, Fn&& fn) const;

  // Calls fn(side, t_begin, t_end, sample) for each run of one side of leaf
  // `key` that borders one leaf (sample -1: outside the grid). side: 0 south,
  // 1 north, 2 west, 3 east; t in finest-lattice units along x (south, north)
  // or y (west, east).
  template <typename Fn>
  void for_each_side_run(const CellKey& key, Fn&& fn) const;

 private:
  static uint64_t pack(const CellKey& k) {
    return (static_cast<uint64_t>(k.level) << 58) | (static_cast<uint64_t>(k.ix) << 29) |
           static_cast<uint64_t>(k.iy);
  }
  int64_t finest_leaf(int64_t fx, int64_t fy, CellKey* leaf) const;

  SweepGrid grid_;
  std::vector<int64_t> base_;  // index ix * ny + iy
  std::unordered_map<uint64_t, int64_t> fine_;
};

template <typename Fn>
void LeafIndex::for_each_side_run(const CellKey& key, Fn&& fn) const {
  // Walk each side in finest-lattice units just outside the leaf, jumping
  // over each neighbour leaf found, so a side costs one lookup per neighbour.
  const int L = grid_.max_level;
  const int64_t s = SweepGrid::split(L - key.level);
  const int64_t fx0 = key.ix * s, fy0 = key.iy * s;
  const int64_t fx_end = grid_.nx_at(L), fy_end = grid_.ny_at(L);
  auto walk = [&](int side, bool along_x, int64_t fixed) {
    const int64_t begin = along_x ? fx0 : fy0;
    if (fixed < 0 || fixed >= (along_x ? fy_end : fx_end)) {
      fn(side, begin, begin + s, int64_t{-1});
      return;
    }
    for (int64_t t = begin; t < begin + s;) {
      CellKey leaf;
      const int64_t sample = along_x ? finest_leaf(t, fixed, &leaf) : finest_leaf(fixed, t, &leaf);
      if (sample < 0) {
        fn(side, t, t + 1, int64_t{-1});
        ++t;
        continue;
      }
      const int64_t ls = SweepGrid::split(L - leaf.level);
      const int64_t next = std::min(begin + s, ((along_x ? leaf.ix : leaf.iy) + 1) * ls);
      fn(side, t, next, sample);
      t = next;
    }
  };
  walk(0, true, fy0 - 1);
  walk(1, true, fy0 + s);
  walk(2, false, fx0 - 1);
  walk(3, false, fx0 + s);
}

template <typename Fn>
void LeafIndex::for_each_edge_neighbour(const CellKey& key, Fn&& fn) const {
  for_each_side_run(key, [&](int, int64_t, int64_t, int64_t sample) {
    if (sample >= 0) fn(sample);
  });
}

template <typename Fn>
void LeafIndex::for_each_touching_neighbour(const CellKey& key, Fn&& fn) const {
  for_each_edge_neighbour(key, fn);
  const int L = grid_.max_level;
  const int64_t s = SweepGrid::split(L - key.level);
  const int64_t fx0 = key.ix * s, fy0 = key.iy * s;
  for (const int64_t fx : {fx0 - 1, fx0 + s}) {
    for (const int64_t fy : {fy0 - 1, fy0 + s}) {
      if (fx < 0 || fy < 0 || fx >= grid_.nx_at(L) || fy >= grid_.ny_at(L)) continue;
      CellKey leaf;
      const int64_t sample = finest_leaf(fx, fy, &leaf);
      if (sample >= 0) fn(sample);
    }
  }
}

}  // namespace lblcheck::sweep
