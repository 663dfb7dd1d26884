// Sharded fuzz campaigns. Shard K of N runs the campaign's cases i with
// i mod N == K (FuzzOptions::shard_index), writes its report folder beside
// its final place and commits it by renaming it into DIR/fuzz-shard-K-of-N
// with shard.fuzz inside: a framed, checksummed record of everything that
// decides the results (per-property counts, each failure with its case,
// genome file and verdict), never timing, so two copies of a --max-cases
// shard agree byte for byte. The merge gives the campaign's report: counts
// summed, one failure per signature (the corpus's known one, else the
// lowest case, which the unsharded run would have found first), new vs
// known across all shards, new reproducers added to the corpus once.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fuzz/fuzz_runner.h"
#include "scale/framed_file.h"
#include "scale/shard_spec.h"
#include "scale/sweep_merge.h"

namespace lblcheck::scale {

// Where shard K runs before its commit (a fresh folder inside run_dir).
std::filesystem::path fuzz_shard_staging(const std::filesystem::path& run_dir,
                                         const ShardId& shard);

// Writes shard.fuzz into `staging` (holding the shard's report) and renames
// it into place; a copy already there is compared (identical: accepted once
// and `staging` removed; otherwise kept beside it as evidence).
CommitResult commit_fuzz_shard(const fuzz::FuzzOptions& options, const fuzz::FuzzReport& report,
                               const ShardId& shard, const std::filesystem::path& staging,
                               const std::filesystem::path& run_dir);

struct FuzzMerge {
  SweepMerge::State state = SweepMerge::State::kComplete;  // never kNextPhase
  int shards = 0;
  std::vector<int> missing;
  std::vector<ShardIssue> nondeterministic, damaged;
  uint64_t identical_copies = 0;
  uint64_t uncompared_copies = 0;  // copies of a clocked shard (its cases depend on the clock)
  fuzz::FuzzOptions options;
  fuzz::FuzzReport report;
  int new_signatures = 0;
};

// `inputs`: fuzz run folders (the shards' -o DIR) or shard folders. Copies
// the chosen reproducers into out/reproducers (and new ones into the corpus)
// and writes the report and out/merge.json.
FuzzMerge merge_fuzz(const std::vector<std::filesystem::path>& inputs, bool partial,
                     const std::filesystem::path& out);

// True when one of `inputs` holds fuzz shards (rather than a sharded sweep).
bool holds_fuzz_shards(const std::vector<std::filesystem::path>& inputs);

}  // namespace lblcheck::scale
