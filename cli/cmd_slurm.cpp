// `lblcheck slurm sweep|fuzz [options] -o DIR`: a sharded sweep or fuzz
// campaign as a Slurm job array plus a merge job (or through GNU parallel
// with --engine parallel). Every option this command does not know is the
// sweep's or the campaign's, passed to each shard as given.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/log_output.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "scale/batch_engine.h"

namespace lblcheck::cli {
namespace {

struct SlurmCliOptions {
  scale::BatchJob job;
  std::string dir, engine = "slurm", lblcheck;
  bool dry_run = false, wait = false;
};

std::string self_path() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<size_t>(n)) : "lblcheck";
}

void run(SlurmCliOptions& o, CLI::App& cmd, const std::string& kind) {
  scale::BatchJob& job = o.job;
  job.kind = kind;
  job.worker_args = cmd.remaining();
  if (job.shards < 1) throw InputError("--shards", "must be >= 1");
  job.dir = std::filesystem::absolute(o.dir);
  job.lblcheck = o.lblcheck.empty() ? self_path() : o.lblcheck;
  for (const std::string& a : job.worker_args) {
    if (a == "--shard" || a == "-o" || a == "--output" || a == "--out" || a == "--phase")
      throw InputError(a, "is set by lblcheck slurm for each shard; leave it out");
  }
  if (o.engine == "parallel") {
    set_exit_code(scale::run_parallel(job, o.dry_run));
    return;
  }
  if (o.engine != "slurm") throw InputError("--engine", "expected slurm or parallel");
  if (o.dry_run) {
    const scale::SlurmScripts s = scale::slurm_scripts(job, "TOKEN");
    result_out() << "# " << (job.dir / "slurm/shard.sbatch").string() << "\n"
                 << s.shard << "\n# " << (job.dir / "slurm/merge.sbatch").string() << "\n"
                 << s.merge;
    set_exit_code(kExitOk);
    return;
  }
  const scale::SlurmSubmission sub = scale::submit_slurm(job);
  result_out() << "submitted: job array " << sub.array_job_id << " (" << job.shards
               << " shards), merge job " << sub.merge_job_id << " (afterany:" << sub.array_job_id
               << ")\n  scripts: " << sub.shard_script.string() << ", " << sub.merge_script.string()
               << "\n  report: " << (job.dir / "report").string() << std::endl;
  if (!o.wait) {
    set_exit_code(kExitOk);
    return;
  }
  const int rc = scale::wait_for_slurm(job);
  result_out() << "slurm: the run's jobs have ended; last merge exit " << rc << " (see "
               << (job.dir / "report/merge.json").string() << ")\n";
  set_exit_code(rc);
}

void add_engine(CLI::App& parent, const std::string& kind) {
  auto o = std::make_shared<SlurmCliOptions>();
  CLI::App* cmd = parent.add_subcommand(
      kind, "a sharded " + kind + ": every option not listed here is lblcheck " + kind + "'s");
  cmd->allow_extras();
  cmd->add_option("--shards", o->job.shards, "number of shards (array tasks)")->required();
  cmd->add_option("-o,--output", o->dir,
                  "output folder on a file system all nodes share: run/ (the shards), "
                  "report/ (the merged report), slurm/ or parallel/")
      ->required();
  cmd->add_option("--engine", o->engine, "slurm (sbatch job array) or parallel (GNU parallel)")
      ->capture_default_str();
  cmd->add_option("--partition", o->job.partition, "Slurm partition (sbatch --partition)");
  cmd->add_option("--time", o->job.time_limit, "time limit per task (sbatch --time, e.g. 1:00:00)");
  cmd->add_option("--mem", o->job.mem_per_task, "memory per shard task (sbatch --mem, e.g. 2G)");
  cmd->add_option(
      "--sbatch-opt", o->job.sbatch_options,
      "extra sbatch option for both jobs, e.g. --sbatch-opt=--account=nav (repeatable)");
  cmd->add_option("--jobs", o->job.jobs, "parallel: tasks at once (0 = one per core)");
  cmd->add_option("--parallel-opt", o->job.parallel_options,
                  "parallel: extra option, e.g. --parallel-opt=--sshlogin=2/node1 (repeatable)");
  cmd->add_option(
      "--lblcheck", o->lblcheck,
      "the lblcheck the tasks run (default: this one; must be the same path on every node)");
  cmd->add_flag("--dry-run", o->dry_run,
                "print the scripts (or parallel commands), submit nothing");
  cmd->add_flag(
      "--wait", o->wait,
      "wait until every job of the run has ended (phases included); exit as the last merge");
  cmd->callback([o, cmd, kind] { run(*o, *cmd, kind); });
}

void setup_slurm(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "slurm",
      "Run a sweep or a fuzz campaign in shards on a Slurm cluster (an sbatch job array, one "
      "task per shard, and a merge job with --dependency=afterany that also submits the next "
      "refinement phase) or with GNU parallel (--engine parallel: one machine or ssh, a joblog, "
      "rerun to resume failed tasks). The output folder must be on a file system every node "
      "shares; the merge job checks it. docs/scale.md.");
  cmd->require_subcommand(1);
  add_engine(*cmd, "sweep");
  add_engine(*cmd, "fuzz");
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("slurm",
                          "a sweep or fuzz campaign in shards on Slurm, or with GNU parallel",
                          setup_slurm);

}  // namespace lblcheck::cli
