// `lblcheck mission --estimator-opt KEY=VALUE` and `--in-process`, end to
// end: the options reach the estimator's create(), a malformed one is bad
// input naming the flag, and --in-process loads a plugin without the
// plugin host.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "lblcheck_test_plugins.h"
#include "reports/json_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using lblcheck::test_support::run_cli;
using lblcheck::test_support::run_command;
using lblcheck::test_support::RunResult;

nlohmann::json summary_of(const fs::path& dir) {
  return lblcheck::reports::read_json(dir / "summary.json");
}

TEST(MissionEstimatorOptions, AnOptionReachesTheEstimatorsCreate) {
  const fs::path plain = lblcheck::test_support::fresh_scratch_dir("mission_opt_plain");
  const RunResult fixed =
      run_cli("mission --estimator builtin:reference --max-duration-s 60 -o " + plain.string());
  ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
  const nlohmann::json all = summary_of(plain);
  EXPECT_EQ(all["fixes"].get<int>(), all["pings"].get<int>());

  // Ranges beyond 1 m refused: the option is the only difference, and no ping is fixed.
  const fs::path capped = lblcheck::test_support::fresh_scratch_dir("mission_opt_capped");
  const RunResult none = run_cli(
      "mission --estimator builtin:reference --estimator-opt max_range_m=1 --max-duration-s 60 "
      "-o " +
      capped.string());
  EXPECT_EQ(none.exit_code, 1) << none.output;
  const nlohmann::json refused = summary_of(capped);
  EXPECT_EQ(refused["pings"].get<int>(), all["pings"].get<int>());
  EXPECT_EQ(refused["fixes"].get<int>(), 0);
}

TEST(MissionEstimatorOptions, AMalformedOptionIsBadInputNamingTheFlag) {
  const fs::path d = lblcheck::test_support::fresh_scratch_dir("mission_opt_bad");
  const RunResult r = run_cli("mission --estimator-opt no_equals_sign -o " + d.string(), true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--estimator-opt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected KEY=VALUE, got 'no_equals_sign'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "pings.csv")) << "refused before anything was flown";
}

TEST(MissionEstimatorOptions, InProcessLoadsThePluginWithoutThePluginHost) {
  const std::string plugin = lblcheck::test_plugins::kReferencePlugin;
  // No usable plugin host: an isolated plugin cannot start...
  const std::string no_host = "LBLCHECK_PLUGIN_HOST=/nonexistent ";
  const fs::path isolated = lblcheck::test_support::fresh_scratch_dir("mission_isolated");
  const RunResult r = run_command(no_host + "'" + LBLCHECK_CLI + "' mission --estimator " + plugin +
                                      " --max-duration-s 20 -o " + isolated.string(),
                                  true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("LBLCHECK_PLUGIN_HOST"), std::string::npos) << r.output;
  // ...while --in-process needs none, and flies.
  const fs::path in_process = lblcheck::test_support::fresh_scratch_dir("mission_in_process");
  const RunResult ok =
      run_command(no_host + "'" + LBLCHECK_CLI + "' mission --estimator " + plugin +
                      " --in-process --max-duration-s 20 -o " + in_process.string(),
                  true);
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  const nlohmann::json s = summary_of(in_process);
  EXPECT_GT(s["pings"].get<int>(), 0);
  EXPECT_EQ(s["fixes"].get<int>(), s["pings"].get<int>());
}

}  // namespace
