// Running a sharded sweep or fuzz campaign on a batch engine without a
// scheduler of our own: a Slurm job array (one task per shard,
// SLURM_ARRAY_TASK_ID) and a merge job that depends on it
// (--dependency=afterany, so it runs and reports even when tasks fail),
// which submits the next refinement phase itself; or GNU parallel on one
// machine or over ssh, with a joblog per phase and --resume-failed.
//   DIR/run/      the shards' run folder      DIR/report/  the merged report
//   DIR/slurm/    shard.sbatch, merge.sbatch, token, logs, merge.rc
//   DIR/parallel/ joblog-phase-P
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lblcheck::scale {

struct BatchJob {
  std::string kind;                      // "sweep" | "fuzz"
  std::vector<std::string> worker_args;  // the sweep's or the campaign's own options
  int shards = 1;
  std::filesystem::path dir;
  std::filesystem::path lblcheck;  // the executable the nodes run (default: this one)
  // Slurm
  std::string partition, time_limit, mem_per_task;
  std::vector<std::string> sbatch_options;  // passed through, e.g. --account=X
  // GNU parallel
  int jobs = 0;                               // 0: one per core
  std::vector<std::string> parallel_options;  // passed through, e.g. --sshlogin host
};

// The two Slurm scripts (text), as written into DIR/slurm/.
struct SlurmScripts {
  std::string shard, merge;
};
SlurmScripts slurm_scripts(const BatchJob& job, const std::string& token);

struct SlurmSubmission {
  std::string array_job_id, merge_job_id;
  std::filesystem::path shard_script, merge_script;
};
// Writes the scripts and the token, submits both with sbatch. Throws
// SetupError when sbatch fails (its output in the message).
SlurmSubmission submit_slurm(const BatchJob& job);

// Waits until no job of this run is queued or running (squeue, polled),
// then returns the last merge's exit code (3 when no merge ran).
int wait_for_slurm(const BatchJob& job, double poll_s = 2.0);

// The GNU parallel command of one phase (for --dry-run and the runner).
std::string parallel_command(const BatchJob& job, int phase);
// Runs every phase through GNU parallel and the merges; returns the last
// merge's exit code. Rerun, it resumes: tasks that succeeded are skipped.
int run_parallel(const BatchJob& job, bool dry_run);

std::string shell_quote(const std::string& s);

}  // namespace lblcheck::scale
