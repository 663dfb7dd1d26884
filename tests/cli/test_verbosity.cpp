// --quiet and --verbose: how much a run says, on which stream, in which form
// (stdout the results, stderr timestamped log lines), from the built binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;

struct Streams {
  int exit_code = -1;
  std::string out, err;
};

// paper-like fails several properties within 300 cases: failure lines to log.
Streams fuzz_paper_like(const std::string& flags, const std::string& name) {
  const fs::path d = lblcheck::test_support::fresh_scratch_dir(name);
  fs::create_directories(d);
  const fs::path err = d / "stderr.txt";
  // The braces keep stderr in the file (run_command sends the group's to /dev/null).
  const auto r = lblcheck::test_support::run_command(
      std::string("{ '") + LBLCHECK_CLI + "' " + flags +
      " fuzz --estimator builtin:paper-like --max-cases 300 --seed 7 -o " + (d / "out").string() +
      " 2>" + err.string() + "; }");
  std::ifstream in(err);
  Streams s{r.exit_code, r.output, std::string(std::istreambuf_iterator<char>(in), {})};
  EXPECT_TRUE(fs::exists(d / "out" / "summary.json")) << "the report is written at any verbosity";
  return s;
}

TEST(Verbosity, ByDefaultFailuresAreOneTimestampedLineEachAndTheSummaryIsOnStdout) {
  const Streams s = fuzz_paper_like("", "verbosity_default");
  EXPECT_EQ(s.exit_code, 1);
  EXPECT_NE(s.out.find("fuzz: 300 cases"), std::string::npos) << s.out;
  EXPECT_EQ(s.out.find("NEW FAIL"), std::string::npos) << "failure lines are log lines";
  const std::regex line(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z info: NEW FAIL \S+)");
  EXPECT_TRUE(std::regex_search(s.err, line)) << s.err;
  EXPECT_EQ(s.err.find("reproduce:"), std::string::npos) << "detail only with --verbose";
  EXPECT_EQ(s.err.find(" debug: "), std::string::npos) << s.err;
}

TEST(Verbosity, VerboseAddsTheReproduceCommandsAsDebugLines) {
  for (const std::string flag : {"--verbose", "-v"}) {
    const Streams s = fuzz_paper_like(flag, "verbosity_verbose");
    EXPECT_EQ(s.exit_code, 1);
    const std::regex detail(R"(Z debug: +truth .*reproduce: lblcheck fuzz --estimator)");
    EXPECT_TRUE(std::regex_search(s.err, detail)) << flag << "\n" << s.err;
  }
}

TEST(Verbosity, QuietPrintsNothingButKeepsTheExitCodeAndTheReport) {
  const Streams s = fuzz_paper_like("--quiet", "verbosity_quiet");
  EXPECT_EQ(s.exit_code, 1) << "quiet changes what is printed, never the verdict";
  EXPECT_EQ(s.out, "");
  EXPECT_EQ(s.err, "");
}

TEST(Verbosity, TheFlagsWorkAfterTheSubcommandAndExcludeEachOther) {
  const auto after = lblcheck::test_support::run_cli(
      "sweep -q --spacing-m 10 -o " +
      lblcheck::test_support::fresh_scratch_dir("verbosity_after").string());
  EXPECT_EQ(after.exit_code, 0);
  EXPECT_EQ(after.output, "");
  const auto both = lblcheck::test_support::run_cli("fuzz -q -v --estimator builtin:reference -o x",
                                                    true);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.output.find("--quiet excludes --verbose"), std::string::npos) << both.output;
}

}  // namespace
