// `lblcheck fuzz` meters every fix: a planted slow fix is a DEADLINE_MISS, a
// planted leak is a LEAK, the reference plugin is neither under the same
// runs; and the report folder is written by every run. No assertion here is
// about being fast: the planted defects are far beyond generous thresholds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz/fuzz_runner.h"
#include "lblcheck_test_plugins.h"
#include "reports/json_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

using namespace lblcheck;
using namespace lblcheck::fuzz;
namespace fs = std::filesystem;

namespace {

FuzzOptions bounded(const std::string& spec, const std::string& name, int64_t cases) {
  FuzzOptions o;
  o.estimator_spec = spec;
  o.out_dir = test_support::fresh_scratch_dir("fuzz_resources_" + name);
  o.max_cases = cases;
  o.time_budget_s = 0;  // --max-cases alone bounds the run: the same cases every time
  o.fix_timeout_s = 5.0;
  return o;
}

bool has_verdict(const FuzzReport& r, const std::string& verdict) {
  for (const ResourceFailure& f : r.resource_failures)
    if (f.verdict == verdict) return true;
  return false;
}

void log_nothing(const std::string&) {}

TEST(FuzzResources, SlowFixMissesTheDeadlineAndTheReferenceDoesNot) {
  for (const std::string spec : {test_plugins::kSlowFix, test_plugins::kReferencePlugin}) {
    FuzzOptions o = bounded(spec, "deadline", 20);
    o.properties = {Property::kExact};
    o.resources.fix_deadline_ms = 20.0;  // slow_fix spends at least 50 ms on every valid fix
    const FuzzReport r = run_fuzz(o, log_nothing);
    const bool slow = spec == test_plugins::kSlowFix;
    EXPECT_EQ(has_verdict(r, "DEADLINE_MISS"), slow) << spec << ": " << r.resources.latency_max_ms;
    EXPECT_TRUE(r.failures.empty()) << spec << ": the fixes themselves are right";
    EXPECT_EQ(r.failed(), slow);
    EXPECT_GT(r.resources.timed_fixes, 0);
    if (slow) {
      EXPECT_GE(r.resources.latency_median_ms, 50.0);
      EXPECT_GT(r.resources.deadline_misses, 0);
      EXPECT_EQ(r.resource_failures.front().signature, "resources/DEADLINE_MISS");
    }
  }
}

TEST(FuzzResources, LeakPerFixIsALeakAndTheReferenceIsNot) {
  for (const std::string spec : {test_plugins::kLeakPerFix, test_plugins::kReferencePlugin}) {
#ifdef LBLCHECK_SANITIZED_BUILD
    // AddressSanitizer keeps freed blocks in a quarantine that grows the
    // resident memory of any process: no control is leak-free there.
    if (spec == test_plugins::kReferencePlugin) continue;
#endif
    FuzzOptions o = bounded(spec, "leak", 3000);
    o.properties = {Property::kExact, Property::kDeterminism};
    const FuzzReport r = run_fuzz(o, log_nothing);
    const bool leaky = spec == test_plugins::kLeakPerFix;
    EXPECT_TRUE(r.resources.rss_measured) << spec;
    EXPECT_TRUE(r.resources.leak_judged) << spec << ": " << r.resources.leak_not_judged_why;
    EXPECT_EQ(has_verdict(r, "LEAK"), leaky) << spec << ": " << r.resources.rss_growth_bytes_per_fix
                                             << " B/fix over " << r.resources.rss_fixes << " fixes";
    EXPECT_TRUE(r.failures.empty()) << spec;
    if (leaky) {
      // 8 KiB per fix planted.
      EXPECT_GT(r.resources.rss_growth_bytes_per_fix, 4096.0);
      EXPECT_LT(r.resources.rss_growth_bytes_per_fix, 16384.0);
    }
  }
}

TEST(FuzzResources, TheNightlyMinimumOfMeteredFixesOutlastsTheBudget) {
  FuzzOptions o = bounded("builtin:reference", "nightly-min", 0);
  o.properties = {Property::kExact};
  o.min_metered_fixes = 3000;  // the nightly profile's is 100000
  const FuzzReport r = run_fuzz(o, log_nothing);
  EXPECT_GE(r.resources.fixes, 3000);
  EXPECT_TRUE(r.failures.empty());
}

TEST(FuzzResources, ALongRunStopsOnceALeakIsEvident) {
  FuzzOptions o = bounded(test_plugins::kLeakPerFix, "nightly-leak", 0);
  o.properties = {Property::kExact};
  o.min_metered_fixes = 100000;  // 800 MiB of leak if it went on
  const FuzzReport r = run_fuzz(o, log_nothing);
  EXPECT_TRUE(has_verdict(r, "LEAK"));
  EXPECT_LT(r.resources.fixes, 100000);
}

TEST(FuzzResources, EveryRunWritesItsReportWithTheResources) {
  const fs::path d = test_support::fresh_scratch_dir("fuzz_resources_plain");
  const auto r = test_support::run_cli(
      "fuzz --estimator builtin:reference --max-cases 50 -o " + d.string(), true);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"index.html", "summary.json", "junit.xml"})
    EXPECT_TRUE(fs::exists(d / file)) << file;
  const auto summary = reports::read_json(d / "summary.json");
  EXPECT_GT(summary["resources"]["fixes"].get<int64_t>(), 0);
  EXPECT_TRUE(summary["resources"]["latency_p99_ms"].is_number());
  EXPECT_FALSE(summary["resources"]["rss_measured"].get<bool>());  // in-process builtin
  EXPECT_TRUE(summary["resource_failures"].empty());
}

TEST(FuzzResources, ResourceFailuresFailTheCliRunAndAreReported) {
  const fs::path d = test_support::fresh_scratch_dir("fuzz_resources_cli");
  const auto r = test_support::run_cli(std::string("fuzz --estimator ") + test_plugins::kSlowFix +
                                           " --properties exact --max-cases 5"
                                           " --fix-deadline-ms 20 -o " +
                                           d.string(),
                                       true);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL resources/DEADLINE_MISS"), std::string::npos) << r.output;
  const auto summary = reports::read_json(d / "summary.json");
  ASSERT_EQ(summary["resource_failures"].size(), 1u);
  EXPECT_EQ(summary["resource_failures"][0]["signature"], "resources/DEADLINE_MISS");
  EXPECT_FALSE(summary["passed"].get<bool>());
  EXPECT_GT(summary["resources"]["deadline_misses"].get<int64_t>(), 0);
  std::ifstream junit(d / "junit.xml");
  const std::string xml((std::istreambuf_iterator<char>(junit)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("DEADLINE_MISS"), std::string::npos);
}

TEST(FuzzResources, OptionsTheEstimatorRefusesAreBadInput) {
  const fs::path d = test_support::fresh_scratch_dir("fuzz_resources_opts");
  for (const std::string& spec :
       {std::string("builtin:reference"), std::string(test_plugins::kReferencePlugin),
        std::string(test_plugins::kCrashInCreate5plus)}) {
    const auto r = test_support::run_cli("fuzz --estimator " + spec +
                                             " --estimator-opt no_such_option=1 --max-cases 5 -o " +
                                             d.string(),
                                         true);
    EXPECT_EQ(r.exit_code, 2) << spec << "\n" << r.output;
    EXPECT_NE(r.output.find("no_such_option"), std::string::npos) << r.output;
  }
  for (const std::string bad : {"--fix-deadline-ms -1", "--leak-threshold-bytes-per-fix 0"}) {
    const auto r = test_support::run_cli(
        "fuzz --estimator builtin:reference --max-cases 5 " + bad + " -o " + d.string(), true);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
  }
}

}  // namespace
