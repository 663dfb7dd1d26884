// `lblcheck conform` end to end: the certificate of correct estimators (the
// reference, careful_lm through the isolated host, the C example) says
// CONFORMS with exit 0; planted defects give exit 1 with the failing checks
// named on the terminal and in junit.xml; bad input gives exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "lblcheck_test_plugins.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace lblcheck {
namespace {

namespace fs = std::filesystem;
using test_support::run_cli;

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Certificate {
  test_support::RunResult run;
  std::string junit, html;
};

Certificate conform(const std::string& name, const std::string& args) {
  const fs::path dir = test_support::fresh_scratch_dir("conform-" + name);
  Certificate c;
  c.run = run_cli("conform " + args + " -o '" + dir.string() + "'", true);
  c.junit = read_file(dir / "junit.xml");
  c.html = read_file(dir / "index.html");
  return c;
}

void expect_conforms(const Certificate& c) {
  EXPECT_EQ(c.run.exit_code, 0) << c.run.output;
  EXPECT_NE(c.run.output.find("CONFORMS, all 43 checks passed"), std::string::npos) << c.run.output;
  EXPECT_NE(c.junit.find("<testsuites"), std::string::npos);
  EXPECT_EQ(c.junit.find("<failure"), std::string::npos) << c.junit;
  EXPECT_NE(c.html.find("CONFORMS: the estimator passed all 43 checks."), std::string::npos);
}

TEST(ConformCli, TheReferenceConformsWithOneVerdictPerCheck) {
  const Certificate c = conform("reference", "--estimator builtin:reference");
  expect_conforms(c);
  // 31 battery checks and 12 properties, each a JUnit test case.
  const std::regex testcase("<testcase ");
  EXPECT_EQ(std::distance(std::sregex_iterator(c.junit.begin(), c.junit.end(), testcase),
                          std::sregex_iterator()),
            43);
  EXPECT_NE(c.junit.find("name=\"exact fix near beacon 3\""), std::string::npos);
  EXPECT_NE(c.junit.find("name=\"sequence\""), std::string::npos);
}

TEST(ConformCli, CarefulLmThroughTheIsolatedHostConforms) {
#ifdef LBLCHECK_SANITIZED_BUILD
  // Each of its Ceres solves is about 17 times slower there (40 s for the
  // default 25 cases): the host's paths are the same with fewer.
  const std::string cases = " --property-cases 8";
#else
  const std::string cases;
#endif
  expect_conforms(
      conform("careful", std::string("--estimator ") + test_plugins::kCarefulLm + cases));
}

TEST(ConformCli, TheCExamplePluginConforms) {
  expect_conforms(conform("example", std::string("--estimator ") + LBLCHECK_TEST_EXAMPLE_PLUGIN));
}

// Beyond the default run: the example is the template plugins start from,
// so it must hold on other cases too. Gauss-Newton from the beacons'
// centroid or the prior alone (the example's first solver) stopped in local
// minima and took mirror roots on these seeds' layouts (3 failing checks).
TEST(ConformCli, TheCExamplePluginConformsOnOtherSeedsToo) {
  for (const char* seed : {"2", "3"}) {
    SCOPED_TRACE(std::string("seed ") + seed);
    expect_conforms(conform(std::string("example-seed-") + seed,
                            std::string("--estimator ") + LBLCHECK_TEST_EXAMPLE_PLUGIN +
                                " --property-cases 50 --seed " + seed));
  }
}

TEST(ConformCli, TheExampleThatForgetsTheTurnaroundFailsThatCheckByName) {
  const Certificate c =
      conform("turnaround", std::string("--estimator ") + test_plugins::kExampleIgnoresTurnaround);
  EXPECT_EQ(c.run.exit_code, 1) << c.run.output;
  EXPECT_NE(c.run.output.find("FAIL battery: the turnaround delay is honoured"), std::string::npos)
      << c.run.output;
  EXPECT_NE(c.run.output.find("DOES NOT CONFORM"), std::string::npos);
  // The exact fixes on the paper's square (no turnaround) still pass.
  EXPECT_NE(c.run.output.find("PASS battery: exact fix at the centre"), std::string::npos);
  const size_t failed_case = c.junit.find("name=\"the turnaround delay is honoured\"");
  ASSERT_NE(failed_case, std::string::npos);
  EXPECT_LT(c.junit.find("<failure", failed_case), c.junit.find("</testcase>", failed_case));
  EXPECT_NE(c.html.find("DOES NOT CONFORM"), std::string::npos);
}

TEST(ConformCli, AMirrorPickIsNamedInTheBatteryAndTheProperties) {
  const Certificate c = conform("mirror", std::string("--estimator ") + test_plugins::kMirrorPick);
  EXPECT_EQ(c.run.exit_code, 1) << c.run.output;
  EXPECT_NE(c.run.output.find("FAIL battery: exact fix near beacon 3"), std::string::npos);
  EXPECT_NE(c.run.output.find("FAIL property: exact"), std::string::npos);
  EXPECT_NE(c.run.output.find("PASS battery: exact fix near beacon 1"), std::string::npos);
}

TEST(ConformCli, TheSameSeedGivesTheSameVerdicts) {
  const std::string args = "--estimator builtin:paper-like --seed 5 --property-cases 10";
  // Timing, and what names the run rather than its verdicts (its command
  // line holds the output folder; the date may tick over between the runs).
  const std::regex timing(
      " time=\"[^\"]*\"| timestamp=\"[^\"]*\"|"
      "<property name=\"(command_line|date_utc)\" value=\"[^\"]*\"/>");
  const Certificate a = conform("seed-a", args), b = conform("seed-b", args);
  EXPECT_EQ(a.run.exit_code, 1);
  EXPECT_EQ(std::regex_replace(a.junit, timing, ""), std::regex_replace(b.junit, timing, ""));
  // The terminal lines, up to the certificate's folder (which differs).
  const auto verdicts = [](const std::string& out) {
    return out.substr(0, out.rfind("certificate"));
  };
  EXPECT_EQ(verdicts(a.run.output), verdicts(b.run.output));
  EXPECT_NE(a.run.output.find("FAIL property: exact"), std::string::npos) << a.run.output;
}

TEST(ConformCli, BadInputIsExitTwo) {
  EXPECT_EQ(conform("missing", "--estimator /no/such/plugin.so").run.exit_code, 2);
  const Certificate refused =
      conform("option", "--estimator builtin:reference --estimator-opt no_such_option=1");
  EXPECT_EQ(refused.run.exit_code, 2) << refused.run.output;
  EXPECT_NE(refused.run.output.find("--estimator-opt"), std::string::npos) << refused.run.output;
  EXPECT_EQ(
      conform("malformed", "--estimator builtin:reference --estimator-opt novalue").run.exit_code,
      2);
  EXPECT_EQ(conform("cases", "--estimator builtin:reference --property-cases -1").run.exit_code, 2);
}

}  // namespace
}  // namespace lblcheck
