// The conformance kit as a plugin author meets it: `cmake --install` of this
// build into a fresh prefix; the installed examples (share/lblcheck/examples)
// configured, built and tested with ctest against it, where
// lblcheck_add_conformance_test's battery passes for the example plugin; then
// tests/conformance/kit_project, whose broken example fails it with the
// check named, and whose C++ GoogleTest links lblcheck::conformance and
// enrols builtin:reference with one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_prefix.h"

namespace lblcheck {
namespace {

namespace fs = std::filesystem;
using test_support::run_command;

using test_support::quoted;

class ConformanceKit : public test_support::TempRootTest {
 protected:
  ConformanceKit() : TempRootTest("lblcheck-kit") {}

  test_support::RunResult cmake(const std::string& args) {
    return run_command(quoted(LBLCHECK_TEST_CMAKE) + " " + args, true);
  }
  // Configures and builds the project at `source` against the prefix, with
  // this build's compilers: a sanitized kit links only into code built with
  // the same sanitizer runtime (GCC's and clang's do not mix).
  void build_project(const fs::path& source, const fs::path& build, const std::string& extra) {
    const auto configured =
        cmake("-S " + quoted(source) + " -B " + quoted(build) + " -DCMAKE_BUILD_TYPE=Release" +
              " -DCMAKE_PREFIX_PATH=" + quoted(prefix()) +
              " -DCMAKE_C_COMPILER=" + quoted(LBLCHECK_TEST_C_COMPILER) +
              " -DCMAKE_CXX_COMPILER=" + quoted(LBLCHECK_TEST_CXX_COMPILER) + " " + extra);
    ASSERT_EQ(configured.exit_code, 0) << configured.output;
    const auto built = cmake("--build " + quoted(build) + " -j2");
    ASSERT_EQ(built.exit_code, 0) << built.output;
  }
  test_support::RunResult ctest(const fs::path& build) {
    return run_command(
        quoted(LBLCHECK_TEST_CTEST) + " --test-dir " + quoted(build) + " --output-on-failure",
        true);
  }
  fs::path prefix() const { return root_ / "prefix"; }
};

TEST_F(ConformanceKit, InstalledKitPassesTheExampleAndNamesTheCheckABrokenVariantFails) {
  const auto installed =
      cmake("--install " + quoted(LBLCHECK_TEST_BINARY_DIR) + " --prefix " + quoted(prefix()));
  ASSERT_EQ(installed.exit_code, 0) << installed.output;
  for (const char* file :
       {"include/lblcheck/estimator_abi.h", "include/lblcheck/conformance/gtest.h",
        "include/lblcheck/conformance/battery.h", "include/lblcheck/harness/core/ping.h",
        "lib/liblblcheck_conformance.so", "lib/cmake/lblcheck/LblcheckConformance.cmake",
        "lib/pkgconfig/lblcheck.pc", "lib/pkgconfig/lblcheck-conformance.pc",
        "share/lblcheck/docs/conformance.md", "share/lblcheck/scenarios/paper.yaml",
        "share/lblcheck/examples/CMakeLists.txt", "share/lblcheck/examples/example_plugin.c"}) {
    EXPECT_TRUE(fs::exists(prefix() / file)) << file;
  }

  // The example plugin's own project, from the installed copy.
  const fs::path examples = root_ / "build-examples";
  build_project(prefix() / "share/lblcheck/examples", examples, "");
  const auto example_tests = ctest(examples);
  EXPECT_EQ(example_tests.exit_code, 0) << example_tests.output;
  EXPECT_NE(example_tests.output.find("example_plugin.conformance"), std::string::npos)
      << example_tests.output;
  EXPECT_TRUE(fs::exists(examples / "conformance/example_plugin/junit.xml"));
  EXPECT_TRUE(fs::exists(examples / "conformance/example_plugin/index.html"));

  // The broken variant fails the battery, naming the check; the C++ suite
  // built on lblcheck::conformance passes every check for the reference.
  const fs::path kit = root_ / "build-kit";
  std::string kit_args =
      "-DBROKEN_SOURCE=" + quoted(fs::path(LBLCHECK_SOURCE_DIR) /
                                  "tests/estimators/broken/example_ignores_turnaround.c");
  if (const std::string flags = LBLCHECK_TEST_KIT_CXX_FLAGS; !flags.empty())
    kit_args += " '-DCMAKE_CXX_FLAGS=" + flags + "' '-DCMAKE_EXE_LINKER_FLAGS=" + flags + "'";
  build_project(fs::path(LBLCHECK_SOURCE_DIR) / "tests/conformance/kit_project", kit, kit_args);
  const auto broken = run_command(quoted(LBLCHECK_TEST_CTEST) + " --test-dir " + quoted(kit) +
                                      " -R broken_example.conformance --output-on-failure",
                                  true);
  EXPECT_NE(broken.exit_code, 0) << broken.output;
  EXPECT_NE(broken.output.find("FAIL battery: the turnaround delay is honoured"), std::string::npos)
      << broken.output;
  const auto suite = run_command(quoted(LBLCHECK_TEST_CTEST) + " --test-dir " + quoted(kit) +
                                     " -E broken_example.conformance --output-on-failure",
                                 true);
  EXPECT_EQ(suite.exit_code, 0) << suite.output;
  EXPECT_NE(suite.output.find("Conformance/Reference.Check/exact_fix_at_the_centre"),
            std::string::npos)
      << suite.output;
  EXPECT_NE(suite.output.find("KitAssertions.TheBrokenExampleFailsTheTurnaroundCheck"),
            std::string::npos)
      << suite.output;
}

}  // namespace
}  // namespace lblcheck
