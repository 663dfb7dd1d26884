// Where a sharded sweep keeps its files (DIR is the run folder every shard
// is given with -o, on a file system all nodes share):
//   DIR/run.json                           the run (run_manifest.h)
//   DIR/phase-P/plan.tasks                 the tasks of refinement phase P > 0 (written by merge)
//   DIR/phase-P/shard-K-of-N.cells         shard K's cells of phase P (framed_file.h)
//   DIR/phase-P/shard-K-of-N.cells.differs-CRC   a second copy with other bytes
//   DIR/phase-P/shard-K-of-N.resources.json      its timing (not part of the result)
// Phase 0 is the base grid; phase P refines level P - 1 (its plan needs
// every cell before it, so the merge writes it).
#pragma once

#include <filesystem>
#include <string>

namespace lblcheck::scale {

inline std::filesystem::path phase_dir(const std::filesystem::path& run, int phase) {
  return run / ("phase-" + std::to_string(phase));
}
inline std::filesystem::path plan_file(const std::filesystem::path& run, int phase) {
  return phase_dir(run, phase) / "plan.tasks";
}
inline std::string shard_file_name(int shard, int shards) {
  return "shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".cells";
}
inline std::filesystem::path shard_file(const std::filesystem::path& run, int phase, int shard,
                                        int shards) {
  return phase_dir(run, phase) / shard_file_name(shard, shards);
}
inline std::filesystem::path resources_file(const std::filesystem::path& run, int phase, int shard,
                                            int shards) {
  return phase_dir(run, phase) /
         ("shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".resources.json");
}

// The highest phase with a plan in `run` (0 when there is none: the base grid).
int latest_planned_phase(const std::filesystem::path& run, int max_level);

}  // namespace lblcheck::scale
