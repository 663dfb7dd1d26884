// `lblcheck merge -o OUT DIR...`: the shards of a sharded sweep or fuzz
// campaign into the report a single run writes (scale/sweep_merge.h,
// scale/fuzz_merge.h). Refuses an incomplete set (exit 2, the missing shards
// as an sbatch --array list) unless --partial.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/log_output.h"
#include "core/exit_codes.h"
#include "scale/fuzz_shard.h"
#include "scale/shard_spec.h"
#include "scale/sweep_merge.h"
#include "sweep/report.h"

namespace lblcheck::cli {
namespace {

struct MergeCliOptions {
  std::vector<std::string> inputs;
  std::string out;
  bool partial = false;
};

void print_issues(const std::vector<scale::ShardIssue>& issues, const char* what) {
  for (const scale::ShardIssue& i : issues) {
    LogLine line;
    line << what << ": phase " << i.phase << " shard " << i.shard << ": " << i.what;
    for (const auto& f : i.files) line << "\n    " << f.string();
  }
}

void run_sweep_merge(const MergeCliOptions& o, const std::vector<std::filesystem::path>& inputs) {
  const scale::SweepMerge m = scale::merge_sweep(inputs, o.partial);
  scale::write_merge_outputs(o.out, m);
  print_issues(m.damaged, "not a committed shard (ignored)");
  print_issues(m.nondeterministic, "NONDETERMINISM");
  if (m.identical_copies > 0)
    result_out() << "merge: " << m.identical_copies
                 << " shard(s) computed more than once with the same bytes: each accepted once\n";
  const std::string dir = m.run_dirs.front().string();
  switch (m.state) {
    case scale::SweepMerge::State::kIncomplete:
      log_warning() << "lblcheck merge: phase " << m.phase << " is incomplete: " << m.missing.size()
                    << " of " << m.manifest.shards
                    << " shards have no committed file (--array=" << scale::array_list(m.missing)
                    << "). Run them again (sbatch --array=" << scale::array_list(m.missing)
                    << " SCRIPT, or lblcheck sweep ... --shard K/" << m.manifest.shards
                    << " --phase " << m.phase << " -o " << dir
                    << "), then merge again; or merge what is there with --partial\n";
      set_exit_code(kExitBadInput);
      return;
    case scale::SweepMerge::State::kNextPhase:
      result_out() << "merge: phase " << m.phase << " merged; phase " << m.phase + 1 << " planned ("
                   << m.next_tasks << " cells to refine): run the " << m.manifest.shards
                   << " shards again (the same commands compute the latest planned phase), then "
                      "merge again\n";
      set_exit_code(m.nondeterministic.empty() ? kExitOk : kExitFailures);
      return;
    case scale::SweepMerge::State::kPartial:
    case scale::SweepMerge::State::kComplete:
      break;
  }
  const sweep::SweepReportInputs in{m.manifest.scenario, m.manifest.options, m.manifest.estimator,
                                    m.result, m.regions};
  result_out() << "merge: " << m.result.cells.size() << " cells from " << m.manifest.shards
               << " shards, " << m.result.levels_run << " phases, " << m.regions.size()
               << " regions, " << m.result.elapsed_s << " s\n";
  if (m.state == scale::SweepMerge::State::kPartial)
    result_out() << "  PARTIAL: phase " << m.phase
                 << " lacks shards --array=" << scale::array_list(m.missing)
                 << " (summary.json `partial`)\n";
  result_out() << "report: " << (std::filesystem::path(o.out) / "index.html").string() << "\n";
  const bool failed = sweep::sweep_failed(in) || !m.nondeterministic.empty() ||
                      m.state == scale::SweepMerge::State::kPartial;
  set_exit_code(failed ? kExitFailures : kExitOk);
}

void run_fuzz_merge(const MergeCliOptions& o, const std::vector<std::filesystem::path>& inputs) {
  const scale::FuzzMerge m = scale::merge_fuzz(inputs, o.partial, o.out);
  print_issues(m.nondeterministic, "NONDETERMINISM");
  print_issues(m.damaged, "not a committed shard (ignored)");
  if (m.state == scale::SweepMerge::State::kIncomplete) {
    log_warning() << "lblcheck merge: the fuzz campaign is incomplete: " << m.missing.size()
                  << " of " << m.shards
                  << " shards have no committed folder (--array=" << scale::array_list(m.missing)
                  << "). Run them again (sbatch --array=" << scale::array_list(m.missing)
                  << " SCRIPT, or lblcheck fuzz ... --shard K/" << m.shards
                  << "), then merge again; or merge what is there with --partial\n";
    set_exit_code(kExitBadInput);
    return;
  }
  result_out() << "merge: fuzz campaign of " << m.shards << " shards, " << m.report.cases
               << " cases, " << m.report.failures.size() << " failure signatures ("
               << m.new_signatures << " new), " << m.report.resource_failures.size()
               << " resource failures\n";
  for (const auto& f : m.report.failures)
    result_out() << "  " << (f.known ? "KNOWN " : "NEW ") << f.signature << ": " << f.command
                 << "\n";
  if (m.state == scale::SweepMerge::State::kPartial)
    result_out() << "  PARTIAL: shards --array=" << scale::array_list(m.missing) << " missing\n";
  result_out() << "report: " << (std::filesystem::path(o.out) / "index.html").string() << "\n";
  const bool failed = m.report.failed() || !m.nondeterministic.empty() ||
                      m.state == scale::SweepMerge::State::kPartial;
  set_exit_code(failed ? kExitFailures : kExitOk);
}

void run(const MergeCliOptions& o) {
  std::vector<std::filesystem::path> inputs(o.inputs.begin(), o.inputs.end());
  if (scale::holds_fuzz_shards(inputs))
    run_fuzz_merge(o, inputs);
  else
    run_sweep_merge(o, inputs);
}

void setup_merge(CLI::App& app) {
  auto o = std::make_shared<MergeCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Merge the shards of a sharded sweep (lblcheck sweep --shard K/N -o DIR) into the report "
      "folder the unsharded sweep writes (cells.csv, regions.json, summary.json identical), or "
      "plan its next refinement phase; or the shards of a fuzz campaign (lblcheck fuzz --shard "
      "K/N -o DIR) into one report, one failure per signature, new vs known, new reproducers "
      "added to the campaign's corpus. Every shard file is checked (checksum); a shard "
      "computed twice is accepted once when the bytes agree and reported as NONDETERMINISM "
      "(exit 1) when not. An incomplete set is refused (exit 2) with the missing shards as an "
      "sbatch --array list. OUT/merge.json says what was merged. docs/scale.md.");
  cmd->add_option("dirs", o->inputs,
                  "run folders (the shards' -o DIR), or folders whose subfolders are run folders")
      ->required();
  cmd->add_option("-o,--output", o->out, "report folder")->required();
  cmd->add_flag("--partial", o->partial,
                "merge the shards there are when some are missing (the report is marked partial "
                "and exits 1)");
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("merge", "merge the shards of a sweep or a fuzz campaign into one report",
                          setup_merge);

}  // namespace lblcheck::cli
