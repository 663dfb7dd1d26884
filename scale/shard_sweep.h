// One shard of one phase of a sharded sweep: the cells of the phase's tasks
// that shard_of() assigns to this shard, computed by the same engine as a
// whole sweep, streamed to the shard's framed file in task order and
// committed once complete. The shard holds one chunk of tasks at a time
// (its memory does not grow with the grid). A stopped or killed shard
// commits nothing; it is run again.
#pragma once

#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "scale/framed_file.h"
#include "scale/run_manifest.h"
#include "scale/shard_spec.h"
#include "sweep/sweep_runner.h"

namespace lblcheck::scale {

struct ShardSweepResult {
  int phase = 0;
  uint64_t cells = 0;
  bool complete = false;  // false: stopped early, nothing committed
  CommitResult commit;
  ResourceSummary resources;
  std::optional<sweep::CreateFailure> create_failure;
  double elapsed_s = 0.0;
};

// `phase` unset: the latest phase planned in run_dir. Writes (or checks)
// run.json. Throws InputError for a phase without a plan or a run_dir that
// holds another sweep.
ShardSweepResult run_sweep_shard(const SweepManifest& manifest,
                                 const sweep::ClientFactory& make_client, const ShardId& shard,
                                 std::optional<int> phase, const std::filesystem::path& run_dir,
                                 const sweep::SweepControl& control = {});

// The header line of shard files and plans (their meaning is in the JSON).
std::string shard_header(const nlohmann::json& meta);
nlohmann::json parse_header(const std::string& line, const std::filesystem::path& file);

}  // namespace lblcheck::scale
