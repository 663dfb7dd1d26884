#include "scale/batch_engine.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <thread>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "reports/json_io.h"

namespace lblcheck::scale {

namespace fs = std::filesystem;

namespace {

struct Output {
  int status = -1;
  std::string text;
};

Output run_shell(const std::string& command) {
  Output out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.text.append(buf.data(), n);
  const int st = pclose(pipe);
  out.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

std::string job_name(const BatchJob& job, const std::string& token) {
  return "lblcheck-" + job.kind + "-" + token;
}

std::string worker_command(const BatchJob& job, const std::string& shard_expr,
                           const std::string& extra) {
  std::string cmd = shell_quote(job.lblcheck.string()) + " " + job.kind;
  for (const std::string& a : job.worker_args) cmd += " " + shell_quote(a);
  return cmd + " --shard " + shard_expr + extra + " -o " + shell_quote((job.dir / "run").string());
}

std::string merge_command(const BatchJob& job) {
  return shell_quote(job.lblcheck.string()) + " merge -o " +
         shell_quote((job.dir / "report").string()) + " " + shell_quote((job.dir / "run").string());
}

std::string read_token(const BatchJob& job) {
  std::ifstream in(job.dir / "slurm" / "token");
  std::string t;
  std::getline(in, t);
  return t;
}

}  // namespace

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_of(" \t\n'\"$\\;&|<>()*?`#~{}[]!") == std::string::npos) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

SlurmScripts slurm_scripts(const BatchJob& job, const std::string& token) {
  const fs::path slurm = job.dir / "slurm";
  const std::string name = job_name(job, token);
  std::string common = "#SBATCH --job-name=" + name + "\n";
  if (!job.partition.empty()) common += "#SBATCH --partition=" + job.partition + "\n";
  if (!job.time_limit.empty()) common += "#SBATCH --time=" + job.time_limit + "\n";
  for (const std::string& o : job.sbatch_options) common += "#SBATCH " + o + "\n";
  SlurmScripts s;
  s.shard = "#!/bin/sh\n# lblcheck " + job.kind + ": one shard per array task (docs/scale.md).\n" +
            "#SBATCH --array=0-" + std::to_string(job.shards - 1) + "\n" +
            "#SBATCH --output=" + (slurm / "shard-%A_%a.log").string() + "\n" +
            (job.mem_per_task.empty() ? "" : "#SBATCH --mem=" + job.mem_per_task + "\n") + common +
            "exec " +
            worker_command(job, "\"$SLURM_ARRAY_TASK_ID/" + std::to_string(job.shards) + "\"", "") +
            "\n";
  const std::string q_slurm = shell_quote(slurm.string());
  const std::string q_status = shell_quote((job.dir / "report" / "merge.json").string());
  s.merge =
      "#!/bin/sh\n# lblcheck " + job.kind +
      ": merges the shards once the array has ended, whatever its tasks' fate.\n" +
      "#SBATCH --output=" + (slurm / "merge-%j.log").string() + "\n" + common +
      "# The shards wrote into the output folder on their nodes; this node must see the same\n"
      "# folder (a file system every node shares), or the merge would find nothing.\n"
      "if [ \"$(cat " +
      shell_quote((slurm / "token").string()) + " 2>/dev/null)\" != " + token +
      " ]; then\n"
      "  echo \"lblcheck merge job: $(hostname) does not see the output folder " +
      job.dir.string() +
      " the submit host wrote: put it on a file system all nodes share (docs/scale.md)\" >&2\n"
      "  echo 2 > " +
      shell_quote((slurm / "merge.rc").string()) +
      " 2>/dev/null\n"
      "  exit 2\n"
      "fi\n" +
      merge_command(job) + "\nrc=$?\necho $rc > " + shell_quote((slurm / "merge.rc").string()) +
      "\n"
      "if [ $rc -eq 0 ] && grep -q '\"state\": \"next-phase\"' " +
      q_status +
      "; then\n"
      "  # The next refinement phase: the same array again, then this merge again.\n"
      "  jid=$(sbatch --parsable " +
      q_slurm +
      "/shard.sbatch) || exit 3\n"
      "  sbatch --parsable --dependency=afterany:${jid%%;*} " +
      q_slurm +
      "/merge.sbatch || exit 3\n"
      "  exit 0\n"
      "fi\n"
      "if [ $rc -eq 2 ] && grep -q '\"state\": \"incomplete\"' " +
      q_status +
      "; then\n"
      "  missing=$(sed -n 's/.*\"missing_array\": \"\\(.*\\)\".*/\\1/p' " +
      q_status +
      ")\n"
      "  echo \"resubmit the missing shards, then this merge:\" >&2\n"
      "  echo \"  jid=\\$(sbatch --parsable --array=$missing " +
      q_slurm + "/shard.sbatch) && sbatch --dependency=afterany:\\$jid " + q_slurm +
      "/merge.sbatch\" >&2\n"
      "fi\n"
      "exit $rc\n";
  return s;
}

SlurmSubmission submit_slurm(const BatchJob& job) {
  const fs::path slurm = job.dir / "slurm";
  ensure_directory(slurm);
  ensure_directory(job.dir / "run");
  std::string token = read_token(job);
  if (token.empty()) {
    std::random_device rd;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%08x%08x", rd(), rd());
    token = hex;
    write_file_atomic(slurm / "token", token + "\n");
  }
  const SlurmScripts s = slurm_scripts(job, token);
  SlurmSubmission out;
  out.shard_script = slurm / "shard.sbatch";
  out.merge_script = slurm / "merge.sbatch";
  write_file_atomic(out.shard_script, s.shard);
  write_file_atomic(out.merge_script, s.merge);
  std::error_code ec;
  fs::remove(slurm / "merge.rc", ec);
  const Output a = run_shell("sbatch --parsable " + shell_quote(out.shard_script.string()));
  if (a.status != 0) throw SetupError("sbatch could not submit the job array: " + a.text);
  out.array_job_id = a.text.substr(0, a.text.find_first_of(";\n"));
  const Output m = run_shell("sbatch --parsable --dependency=afterany:" + out.array_job_id + " " +
                             shell_quote(out.merge_script.string()));
  if (m.status != 0) throw SetupError("sbatch could not submit the merge job: " + m.text);
  out.merge_job_id = m.text.substr(0, m.text.find_first_of(";\n"));
  return out;
}

int wait_for_slurm(const BatchJob& job, double poll_s) {
  const std::string name = job_name(job, read_token(job));
  for (;;) {
    const Output q = run_shell("squeue -h -n " + shell_quote(name) + " -o %i");
    if (q.status == 0 && q.text.find_first_not_of(" \n") == std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
  }
  std::ifstream in(job.dir / "slurm" / "merge.rc");
  int rc = 3;
  if (!(in >> rc)) rc = 3;
  return rc;
}

std::string parallel_command(const BatchJob& job, int phase) {
  std::string cmd =
      "parallel --joblog " +
      shell_quote((job.dir / "parallel" / ("joblog-phase-" + std::to_string(phase))).string()) +
      " --resume-failed";
  if (job.jobs > 0) cmd += " -j " + std::to_string(job.jobs);
  for (const std::string& o : job.parallel_options) cmd += " " + shell_quote(o);
  const std::string phase_opt = job.kind == "sweep" ? " --phase " + std::to_string(phase) : "";
  cmd += " " + worker_command(job, "{}/" + std::to_string(job.shards), phase_opt) + " :::";
  for (int k = 0; k < job.shards; ++k) cmd += " " + std::to_string(k);
  return cmd;
}

int run_parallel(const BatchJob& job, bool dry_run) {
  if (dry_run) {
    std::printf("%s\n%s\n", parallel_command(job, 0).c_str(), merge_command(job).c_str());
    if (job.kind == "sweep")
      std::printf(
          "# then, while merge plans another phase P: the same with --phase P, and merge\n");
    return 0;
  }
  ensure_directory(job.dir / "parallel");
  ensure_directory(job.dir / "run");
  for (int phase = 0; phase < 16; ++phase) {
    // A failed task is in the joblog; merge names it, and the next run resumes it.
    const Output p = run_shell(parallel_command(job, phase));
    std::fputs(p.text.c_str(), stdout);
    const Output m = run_shell(merge_command(job));
    std::fputs(m.text.c_str(), stdout);
    if (m.status == 0 && job.kind == "sweep") {
      const nlohmann::json status = reports::read_json(job.dir / "report" / "merge.json");
      if (status["state"] == "next-phase") continue;
    }
    return m.status;
  }
  return 3;
}

}  // namespace lblcheck::scale
