// The Python example estimator (estimators/examples/python_estimator.py,
// exec:) swept, fuzzed and certified as a user would run it: the pattern for
// teams whose estimator is Python or MATLAB-ported must keep working.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "reports/json_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using lblcheck::test_support::run_cli;

const std::string kSpec =
    "\"exec:python3 " LBLCHECK_SOURCE_DIR "/estimators/examples/python_estimator.py\"";

bool have_python() {
  return std::system("python3 -c 'import zlib' > /dev/null 2>&1") == 0;
}

TEST(PythonExample, SweepsWithoutAFailingCell) {
  if (!have_python()) GTEST_SKIP() << "python3 is not installed (scripts/install-deps.sh --tests)";
  const fs::path out = lblcheck::test_support::fresh_scratch_dir("python_sweep");
  const auto r = run_cli("sweep --estimator " + kSpec + " --spacing-m 5 -o " + out.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = lblcheck::reports::read_json(out / "summary.json");
  EXPECT_EQ(summary["failing_cells"], 0) << r.output;
  EXPECT_GT(summary["cells"].get<int>(), 300);
}

TEST(PythonExample, HoldsEveryFuzzPropertyAndConforms) {
  if (!have_python()) GTEST_SKIP() << "python3 is not installed (scripts/install-deps.sh --tests)";
  const fs::path out = lblcheck::test_support::fresh_scratch_dir("python_fuzz");
  const auto fuzz =
      run_cli("fuzz --estimator " + kSpec + " --max-cases 400 --seed 11 -o " + out.string(), true);
  EXPECT_EQ(fuzz.exit_code, 0) << fuzz.output;
  const auto summary = lblcheck::reports::read_json(out / "summary.json");
  EXPECT_EQ(summary["cases"], 400);
  EXPECT_TRUE(summary["failures"].empty()) << fuzz.output;
  const auto conform =
      run_cli("conform --estimator " + kSpec + " -o " + (out / "c").string(), true);
  EXPECT_EQ(conform.exit_code, 0) << conform.output;
  EXPECT_NE(conform.output.find("CONFORMS"), std::string::npos) << conform.output;
}

}  // namespace
