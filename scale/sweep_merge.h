// `lblcheck merge` of a sharded sweep: every committed shard file of the
// run folders given, checked (frame, checksum, header), duplicates compared
// byte for byte, then the cells put back in the order a whole sweep computes
// them (each task's owner is shard_of(), so the shards' files are read in
// step, never sorted). After a refinement level the merge plans the next
// phase (its tasks need every cell before them); after the last one it
// gives the SweepResult a whole sweep with the same options gives, so the
// report is written by the same code.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scale/run_manifest.h"
#include "sweep/regions.h"
#include "sweep/sweep_runner.h"

namespace lblcheck::scale {

struct ShardIssue {
  int phase = 0, shard = 0;
  std::string what;
  std::vector<std::filesystem::path> files;
};

struct SweepMerge {
  enum class State {
    kNextPhase,   // a phase merged, the next one planned: run the shards again
    kComplete,    // the report's result is ready
    kIncomplete,  // shards missing: refused (nothing merged)
    kPartial,     // shards missing, merged anyway (--partial): an incomplete report
  };
  State state = State::kComplete;
  int phase = 0;                             // the phase merged (or found incomplete)
  uint64_t next_tasks = 0;                   // kNextPhase: tasks of phase + 1
  std::vector<int> missing;                  // shards of `phase` without a committed file
  std::vector<ShardIssue> nondeterministic;  // copies of one shard that disagree
  std::vector<ShardIssue> damaged;           // files that are not committed shard files
  uint64_t identical_copies = 0;             // duplicates accepted once
  std::vector<std::filesystem::path> run_dirs;
  SweepManifest manifest;
  sweep::SweepResult result;  // kComplete, kPartial
  std::vector<sweep::Region> regions;
};

// `inputs`: run folders, or folders whose subfolders are run folders.
// Throws InputError when they hold no run, or runs that differ.
SweepMerge merge_sweep(const std::vector<std::filesystem::path>& inputs, bool partial);

// The report folder (kComplete, kPartial: the whole sweep's files, the
// partial one marked in summary.json) and OUT/merge.json in every state.
void write_merge_outputs(const std::filesystem::path& out, const SweepMerge& merge);

// The run folders among `inputs` (a folder with run.json, or its subfolders that have one).
std::vector<std::filesystem::path> find_run_dirs(const std::vector<std::filesystem::path>& inputs,
                                                 const std::string& marker);

}  // namespace lblcheck::scale
