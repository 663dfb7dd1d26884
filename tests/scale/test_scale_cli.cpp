// End-to-end: a sweep split into N shards, run phase by phase and merged,
// writes the very report of the unsharded sweep (N = 1, 3, 7); merge refuses
// an incomplete set and names the missing shards as an sbatch --array list;
// --partial marks its report; a shard computed twice is accepted once when
// its bytes agree and is NONDETERMINISM when they do not (a planted
// estimator seeded by the clock).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lblcheck_test_plugins.h"
#include "reports/json_io.h"
#include "tests/scale/scale_test_files.h"
#include "tests/support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using lblcheck::test_support::file_bytes;
using lblcheck::test_support::run_cli;
using lblcheck::test_support::RunResult;

fs::path scratch(const std::string& name) {
  return lblcheck::test_support::scale_scratch("scale_cli_" + name);
}

// summary.json without its timing (the resources measured, and their
// verdict) and without what names the run rather than its results (the
// provenance's version, command line and date: the merge is another command).
nlohmann::json untimed_summary(const fs::path& dir) {
  nlohmann::json s = lblcheck::reports::read_json(dir / "summary.json");
  s.erase("resources");
  s.erase("resource_failure_found");
  for (const char* run_field : {"lblcheck_version", "command_line", "date_utc"}) {
    EXPECT_TRUE(s["provenance"].contains(run_field)) << run_field;
    s["provenance"].erase(run_field);
  }
  return s;
}

std::string merge_state(const fs::path& out) {
  return lblcheck::reports::read_json(out / "merge.json")["state"].get<std::string>();
}

// Runs every shard of every phase, merging after each, as a job array
// followed by its merge job would. Returns the last merge's exit code.
int run_sharded(const std::string& args, int n, const fs::path& run, const fs::path& out) {
  for (int phase = 0; phase < 8; ++phase) {
    for (int k = 0; k < n; ++k) {
      const RunResult s = run_cli("sweep " + args + " --shard " + std::to_string(k) + "/" +
                                      std::to_string(n) + " -o " + run.string(),
                                  true);
      EXPECT_EQ(s.exit_code, 0) << s.output;
    }
    const RunResult m = run_cli("merge -o " + out.string() + " " + run.string(), true);
    if (merge_state(out) != "next-phase") return m.exit_code;
    EXPECT_EQ(m.exit_code, 0) << m.output;
  }
  ADD_FAILURE() << "more phases than refinement levels";
  return -1;
}

// index.html without its Resources section: timing, and said per shard in a merge.
std::string untimed_page(const fs::path& dir) {
  std::string page = file_bytes(dir / "index.html");
  const size_t from = page.find("<h2>Resources</h2>"), to = page.find("<h2>Files</h2>");
  EXPECT_TRUE(from != std::string::npos && to != std::string::npos && from < to) << dir;
  if (from < to && to != std::string::npos) page.erase(from, to - from);
  return page;
}

// The file names in `dir` (sorted).
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same_report(const fs::path& single, const fs::path& merged) {
  for (const char* f : {"cells.csv", "regions.json"})
    EXPECT_TRUE(file_bytes(single / f) == file_bytes(merged / f)) << f << " differs";
  EXPECT_EQ(untimed_summary(single).dump(1), untimed_summary(merged).dump(1));
  EXPECT_TRUE(untimed_page(single) == untimed_page(merged)) << "index.html differs";
  EXPECT_TRUE(fs::exists(merged / "junit.xml"));
  EXPECT_EQ(names_in(single / "figures").size(), 4u);
  for (const char* folder : {"figures", "reproducers"}) {
    if (!fs::exists(single / folder) && !fs::exists(merged / folder)) continue;
    ASSERT_EQ(names_in(single / folder), names_in(merged / folder)) << folder;
    for (const std::string& f : names_in(single / folder))
      EXPECT_TRUE(file_bytes(single / folder / f) == file_bytes(merged / folder / f))
          << folder << "/" << f << " differs";
  }
}

// The paper's hole in the paper-like estimator: an ESTIMATOR_DEFECT region
// that refinement outlines over two levels, with timing noise.
const std::string kSweep = "--spacing-m 5 --refine-levels 2 --noise-sigma-s 2e-6 --threads 2";

TEST(ShardedSweep, MergedReportIsTheUnshardedOneForOneThreeAndSevenShards) {
  const fs::path dir = scratch("identical");
  const RunResult single = run_cli("sweep " + kSweep + " -o " + (dir / "single").string(), true);
  ASSERT_EQ(single.exit_code, 1) << single.output;  // the hole: ESTIMATOR_DEFECT
  const auto summary = lblcheck::reports::read_json(dir / "single/summary.json");
  ASSERT_EQ(summary["levels_run"], 3) << "the test needs refinement across shards";
  for (int n : {1, 3, 7}) {
    SCOPED_TRACE("N = " + std::to_string(n));
    const fs::path run = dir / ("run" + std::to_string(n));
    const fs::path out = dir / ("out" + std::to_string(n));
    EXPECT_EQ(run_sharded(kSweep, n, run, out), 1);  // the same exit as the sweep
    EXPECT_EQ(merge_state(out), "complete");
    expect_same_report(dir / "single", out);
    EXPECT_TRUE(fs::exists(out / "reproducers/R1.yaml"));
  }
}

TEST(ShardedSweep, MergeRefusesAnIncompleteSetAndNamesTheMissingShards) {
  const fs::path dir = scratch("missing");
  const fs::path run = dir / "run", out = dir / "out";
  const std::string args = "--spacing-m 10 --refine-levels 1";
  for (int k : {0, 1, 3, 4})
    ASSERT_EQ(run_cli("sweep " + args + " --shard " + std::to_string(k) + "/7 -o " + run.string())
                  .exit_code,
              0);
  const RunResult m = run_cli("merge -o " + out.string() + " " + run.string(), true);
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find("--array=2,5-6"), std::string::npos) << m.output;
  EXPECT_EQ(merge_state(out), "incomplete");
  EXPECT_FALSE(fs::exists(out / "cells.csv"));

  // --partial: the shards there are, marked so.
  const RunResult p = run_cli("merge --partial -o " + out.string() + " " + run.string(), true);
  EXPECT_EQ(p.exit_code, 1) << p.output;
  const auto s = lblcheck::reports::read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], false);
  EXPECT_EQ(s["partial"]["missing_array"], "2,5-6");
  const std::string cells = file_bytes(out / "cells.csv");
  const auto lines = std::count(cells.begin(), cells.end(), '\n');
  EXPECT_GT(lines, 1);
  EXPECT_LT(lines - 1, 100);  // 10 x 10 base cells, three shards' worth missing

  // The missing shards, run as merge asks, complete the set: the whole sweep.
  for (int k : {2, 5, 6})
    ASSERT_EQ(run_cli("sweep " + args + " --shard " + std::to_string(k) + "/7 -o " + run.string())
                  .exit_code,
              0);
  const int single = run_cli("sweep " + args + " -o " + (dir / "single").string()).exit_code;
  EXPECT_EQ(run_sharded(args, 7, run, out), single);
  expect_same_report(dir / "single", out);
}

TEST(ShardedSweep, AShardComputedTwiceIsAcceptedOnceWhenItsBytesAgree) {
  const fs::path dir = scratch("twice");
  const fs::path run = dir / "run", out = dir / "out";
  const std::string args = "--spacing-m 10 --refine-levels 0 --estimator builtin:reference";
  std::vector<std::string> outputs;
  for (int k : {0, 1, 1, 2}) {
    const RunResult r =
        run_cli("sweep " + args + " --shard " + std::to_string(k) + "/3 -o " + run.string(), true);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    outputs.push_back(r.output);
  }
  EXPECT_NE(outputs[1].find("committed"), std::string::npos) << outputs[1];
  EXPECT_NE(outputs[2].find("the same bytes: accepted once"), std::string::npos) << outputs[2];
  // A copy in a second run folder (a task rerun elsewhere) is compared at the merge.
  const fs::path again = dir / "again";
  ASSERT_EQ(run_cli("sweep " + args + " --shard 2/3 -o " + again.string()).exit_code, 0);
  const RunResult m =
      run_cli("merge -o " + out.string() + " " + run.string() + " " + again.string(), true);
  EXPECT_EQ(m.exit_code, 0) << m.output;
  const auto status = lblcheck::reports::read_json(out / "merge.json");
  EXPECT_EQ(status["identical_copies"], 1);
  EXPECT_TRUE(status["nondeterministic"].empty());
  ASSERT_EQ(run_cli("sweep " + args + " -o " + (dir / "single").string()).exit_code, 0);
  EXPECT_TRUE(file_bytes(dir / "single/cells.csv") == file_bytes(out / "cells.csv"));
}

TEST(ShardedSweep, AShardWhoseCopiesDisagreeIsNondeterminism) {
  const fs::path dir = scratch("nondeterministic");
  const std::string args = "--spacing-m 10 --refine-levels 0 --estimator " +
                           std::string(lblcheck::test_plugins::kClockSeededRestart);
  // One sweep alone finds nothing: every fix is within a micrometre.
  ASSERT_EQ(run_cli("sweep " + args + " -o " + (dir / "single").string()).exit_code, 0);
  const fs::path run = dir / "run", out = dir / "out";
  for (int k : {0, 1}) {
    const RunResult r =
        run_cli("sweep " + args + " --shard " + std::to_string(k) + "/2 -o " + run.string(), true);
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
  // Shard 1 again (a task requeued after its node failed): other bytes.
  const RunResult again = run_cli("sweep " + args + " --shard 1/2 -o " + run.string(), true);
  EXPECT_EQ(again.exit_code, 1) << again.output;
  EXPECT_NE(again.output.find("NONDETERMINISM"), std::string::npos) << again.output;
  const RunResult m = run_cli("merge -o " + out.string() + " " + run.string(), true);
  EXPECT_EQ(m.exit_code, 1) << m.output;
  EXPECT_NE(m.output.find("NONDETERMINISM: phase 0 shard 1"), std::string::npos) << m.output;
  const auto status = lblcheck::reports::read_json(out / "merge.json");
  ASSERT_EQ(status["nondeterministic"].size(), 1u);
  EXPECT_EQ(status["nondeterministic"][0]["files"].size(), 2u);

  // The well-behaved reference, the same way: nothing to report.
  const std::string ref = "--spacing-m 10 --refine-levels 0 --estimator " +
                          std::string(lblcheck::test_plugins::kReferencePlugin);
  for (int k : {0, 1, 1})
    run_cli("sweep " + ref + " --shard " + std::to_string(k) + "/2 -o " + (dir / "ref").string());
  const RunResult mr =
      run_cli("merge -o " + (dir / "refout").string() + " " + (dir / "ref").string(), true);
  EXPECT_EQ(mr.exit_code, 0) << mr.output;
}

TEST(ShardedSweep, ShardsOfAnotherSweepOrShardCountAreRefused) {
  const fs::path dir = scratch("refused");
  const fs::path run = dir / "run";
  ASSERT_EQ(run_cli("sweep --spacing-m 10 --shard 0/2 -o " + run.string()).exit_code, 0);
  const RunResult other = run_cli("sweep --spacing-m 20 --shard 1/2 -o " + run.string(), true);
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("other options"), std::string::npos) << other.output;
  const RunResult count = run_cli("sweep --spacing-m 10 --shard 1/3 -o " + run.string(), true);
  EXPECT_EQ(count.exit_code, 2) << count.output;
  const RunResult bad = run_cli("sweep --spacing-m 10 --shard 2/2 -o " + run.string(), true);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("K must be 0..1"), std::string::npos) << bad.output;
}

}  // namespace

namespace {

// The signature, case, verdict and place of each failure, and the counts per
// property: what a campaign found, without paths or timing.
nlohmann::json findings(const fs::path& dir) {
  const auto s = lblcheck::reports::read_json(dir / "summary.json");
  nlohmann::json out = {{"cases", s["cases"]}, {"properties", s["properties"]}};
  for (const auto& f : s["failures"])
    out["failures"].push_back({f["signature"], f["case"], f["status"], f["detail"], f["where"]});
  return out;
}

const std::string kCampaign =
    "fuzz --estimator builtin:paper-like --properties exact,beacon-order,outlier "
    "--max-cases 90 --seed 3";

TEST(ShardedFuzz, MergedCampaignFindsWhatTheUnshardedOneFinds) {
  const fs::path dir = scratch("fuzz");
  const RunResult single = run_cli(kCampaign + " -o " + (dir / "single").string(), true);
  ASSERT_EQ(single.exit_code, 1) << single.output;
  const nlohmann::json want = findings(dir / "single");
  ASSERT_GE(want["failures"].size(), 2u);
  for (int k = 0; k < 3; ++k)
    run_cli(kCampaign + " --shard " + std::to_string(k) + "/3 -o " + (dir / "run").string());
  const RunResult m =
      run_cli("merge -o " + (dir / "out").string() + " " + (dir / "run").string(), true);
  EXPECT_EQ(m.exit_code, 1) << m.output;
  EXPECT_EQ(findings(dir / "out").dump(1), want.dump(1));
  const nlohmann::json single_summary = lblcheck::reports::read_json(dir / "single/summary.json");
  for (const auto& f : single_summary["failures"]) {
    const std::string name = fs::path(f["reproducer"].get<std::string>()).filename().string();
    EXPECT_TRUE(file_bytes(dir / "single/reproducers" / name) ==
                file_bytes(dir / "out/reproducers" / name))
        << name;
  }
}

TEST(ShardedFuzz, TheMergeKeepsTheCorpusNewFailuresAddedOnceKnownOnesMarked) {
  const fs::path dir = scratch("fuzz_corpus");
  const std::string corpus = " --corpus " + (dir / "corpus").string();
  for (int k = 0; k < 3; ++k)
    run_cli(kCampaign + corpus + " --shard " + std::to_string(k) + "/3 -o " +
            (dir / "night1").string());
  EXPECT_FALSE(fs::exists(dir / "corpus") && !fs::is_empty(dir / "corpus"))
      << "shards must leave the corpus to the merge";
  run_cli("merge -o " + (dir / "out1").string() + " " + (dir / "night1").string());
  const auto first = lblcheck::reports::read_json(dir / "out1/merge.json");
  ASSERT_GE(first["new_signatures"].get<int>(), 2);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "corpus")) files += e.is_regular_file();
  EXPECT_EQ(files, first["signatures"].get<size_t>());

  // The next night: the same defects are known, in every shard alike.
  for (int k = 0; k < 3; ++k)
    run_cli(kCampaign + corpus + " --shard " + std::to_string(k) + "/3 -o " +
            (dir / "night2").string());
  const RunResult m =
      run_cli("merge -o " + (dir / "out2").string() + " " + (dir / "night2").string(), true);
  EXPECT_EQ(m.exit_code, 1) << m.output;
  const auto second = lblcheck::reports::read_json(dir / "out2/merge.json");
  EXPECT_EQ(second["new_signatures"], 0);
  EXPECT_EQ(second["signatures"], first["signatures"]);
  const nlohmann::json summary2 = lblcheck::reports::read_json(dir / "out2/summary.json");
  for (const auto& f : summary2["failures"]) EXPECT_EQ(f["status"], "known") << f.dump();
}

TEST(ShardedFuzz, AnIncompleteCampaignIsRefusedAndACopyIsAcceptedOnce) {
  const fs::path dir = scratch("fuzz_missing");
  const std::string run = (dir / "run").string();
  for (int k : {0, 2}) run_cli(kCampaign + " --shard " + std::to_string(k) + "/4 -o " + run);
  const RunResult again = run_cli(kCampaign + " --shard 2/4 -o " + run, true);
  EXPECT_NE(again.output.find("the same bytes: accepted once"), std::string::npos) << again.output;
  const RunResult m = run_cli("merge -o " + (dir / "out").string() + " " + run, true);
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find("--array=1,3"), std::string::npos) << m.output;
  EXPECT_EQ(lblcheck::reports::read_json(dir / "out/merge.json")["state"], "incomplete");
  const RunResult p = run_cli("merge --partial -o " + (dir / "out").string() + " " + run, true);
  EXPECT_EQ(p.exit_code, 1) << p.output;
  EXPECT_EQ(lblcheck::reports::read_json(dir / "out/summary.json")["partial"]["missing_array"],
            "1,3");
}

}  // namespace

namespace {

TEST(BatchEngines, GnuParallelRunsEveryPhaseAndResumesWhatFailed) {
  if (lblcheck::test_support::run_command("command -v parallel").exit_code != 0)
    GTEST_SKIP() << "GNU parallel is not installed (scripts/install-deps.sh --tests)";
  const fs::path dir = scratch("parallel");
  const std::string args = "--spacing-m 10 --refine-levels 1 --threads 1";
  const int single = run_cli("sweep " + args + " -o " + (dir / "single").string()).exit_code;
  const RunResult p = run_cli(
      "slurm sweep --engine parallel --jobs 2 --shards 3 -o " + (dir / "p").string() + " " + args,
      true);
  EXPECT_EQ(p.exit_code, single) << p.output;
  expect_same_report(dir / "single", dir / "p/report");
  EXPECT_TRUE(fs::exists(dir / "p/parallel/joblog-phase-0"));
  // A task that failed (here: its shard file lost, its joblog entry with
  // it): merge names it, and the same command again resumes only that task.
  fs::remove(dir / "p/run/phase-0/shard-1-of-3.cells");
  const fs::path joblog = dir / "p/parallel/joblog-phase-0";
  std::string kept;
  {
    std::ifstream in(joblog);
    for (std::string line; std::getline(in, line);)
      if (line.find("--shard 1/3") == std::string::npos) kept += line + "\n";
  }
  std::ofstream(joblog) << kept;
  const RunResult m =
      run_cli("merge -o " + (dir / "m").string() + " " + (dir / "p/run").string(), true);
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find("--array=1"), std::string::npos) << m.output;
  const RunResult again = run_cli(
      "slurm sweep --engine parallel --jobs 2 --shards 3 -o " + (dir / "p").string() + " " + args,
      true);
  EXPECT_EQ(again.exit_code, single) << again.output;
  EXPECT_NE(again.output.find("sweep shard 1/3, phase 0"), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("sweep shard 0/3, phase 0"), std::string::npos)
      << "a task that succeeded is not run again\n"
      << again.output;
  expect_same_report(dir / "single", dir / "p/report");
}

TEST(BatchEngines, SlurmDryRunPrintsAnArrayAndAMergeJobThatDependsOnIt) {
  const fs::path dir = scratch("dry");
  const RunResult r = run_cli(
      "slurm sweep --shards 5 --partition short --time 0:30:00 --mem 2G "
      "--sbatch-opt=--account=nav --dry-run -o " +
          (dir / "s").string() + " --spacing-m 10 --estimator builtin:reference",
      true);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* want :
       {"#SBATCH --array=0-4", "#SBATCH --partition=short", "#SBATCH --time=0:30:00",
        "#SBATCH --mem=2G", "#SBATCH --account=nav", "--shard \"$SLURM_ARRAY_TASK_ID/5\"",
        "--spacing-m 10", "--estimator builtin:reference", "merge -o",
        "--dependency=afterany:", "a file system all nodes share"})
    EXPECT_NE(r.output.find(want), std::string::npos) << want << "\n" << r.output;
  EXPECT_FALSE(fs::exists(dir / "s/slurm/shard.sbatch")) << "a dry run submits and writes nothing";
  const RunResult bad =
      run_cli("slurm sweep --shards 2 -o " + (dir / "b").string() + " --shard 0/2", true);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

}  // namespace
