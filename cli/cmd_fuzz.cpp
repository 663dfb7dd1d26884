// `lblcheck fuzz`: property-based conformance fuzzing of an estimator:
// seeded cases within a time budget, failures shrunk towards the paper's
// geometry, written as replayable scenario files, deduplicated by signature
// and kept in a corpus replayed first next time. Every run writes its report
// (index.html, summary.json, junit.xml) into -o DIR; --nightly replays and
// keeps a corpus and meters at least kNightlyMeteredFixes fixes.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/estimator_options.h"
#include "cli/log_output.h"
#include "cli/resource_options.h"
#include "cli/run_control_options.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "core/option_problem.h"
#include "fuzz/fuzz_runner.h"
#include "scale/fuzz_shard.h"

namespace lblcheck::cli {
namespace {

// A leak of 1 KiB per fix is 100 MiB over the nightly run: far above
// malloc's arena noise, so the verdict is sure either way.
constexpr int64_t kNightlyMeteredFixes = 100000;

struct FuzzCliOptions {
  fuzz::FuzzOptions run;
  std::string properties = "all";
  EstimatorFlags estimator;
  RunControl control;
  std::string out_dir, corpus_dir, replay_file;
  std::string shard;  // K/N: one shard of a campaign
  bool nightly = false;
};

std::vector<fuzz::Property> parse_properties(const std::string& list) {
  if (list == "all") return fuzz::all_properties();
  std::vector<fuzz::Property> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto p = fuzz::parse_property(item);
    if (!p) throw InputError("--properties", "unknown property '" + item + "'");
    out.push_back(*p);
  }
  if (out.empty()) throw InputError("--properties", "names no property");
  return out;
}

int replay_one(const FuzzCliOptions& c, const EstimatorUnderTest& estimator) {
  auto client = estimator.open();
  const fuzz::ReplayOutcome r = fuzz::replay_reproducer(c.replay_file, *client, c.run.tolerances);
  if (r.result.status == fuzz::CaseStatus::kFail) {
    result_out() << "replay: property " << fuzz::to_string(r.property) << " still FAILS ("
                 << r.signature << "): " << r.result.detail << "\n";
    return kExitFailures;
  }
  result_out() << "replay: property " << fuzz::to_string(r.property) << " now holds\n";
  return kExitOk;
}

void run(FuzzCliOptions c) {
  // The run seed is also the estimator's create() seed.
  const EstimatorUnderTest estimator = resolve_estimator(c.estimator, {}, c.run.seed);
  c.run.estimator_spec = estimator.spec;
  c.run.estimator_options = estimator.options.options;
  c.run.fix_timeout_s = estimator.options.fix_timeout_s;
  c.run.in_process = estimator.options.in_process;
  if (!c.replay_file.empty()) {
    set_exit_code(replay_one(c, estimator));
    return;
  }
  c.run.properties = parse_properties(c.properties);
  if (c.out_dir.empty()) throw InputError("-o", "an output folder is required");
  c.run.out_dir = c.out_dir;
  std::optional<scale::ShardId> shard;
  if (!c.shard.empty()) {
    shard = scale::parse_shard(c.shard, "--shard");
    c.run.shard_index = shard->index;
    c.run.shard_count = shard->count;
    c.run.write_corpus = false;  // the merge adds the campaign's new failures once
    ensure_directory(c.out_dir);
    c.run.out_dir = scale::fuzz_shard_staging(c.out_dir, *shard);
  }
  c.run.corpus_dir = c.corpus_dir;
  if (c.nightly && c.corpus_dir.empty())
    throw InputError("--nightly", "needs --corpus DIR (the failures to replay and keep)");
  if (c.nightly) c.run.min_metered_fixes = kNightlyMeteredFixes;
  require_no_problem(c.run.validate());
  const InterruptibleRun interruptible(c.control);  // Ctrl-C ends the run early, with its report
  c.run.stop = c.control.stop;
  // Each failure as one line; its reproduce commands with --verbose (and in
  // the report).
  c.control.on_progress = [](const std::string& line) { log_progress(line); };
  const fuzz::FuzzReport report =
      fuzz::run_fuzz(c.run, [&](const std::string& line) { c.control.progress(line); });
  if (report.interrupted) {
    log_warning()
        << "lblcheck fuzz: interrupted after " << report.cases
        << " cases; the report below covers them, and every reproducer found is written\n";
  }
  fuzz::write_fuzz_report(c.run, report, c.run.out_dir);
  if (shard) {
    if (report.interrupted) {
      std::filesystem::remove_all(c.run.out_dir);
      log_warning() << "lblcheck fuzz: shard " << shard->name() << " not committed: run it again\n";
      set_exit_code(kExitFailures);
      return;
    }
    const scale::CommitResult commit =
        scale::commit_fuzz_shard(c.run, report, *shard, c.run.out_dir, c.out_dir);
    result_out() << "fuzz shard " << shard->name() << ": "
                 << (commit.outcome == scale::CommitOutcome::kCommitted ? "committed "
                     : commit.outcome == scale::CommitOutcome::kIdentical
                         ? "already committed with "
                           "the same bytes: "
                           "accepted once, "
                         : "NONDETERMINISM: a "
                           "committed copy holds "
                           "other results; kept ")
                 << commit.path.string() << "\n  then: lblcheck merge -o OUT " << c.out_dir << "\n";
    if (commit.outcome == scale::CommitOutcome::kDiffers) {
      set_exit_code(kExitFailures);
      return;
    }
  }
  int news = 0;
  for (const auto& f : report.failures) news += f.known ? 0 : 1;
  result_out() << "fuzz: " << report.cases << " cases in " << report.elapsed_s << " s, seed "
               << c.run.seed << ", " << report.failures.size() << " failure signatures (" << news
               << " new), " << report.resource_failures.size() << " resource failures, corpus "
               << report.corpus_replayed << " replayed / " << report.corpus_still_failing
               << " still failing; " << (report.failed() ? "FAILED" : "all properties hold")
               << "\n";
  result_out() << "  resources: " << describe_resources(report.resources) << "\n";
  for (const auto& [p, st] : report.stats)
    result_out() << "  " << static_cast<int>(p) << " " << fuzz::to_string(p) << ": " << st.cases
                 << " cases, " << st.passed << " passed, " << st.discarded << " discarded, "
                 << st.failed << " failed\n";
  set_exit_code(report.failed() || report.interrupted ? kExitFailures : kExitOk);
}

void setup_fuzz(CLI::App& app) {
  auto o = std::make_shared<FuzzCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fuzz",
      "Property-based conformance fuzzing: seeded random cases (layouts, positions, depths, sound "
      "speed, turnaround, noise, dropouts, outliers, bad input, priors, ping times, tracks) "
      "checked against " +
          std::to_string(fuzz::kPropertyCount) +
          " properties; each failure shrunk towards the paper's geometry, written as a "
          "replayable scenario file (DIR/reproducers/, and the corpus), deduplicated by "
          "signature (property/finding[/shape]: what is wrong, not where). The "
          "estimator's flags (OUTLIER, AMBIGUOUS) and declared capabilities are judged, its "
          "reason text never. Latency and resident memory of every fix are measured: "
          "DEADLINE_MISS (--fix-deadline-ms) and LEAK fail the run too. Writes index.html, "
          "summary.json and junit.xml into -o DIR. Exit 1 when a property or a resource check "
          "fails. docs/fuzz.md says what each property sends and judges.");
  std::string properties_help = "Properties:\n";
  for (const fuzz::Property p : fuzz::all_properties()) {
    properties_help += "  " + std::to_string(static_cast<int>(p)) + " " + fuzz::to_string(p) +
                       ": " + fuzz::describe(p) + "\n";
  }
  cmd->footer(properties_help);
  add_estimator_options(*cmd, o->estimator, EstimatorDefault::kRequired);
  cmd->add_option("--properties", o->properties,
                  "comma-separated names or numbers (1.." + std::to_string(fuzz::kPropertyCount) +
                      "), or 'all'")
      ->capture_default_str();
  cmd->add_option("--time-budget-s", o->run.time_budget_s,
                  "wall-clock budget for new cases, seconds (the corpus replay comes first)")
      ->capture_default_str();
  cmd->add_option("--max-cases", o->run.max_cases, "stop after this many cases (0 = budget only)")
      ->capture_default_str();
  cmd->add_option("--seed", o->run.seed, "run seed: the same seed gives the same cases")
      ->capture_default_str();
  cmd->add_option("--shrink-budget-s", o->run.shrink_budget_s,
                  "wall-clock budget for shrinking each failure, seconds")
      ->capture_default_str();
  cmd->add_option("--corpus", o->corpus_dir,
                  "corpus folder: its reproducers are replayed first, new failures added");
  cmd->add_flag("--nightly", o->nightly,
                "replay the corpus (failures marked new or known in the report), run every "
                "property, and go on past the time budget until 100000 fixes were metered (the "
                "leak check's long run); needs --corpus");
  add_resource_options(*cmd, o->run.resources, "the run");
  cmd->add_flag("--stop-at-first", o->run.stop_at_first, "stop after the first failure signature");
  cmd->add_option("--replay", o->replay_file,
                  "re-check one reproducer file's property (exit 1 while it still fails)");
  cmd->add_option("--shard", o->shard,
                  "K/N: run shard K (0..N-1) of the campaign, the cases i with i mod N = K, and "
                  "commit it into -o DIR (a folder all shards share); `lblcheck merge` writes "
                  "the campaign's report (docs/scale.md)");
  cmd->add_option("-o,--output,--out", o->out_dir,
                  "output folder: reproducers/, index.html, summary.json, junit.xml");
  cmd->callback([o] { run(*o); });
}

LBLCHECK_REGISTER_COMMAND("fuzz",
                          "property-based fuzzing of an estimator; failures shrunk to reproducers",
                          setup_fuzz);

}  // namespace
}  // namespace lblcheck::cli
