// `lblcheck --help` is a list of one-line summaries; the paragraph that
// explains a subcommand is in its own --help.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "tests/support/cli_runner.h"

namespace {

using lblcheck::test_support::run_cli;

TEST(Help, EverySubcommandIsOneShortLine) {
  const auto r = run_cli("--help", true);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const size_t start = r.output.find("Subcommands:");
  ASSERT_NE(start, std::string::npos) << r.output;
  std::istringstream lines(r.output.substr(start));
  std::string line;
  int commands = 0;
  std::getline(lines, line);  // "Subcommands:"
  while (std::getline(lines, line) && !line.empty()) {
    ++commands;
    EXPECT_LE(line.size(), 120u) << line;
  }
  EXPECT_GE(commands, 18) << r.output;
  EXPECT_NE(r.output.find("sweep a grid of positions"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Exit 1 when an ESTIMATOR_DEFECT region"), std::string::npos)
      << "the paragraph belongs to `lblcheck sweep --help`";
}

TEST(Help, TheSubcommandsOwnHelpHasTheParagraph) {
  const auto r = run_cli("sweep --help", true);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Exit 1 when an ESTIMATOR_DEFECT region"), std::string::npos) << r.output;
}

TEST(Help, ATypoIsAnsweredWithTheNearestSubcommand) {
  const auto r = run_cli("swep -o /nonexistent", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("did you mean 'sweep'?"), std::string::npos) << r.output;
}

}  // namespace

namespace {

TEST(Help, ScenarioDefaultsToThePaperAndOutputIsDashOEverywhere) {
  for (const char* name : {"arrivals", "compare-models", "demo", "fix", "hil-serve", "interp-error",
                           "replay-log", "mission", "signal", "sweep", "table", "trigger-study"}) {
    const auto r = lblcheck::test_support::run_cli(std::string(name) + " --help", true);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.output;
    EXPECT_NE(r.output.find("--scenario TEXT=paper"), std::string::npos) << name << r.output;
  }
  for (const char* name :
       {"compare-models", "conform", "demo", "diff", "fuzz", "hil-serve", "interp-error", "merge",
        "mission", "signal", "slurm sweep", "sweep", "table", "trigger-study"}) {
    const auto r = lblcheck::test_support::run_cli(std::string(name) + " --help", true);
    EXPECT_NE(r.output.find("-o,--output"), std::string::npos) << name << r.output;
  }
}

}  // namespace

namespace {

TEST(Help, OptionNamesCarryTheirUnitsAndTheOldNamesStillWork) {
  using lblcheck::test_support::run_cli;
  const auto now = run_cli("trigger-bound --r-max-m 150", true);
  const auto old = run_cli("trigger-bound --r-max 150", true);
  ASSERT_EQ(now.exit_code, 0) << now.output;
  EXPECT_EQ(now.output, old.output);
  EXPECT_NE(now.output.find("0.00666667"), std::string::npos) << now.output;  // the paper's 0.0067
  const auto sweep = run_cli("sweep --help", true);
  for (const char* name : {"--trigger-v,--trigger", "--area-m,--area"})
    EXPECT_NE(sweep.output.find(name), std::string::npos) << name << sweep.output;
  const auto fix = run_cli("fix --help", true);
  for (const char* name : {"--twtt-s,--twtt", "--depth-m,--depth", "--prior-m,--prior"})
    EXPECT_NE(fix.output.find(name), std::string::npos) << name << fix.output;
}

}  // namespace
