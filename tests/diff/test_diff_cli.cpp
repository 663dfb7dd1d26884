// `lblcheck diff` as CI runs it: two versions of one estimator swept (or
// fuzzed) with the same options. A planted regression (the paper-like
// estimator's centre hole appearing, or widening) is new and exits 1; a
// fix, a narrower hole and an unchanged estimator exit 0.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "reports/json_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using lblcheck::test_support::run_cli;
using lblcheck::test_support::RunResult;

const fs::path& scratch() {
  static const fs::path dir = lblcheck::test_support::fresh_scratch_dir("diff_cli");
  return dir;
}

// One sweep per estimator spec, run once for the whole file.
fs::path sweep_of(const std::string& name, const std::string& estimator_args) {
  const fs::path out = scratch() / name;
  if (!fs::exists(out / "summary.json")) {
    const RunResult r = run_cli(
        "sweep " + estimator_args + " --spacing-m 5 --refine-levels 2 -o " + out.string(), true);
    EXPECT_LE(r.exit_code, 1) << r.output;
  }
  return out;
}

fs::path reference() {
  return sweep_of("reference", "--estimator builtin:reference");
}
fs::path hole_5m() {
  return sweep_of("hole5", "--estimator builtin:paper-like");
}
fs::path hole_8m() {
  return sweep_of("hole8", "--estimator builtin:paper-like --estimator-opt stall_threshold_m=8");
}

RunResult diff(const fs::path& before, const fs::path& after, const std::string& name) {
  return run_cli(
      "diff " + before.string() + " " + after.string() + " -o " + (scratch() / name).string(),
      true);
}

nlohmann::json counts(const std::string& name) {
  return lblcheck::reports::read_json(scratch() / name / "diff.json")["counts"];
}

TEST(DiffCli, AHoleThatAppearsIsNewAndFailsTheRun) {
  const RunResult r = diff(reference(), hole_5m(), "appears");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(counts("appears")["new"], 1) << r.output;
  const auto j = lblcheck::reports::read_json(scratch() / "appears/diff.json");
  EXPECT_EQ(j["regions"][0]["attribution"], "ESTIMATOR_DEFECT");
  EXPECT_NEAR(j["regions"][0]["centroid_m"][0].get<double>(), 50.0, 1.0);
  const std::string junit = [&] {
    std::ifstream in(scratch() / "appears/junit.xml");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  EXPECT_NE(junit.find("<failure"), std::string::npos) << junit;
  EXPECT_TRUE(fs::exists(scratch() / "appears/index.html"));
}

TEST(DiffCli, AFixedHoleIsNoFailure) {
  const RunResult r = diff(hole_5m(), reference(), "fixed");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(counts("fixed")["fixed"], 1);
  EXPECT_EQ(counts("fixed")["new"], 0);
}

TEST(DiffCli, AWiderHoleHasGrownAndANarrowerOneShrunk) {
  const RunResult wider = diff(hole_5m(), hole_8m(), "wider");
  EXPECT_EQ(wider.exit_code, 1) << wider.output;
  EXPECT_EQ(counts("wider")["grown"], 1) << wider.output;
  const auto j = lblcheck::reports::read_json(scratch() / "wider/diff.json");
  const double iou = j["regions"][0]["iou"].get<double>();
  // A disc of ~5 m radius inside one of ~8 m: IoU about (5/8)^2, on cells.
  EXPECT_GT(iou, 0.25);
  EXPECT_LT(iou, 0.6);
  const RunResult narrower = diff(hole_8m(), hole_5m(), "narrower");
  EXPECT_EQ(narrower.exit_code, 0) << narrower.output;
  EXPECT_EQ(counts("narrower")["shrunk"], 1) << narrower.output;
}

TEST(DiffCli, TheSameEstimatorTwiceChangesNothing) {
  const RunResult r = diff(hole_5m(), hole_5m(), "same");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(counts("same")["same"], 1);
}

TEST(DiffCli, FuzzRunsAreComparedBySignature) {
  const fs::path a = scratch() / "fuzz_reference", b = scratch() / "fuzz_paper";
  ASSERT_LE(run_cli("fuzz --estimator builtin:reference --max-cases 150 --seed 4 -o " + a.string())
                .exit_code,
            1);
  ASSERT_EQ(run_cli("fuzz --estimator builtin:paper-like --max-cases 150 --seed 4 -o " + b.string())
                .exit_code,
            1);
  const RunResult worse = diff(a, b, "fuzz_worse");
  EXPECT_EQ(worse.exit_code, 1) << worse.output;
  EXPECT_GE(counts("fuzz_worse")["new"].get<int>(), 1);
  const RunResult better = diff(b, a, "fuzz_better");
  EXPECT_EQ(better.exit_code, 0) << better.output;
  EXPECT_GE(counts("fuzz_better")["gone"].get<int>(), 1);
}

TEST(DiffCli, BadInputExitsTwoNamingWhatIsWrong) {
  const RunResult kinds = diff(reference(), scratch() / "fuzz_reference", "kinds");
  if (fs::exists(scratch() / "fuzz_reference")) {
    EXPECT_EQ(kinds.exit_code, 2) << kinds.output;
    EXPECT_NE(kinds.output.find("compare two of one kind"), std::string::npos) << kinds.output;
  }
  const RunResult none = diff(reference(), scratch(), "none");
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("summary.json"), std::string::npos) << none.output;
  // A refined sweep's table without the leaf columns cannot be compared.
  const fs::path old = scratch() / "old_table";
  fs::create_directories(old);
  fs::copy_file(reference() / "summary.json", old / "summary.json",
                fs::copy_options::overwrite_existing);
  std::ofstream(old / "cells.csv") << "x_m,y_m,verdict,attribution\n2.5,2.5,PASS,\n";
  const RunResult stale = diff(old, reference(), "stale");
  EXPECT_EQ(stale.exit_code, 2) << stale.output;
  EXPECT_NE(stale.output.find("run the sweep again"), std::string::npos) << stale.output;
  std::ofstream(old / "cells.csv")
      << "x_m,y_m,verdict,attribution,level,ix,iy\n2.5,2.5,MAYBE,,0,0,0\n";
  const RunResult garbled = diff(old, reference(), "garbled");
  EXPECT_EQ(garbled.exit_code, 2) << garbled.output;
  EXPECT_NE(garbled.output.find("cells.csv:2"), std::string::npos) << garbled.output;
}

}  // namespace
