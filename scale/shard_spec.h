// Which shard of a sharded run this process computes (`--shard K/N`, K from
// 0 as Slurm's array task ids with --array=0-(N-1)), which shard owns a
// cell (a fixed hash of the cell, so the assignment needs no coordination
// and balances the expensive cells near failure boundaries), and shard
// sets written as sbatch --array lists ("2,5-6").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sweep/grid.h"

namespace lblcheck::scale {

struct ShardId {
  int index = 0;             // K, 0 .. count - 1
  int count = 1;             // N
  std::string name() const;  // "K/N"
};

// Parses "K/N" (0 <= K < N <= 100000). Throws InputError naming `option`.
ShardId parse_shard(const std::string& text, const std::string& option);

// The shard (0 .. count - 1) that computes cell `key`.
int shard_of(const sweep::CellKey& key, int count);

// Sorted shard indices as an sbatch --array list: {2, 5, 6} -> "2,5-6".
std::string array_list(const std::vector<int>& indices);

}  // namespace lblcheck::scale
