// The sandbox of the isolated plugin host, proven on planted attempts to
// leave it (tests/estimators/broken/sandbox_escape.cpp): each is recorded as
// SANDBOX_VIOLATION on the ping that made it, the pings before and after are
// answered, and an allowed use (network=1) is not flagged. The limits a user
// sets through $LBLCHECK_SANDBOX are applied (CPU seconds per call) and
// checked (a misspelt key is refused).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>

#include "core/errors.h"
#include "lblcheck/conformance/cases.h"
#include "lblcheck_test_plugins.h"
#include "tests/reliability/fault_log.h"
#include "tests/support/text_file.h"
#include "tests/transport/transport_test_support.h"
#include "transport/sandbox_limits.h"

namespace lblcheck::reliability {
namespace {

using conformance::exact_ping;
using conformance::standard_config;
using transport_test::options_with_timeout;

using test_support::contains;

// $LBLCHECK_SANDBOX for one scope.
class SandboxEnvironment {
 public:
  explicit SandboxEnvironment(const char* spec) { setenv(kSandboxEnvironment, spec, 1); }
  ~SandboxEnvironment() { unsetenv(kSandboxEnvironment); }
};

// Pings at x = 20, 50 (the attempt), 80.
std::vector<FixOutcome> attempt(const std::string& what, double timeout_s = 5.0) {
  tried(Fault::kPlugin);
  EstimatorOptions options = options_with_timeout(timeout_s);
  options.options["attempt"] = what;
  auto client = open_estimator(test_plugins::kSandboxEscape, options);
  client->configure(standard_config());
  std::vector<Ping> pings;
  for (double x : {20.0, 50.0, 80.0})
    pings.push_back(exact_ping(standard_config(), Vec3(x, 40, 10)));
  return client->fix_batch(pings);
}

void expect_violation_contained(const std::vector<FixOutcome>& out) {
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].kind, FixKind::kOk) << out[0].reason;
  EXPECT_EQ(out[1].kind, FixKind::kSandboxViolation) << out[1].reason;
  EXPECT_TRUE(contains(out[1].reason, "SANDBOX_VIOLATION")) << out[1].reason;
  EXPECT_EQ(out[2].kind, FixKind::kOk) << "the run goes on: " << out[2].reason;
}

TEST(Sandbox, SignallingAnotherProcessIsAViolation) {
  expect_violation_contained(attempt("signal"));
}

#ifndef LBLCHECK_SANITIZED_BUILD  // LeakSanitizer needs ptrace: sanitized hosts allow it
TEST(Sandbox, TracingIsAViolation) {
  expect_violation_contained(attempt("trace"));
}
#endif

TEST(Sandbox, TheNetworkIsAViolationUnlessAllowed) {
  expect_violation_contained(attempt("network"));
  const SandboxEnvironment allowed("network=1");
  const std::vector<FixOutcome> out = attempt("network");
  for (const FixOutcome& f : out) EXPECT_EQ(f.kind, FixKind::kOk) << f.reason;
}

TEST(Sandbox, AViolationInAForkedProcessIsRecordedToo) {
  expect_violation_contained(attempt("child"));
  EXPECT_TRUE(transport_test::no_children_left());
}

TEST(Sandbox, ACallOverItsCpuBudgetIsEnded) {
  const SandboxEnvironment budget("cpu_s_per_call=1");
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<FixOutcome> out = attempt("cpu", 25.0);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(out[1].kind, FixKind::kCrash) << out[1].reason;
  EXPECT_TRUE(contains(out[1].reason, "SIGXCPU")) << out[1].reason;
  EXPECT_EQ(out[2].kind, FixKind::kOk) << out[2].reason;
  EXPECT_LT(elapsed_s, 15.0) << "ended by the CPU budget, not by the 25 s deadline";
}

#ifndef LBLCHECK_SANITIZED_BUILD  // AddressSanitizer needs the address space unlimited
TEST(Sandbox, AnAllocationOverTheAddressSpaceLimitFails) {
  const SandboxEnvironment limit("address_space_mib=512");
  const std::vector<FixOutcome> out = attempt("memory");
  EXPECT_EQ(out[1].kind, FixKind::kCrash) << out[1].reason;
  EXPECT_EQ(out[2].kind, FixKind::kOk) << out[2].reason;
}
#endif

TEST(Sandbox, OpeningMoreFilesThanTheLimitFails) {
  const SandboxEnvironment limit("open_files=64");
  const std::vector<FixOutcome> out = attempt("files");
  EXPECT_EQ(out[1].kind, FixKind::kCrash) << out[1].reason;
  EXPECT_EQ(out[2].kind, FixKind::kOk) << out[2].reason;
}

TEST(Sandbox, AWellBehavedPluginIsNotFlagged) {
  tried(Fault::kPlugin);
  auto client = open_estimator(test_plugins::kReferencePlugin, options_with_timeout(5.0));
  client->configure(standard_config());
  const std::vector<FixOutcome> out =
      client->fix_batch(transport_test::varied_pings(standard_config()));
  for (const FixOutcome& f : out) {
    EXPECT_NE(f.kind, FixKind::kSandboxViolation) << f.reason;
    EXPECT_NE(f.kind, FixKind::kCrash) << f.reason;
  }
}

TEST(Sandbox, LimitsAreParsedAndAMisspeltKeyIsRefused) {
  const SandboxLimits limits =
      parse_sandbox_spec("address_space_mib=100,open_files=64,network=1", "test");
  EXPECT_EQ(limits.address_space_mib, 100u);
  EXPECT_EQ(limits.open_files, 64u);
  EXPECT_TRUE(limits.network);
  EXPECT_EQ(parse_sandbox_spec(format_sandbox_spec(limits), "test").open_files, 64u);
  EXPECT_FALSE(parse_sandbox_spec("off", "test").enabled);
  EXPECT_THROW(parse_sandbox_spec("adress_space_mib=100", "test"), SetupError);
  EXPECT_THROW(parse_sandbox_spec("open_files=-1", "test"), SetupError);
  EXPECT_THROW(parse_sandbox_spec("network=2", "test"), SetupError);
  const SandboxEnvironment bad("open_file=10");
  try {
    open_estimator(test_plugins::kReferencePlugin, options_with_timeout(5.0));
    FAIL() << "a misspelt $LBLCHECK_SANDBOX must be refused";
  } catch (const SetupError& e) {
    EXPECT_TRUE(contains(e.what(), "LBLCHECK_SANDBOX")) << e.what();
    EXPECT_TRUE(contains(e.what(), "open_file")) << e.what();
  }
}

}  // namespace
}  // namespace lblcheck::reliability
