// `lblcheck scenario show|check` through the built binary: exit codes
// (0 valid, 2 bad input), the error's file:line:column and field on stderr,
// and YAML on stdout that reads back as the same scenario.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenarios/scenario.h"
#include "tests/scenarios/scenario_compare.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace lblcheck {
namespace {

using lblcheck::test_support::run_cli;
using lblcheck::test_support::RunResult;

TEST(ScenarioCli, CheckOfAValidFileExitsZeroAndPrintsItBack) {
  const RunResult r = run_cli("scenario check tests/scenarios/data/replay_example.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Scenario printed = parse_scenario(r.output, "stdout");
  const Scenario file = load_scenario("tests/scenarios/data/replay_example.yaml");
  EXPECT_EQ(testing::scenario_differences(printed, file), "");
  EXPECT_EQ(printed.pings.size(), 2u);
}

TEST(ScenarioCli, ShowPaperWorksFromAnyFolder) {
  const std::string tmp = ::testing::TempDir();
  const RunResult r = run_cli("scenario show --scenario paper", false);
  ASSERT_EQ(r.exit_code, 0);
  const RunResult elsewhere = lblcheck::test_support::run_command(
      "cd '" + tmp + "' && '" + LBLCHECK_CLI + "' scenario show --scenario paper");
  EXPECT_EQ(elsewhere.exit_code, 0);
  EXPECT_EQ(elsewhere.output, r.output);
  EXPECT_EQ(testing::scenario_differences(parse_scenario(elsewhere.output, "stdout"),
                                          load_scenario("paper")),
            "");
}

TEST(ScenarioCli, ShowWritesAFileWhenAsked) {
  const std::filesystem::path out =
      lblcheck::test_support::fresh_scratch_dir("scenario_show").string() + ".yaml";
  std::filesystem::remove(out);
  const RunResult r = run_cli("scenario show --scenario builtin:paper -o '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.output.empty()) << r.output;
  EXPECT_EQ(testing::scenario_differences(load_scenario(out.string()), load_scenario("paper")), "");
  std::filesystem::remove(out);
}

TEST(ScenarioCli, QuietCheckPrintsNothing) {
  const RunResult r = run_cli("scenario check -q scenarios/paper.yaml", true);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, "");
}

struct BadFile {
  const char* file;
  const char* location;  // expected "file:line:column" prefix on stderr
  const char* field;
};

TEST(ScenarioCli, BadFilesExitTwoNamingFileLineAndField) {
  const BadFile cases[] = {
      {"bad_unknown_key.yaml", "bad_unknown_key.yaml:5:1", "field 'trigger_level'"},
      {"bad_beacon_below_bottom.yaml", "bad_beacon_below_bottom.yaml:6:34",
       "field 'beacons[2].z_m'"},
      {"bad_twtt_count.yaml", "bad_twtt_count.yaml:7:14", "field 'pings[0].twtt_s'"},
      {"bad_malformed.yaml", "bad_malformed.yaml:3:", "malformed YAML"},
  };
  for (const BadFile& c : cases) {
    const RunResult r = run_cli(std::string("scenario check tests/scenarios/data/") + c.file, true);
    EXPECT_EQ(r.exit_code, 2) << c.file << ": " << r.output;
    EXPECT_NE(r.output.find(std::string("tests/scenarios/data/") + c.location), std::string::npos)
        << c.file << ": " << r.output;
    EXPECT_NE(r.output.find(c.field), std::string::npos) << c.file << ": " << r.output;
  }
}

TEST(ScenarioCli, MissingFileAndBadUsageExitTwo) {
  EXPECT_EQ(run_cli("scenario check tests/scenarios/data/no_such_file.yaml").exit_code, 2);
  EXPECT_EQ(run_cli("scenario show --scenario builtin:nonesuch").exit_code, 2);
  EXPECT_EQ(run_cli("scenario").exit_code, 2);
  EXPECT_EQ(run_cli("scenario check").exit_code, 2);
}

}  // namespace
}  // namespace lblcheck
