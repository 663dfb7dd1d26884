// Packaging, end to end: `cmake --install` of this build tree into a fresh
// prefix; estimators/examples/ configured and built as a project of its own
// against it (find_package(lblcheck), lblcheck::abi); the C plugin it builds
// run through lblcheck's transports (in-process and isolated by the
// installed plugin host), and its vehicle client over TCP.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>

#include "lblcheck/conformance/battery.h"
#include "tests/support/temp_prefix.h"
#include "tests/transport/transport_test_support.h"
#include "transport/tcp_client.h"

namespace lblcheck::transport_test {
namespace {

namespace fs = std::filesystem;
using conformance::exact_ping;
using conformance::standard_config;

int run(const std::string& command) {
  std::cerr << "+ " << command << "\n";
  return std::system((command + " >&2").c_str());
}

using test_support::quoted;

class Packaging : public test_support::TempRootTest {
 protected:
  Packaging() : TempRootTest("lblcheck-packaging") {}
};

void expect_exact_fixes(EstimatorClient& client) {
  client.configure(standard_config());
  for (const Vec3& truth : {Vec3(50, 50, 10), Vec3(20, 75, 12), Vec3(140, -30, 8)}) {
    const FixOutcome fix = client.fix(exact_ping(standard_config(), truth));
    EXPECT_EQ(fix.kind, FixKind::kOk) << client.describe() << ": " << fix.reason;
    EXPECT_LT((position_or_nan(fix) - truth).norm(), 1e-6) << client.describe();
  }
}

TEST_F(Packaging, InstalledPackageBuildsTheExamplesWhichRunThroughLblcheck) {
  const fs::path prefix = root_ / "prefix";
  const fs::path build = root_ / "build-examples";
  ASSERT_EQ(run(std::string(LBLCHECK_TEST_CMAKE) + " --install " +
                quoted(LBLCHECK_TEST_BINARY_DIR) + " --prefix " + quoted(prefix)),
            0);
  for (const char* installed :
       {"include/lblcheck/estimator_abi.h", "bin/lblcheck", "bin/lblcheck-plugin-host"}) {
    EXPECT_TRUE(fs::exists(prefix / installed)) << installed;
  }
  ASSERT_EQ(
      run(std::string(LBLCHECK_TEST_CMAKE) + " -S " +
          quoted(fs::path(LBLCHECK_SOURCE_DIR) / "estimators/examples") + " -B " + quoted(build) +
          " -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=" + quoted(prefix)),
      0);
  ASSERT_EQ(run(std::string(LBLCHECK_TEST_CMAKE) + " --build " + quoted(build)), 0);
  const fs::path plugin = build / "libexample_plugin.so";
  const fs::path vehicle = build / "vehicle_tcp_client";
  ASSERT_TRUE(fs::exists(plugin));
  ASSERT_TRUE(fs::exists(vehicle));
  EXPECT_EQ(run(quoted(prefix / "bin/lblcheck") + " --version"), 0);

  EstimatorOptions in_process = options_with_timeout(5.0);
  in_process.in_process = true;
  auto loaded = open_estimator(plugin.string(), in_process);
  expect_exact_fixes(*loaded);

  setenv("LBLCHECK_PLUGIN_HOST", (prefix / "bin/lblcheck-plugin-host").c_str(), 1);
  auto isolated = open_estimator(plugin.string(), options_with_timeout(5.0));
  unsetenv("LBLCHECK_PLUGIN_HOST");
  expect_exact_fixes(*isolated);

  auto acceptor = std::make_shared<wire::TcpAcceptor>("127.0.0.1", 0);
  wire::ProcessLink vehicle_process(
      {vehicle.string(), "127.0.0.1", std::to_string(acceptor->port())}, "vehicle client", false);
  auto over_tcp = wire::accept_tcp_estimator(acceptor, options_with_timeout(5.0), 20.0);
  expect_exact_fixes(*over_tcp);
}

}  // namespace
}  // namespace lblcheck::transport_test
