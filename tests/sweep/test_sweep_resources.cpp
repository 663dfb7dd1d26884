// `lblcheck sweep` and the estimator's own failures outside the cells: a
// create() that crashes for a valid 5-beacon layout is a whole-area CRASH
// region (exit 1, with a report), not bad input; an option the estimator
// refuses still is bad input (exit 2); latency is measured and a fix over
// --fix-deadline-ms fails the sweep without changing cells.csv.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "lblcheck_test_plugins.h"
#include "reports/json_io.h"
#include "scenarios/scenario.h"
#include "sweep/regions.h"
#include "sweep/sweep_runner.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"
#include "tests/sweep/fake_estimators.h"

namespace {

namespace fs = std::filesystem;
using lblcheck::test_support::RunResult;

const std::string kFiveBeacons = "tests/sweep/data/five_beacons.yaml";

fs::path temp_dir(const std::string& name) {
  return lblcheck::test_support::fresh_scratch_dir("sweep_resources_" + name);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunResult lblcheck(const std::string& args) {
  return lblcheck::test_support::run_cli(args, true);
}

std::string sweep_of(const std::string& spec, const std::string& scenario, const fs::path& out) {
  return "sweep --estimator " + spec + " --scenario " + scenario +
         " --spacing-m 20 --refine-levels 1 --threads 2 -o " + out.string();
}

TEST(SweepCreateFailure, CrashInCreateIsAWholeAreaCrashRegion) {
  const fs::path d = temp_dir("crash");
  const RunResult r =
      lblcheck(sweep_of(lblcheck::test_plugins::kCrashInCreate5plus, kFiveBeacons, d));
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("create() crashed"), std::string::npos) << r.output;
  const auto summary = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_EQ(summary["estimator_create_failure"]["verdict"], "CRASH");
#ifndef LBLCHECK_SANITIZED_BUILD  // there the segfault is AddressSanitizer's report and exit
  EXPECT_NE(summary["estimator_create_failure"]["reason"].get<std::string>().find("SIGSEGV"),
            std::string::npos)
      << summary.dump(2);
#endif
  EXPECT_EQ(summary["verdicts"]["CRASH"], summary["cells"]);
  EXPECT_EQ(summary["regions"]["ESTIMATOR_DEFECT"], 1);
  EXPECT_TRUE(summary["estimator_defect_found"].get<bool>());
  const auto regions = lblcheck::reports::read_json(d / "regions.json");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0]["verdicts"]["CRASH"], summary["cells"]);
  const std::string junit = slurp(d / "junit.xml");
  EXPECT_NE(junit.find("estimator_created"), std::string::npos);
  EXPECT_NE(slurp(d / "index.html").find("could not be created"), std::string::npos);
  // Its reproducer still fails in replay (create() crashes again), not bad input.
  const RunResult replay = lblcheck("replay " + (d / "reproducers/R1.yaml").string());
  EXPECT_EQ(replay.exit_code, 1) << replay.output;
  EXPECT_NE(replay.output.find("CRASH"), std::string::npos) << replay.output;

  // The same plugin on the paper's 4 beacons is the reference: no finding.
  const fs::path four = temp_dir("crash4");
  const RunResult ok =
      lblcheck(sweep_of(lblcheck::test_plugins::kCrashInCreate5plus, "paper", four));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST(SweepCreateFailure, ARefusedOptionIsBadInputButACrashIsNot) {
  const std::string opt = " --estimator-opt no_such_option=1";
  // create() refuses the option on a layout it accepts without it: exit 2.
  for (const std::string& spec :
       {std::string("builtin:reference"), std::string(lblcheck::test_plugins::kReferencePlugin)}) {
    const RunResult r = lblcheck(sweep_of(spec, kFiveBeacons, temp_dir("opt")) + opt);
    EXPECT_EQ(r.exit_code, 2) << spec << "\n" << r.output;
    EXPECT_NE(r.output.find("no_such_option"), std::string::npos) << r.output;
  }
  // create() crashes before it reads the options: the estimator's defect.
  const fs::path d = temp_dir("opt-crash");
  const RunResult r =
      lblcheck(sweep_of(lblcheck::test_plugins::kCrashInCreate5plus, kFiveBeacons, d) + opt);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(lblcheck::reports::read_json(d / "summary.json")["estimator_create_failure"]["verdict"],
            "CRASH");
}

// An estimator whose create() refuses every layout (a capability it lacks).
class RefusingEstimator final : public lblcheck::EstimatorClient {
 public:
  void configure(const lblcheck::LblConfig&) override {
    throw lblcheck::EstimatorSetupFailure(lblcheck::EstimatorSetupFailure::Kind::kRefused,
                                          "test:refusing: the estimator refused the configuration: "
                                          "only 3 beacons supported");
  }
  void reset() override {}
  lblcheck::FixOutcome fix(const lblcheck::Ping&) override { return {}; }
  std::string describe() const override { return "test:refusing"; }
};

TEST(SweepCreateFailure, ARefusedLayoutIsAWholeAreaInvalidRegionUnlessTheOptionsAreAtFault) {
  using namespace lblcheck::sweep;
  const lblcheck::Scenario paper = lblcheck::load_scenario("paper");
  SweepOptions o;
  o.spacing_m = 25;
  o.refine_levels = 1;
  o.threads = 2;
  const ClientFactory refusing = [] { return std::make_unique<RefusingEstimator>(); };
  const SweepResult r = run_sweep(paper, o, refusing, "refusing", {});
  ASSERT_TRUE(r.create_failure.has_value());
  EXPECT_EQ(r.create_failure->verdict, Verdict::kInvalid);
  EXPECT_NE(r.create_failure->reason.find("refused the configuration"), std::string::npos);
  EXPECT_NE(r.create_failure->reason.find("only 3 beacons supported"), std::string::npos);
  ASSERT_EQ(r.cells.size(), 16u);  // no refinement: every cell alike
  for (const CellResult& c : r.cells) {
    EXPECT_EQ(c.verdict, Verdict::kInvalid);
    EXPECT_EQ(c.attribution, Attribution::kEstimatorDefect);
  }
  EXPECT_EQ(find_regions(r.grid, r.cells).size(), 1u);
  // Accepted without the user's options: the options were refused, bad input.
  SweepControl control;
  control.open_without_options = lblcheck::sweep::testing::disc_factory({});
  EXPECT_THROW(run_sweep(paper, o, refusing, "refusing", {}, control), lblcheck::InputError);
}

TEST(SweepResources, ASlowFixMissesTheDeadlineAndCellsStayTheSame) {
  const fs::path slow = temp_dir("slow"), ref = temp_dir("ref");
  const RunResult s =
      lblcheck(sweep_of(lblcheck::test_plugins::kSlowFix, "paper", slow) + " --fix-deadline-ms 20");
  EXPECT_EQ(s.exit_code, 1) << s.output;
  EXPECT_NE(s.output.find("FAIL resources/DEADLINE_MISS"), std::string::npos) << s.output;
  const RunResult r = lblcheck(sweep_of(lblcheck::test_plugins::kReferencePlugin, "paper", ref));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // The fixes are the reference's: timing never reaches cells.csv.
  EXPECT_EQ(slurp(slow / "cells.csv"), slurp(ref / "cells.csv"));
  const auto summary = lblcheck::reports::read_json(slow / "summary.json");
  EXPECT_TRUE(summary["resource_failure_found"].get<bool>());
  EXPECT_GE(summary["resources"]["latency_median_ms"].get<double>(), 50.0);
  EXPECT_EQ(summary["resources"]["deadline_misses"], summary["resources"]["timed_fixes"]);
  EXPECT_EQ(summary["resources"]["failures"][0]["signature"], "resources/DEADLINE_MISS");
  EXPECT_NE(slurp(slow / "junit.xml").find("no_deadline_miss"), std::string::npos);
  const auto ref_summary = lblcheck::reports::read_json(ref / "summary.json");
  EXPECT_TRUE(ref_summary["resources"]["rss_measured"].get<bool>());  // isolated plugin host
  EXPECT_FALSE(ref_summary["resource_failure_found"].get<bool>());
}

}  // namespace
