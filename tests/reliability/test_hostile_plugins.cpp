// Hostile plugins outside fix(): a crash or a hang in reset() is the next
// fix's CRASH or TIMEOUT (never a silent restart that passes every cell),
// bounded by the fix deadline; processes a plugin forks end with the run;
// a host that dies while a forked process holds its pipe is a CRASH at
// once; a plugin printing at load time does not break the handshake.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "lblcheck/conformance/cases.h"
#include "lblcheck_test_plugins.h"
#include "tests/reliability/fault_log.h"
#include "tests/reliability/process_probe.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/text_file.h"
#include "tests/transport/transport_test_support.h"

namespace lblcheck::reliability {
namespace {

namespace fs = std::filesystem;
using conformance::exact_ping;
using conformance::standard_config;
using transport_test::options_with_timeout;

using test_support::contains;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::unique_ptr<EstimatorClient> open_configured(const std::string& plugin,
                                                 const EstimatorOptions& options) {
  auto client = open_estimator(plugin, options);
  client->configure(standard_config());
  return client;
}

TEST(HostilePlugins, CrashInResetIsTheNextFixsCrashEveryTime) {
  tried(Fault::kPlugin);
  auto client = open_configured(test_plugins::kCrashInReset, options_with_timeout(5.0));
  const Ping ping = exact_ping(standard_config(), Vec3(40, 60, 10));
  for (int cell = 0; cell < 3; ++cell) {
    client->reset();
    const FixOutcome out = client->fix(ping);
    EXPECT_EQ(out.kind, FixKind::kCrash) << "cell " << cell << ": " << out.reason;
    EXPECT_TRUE(contains(out.reason, "reset()")) << out.reason;
#ifndef LBLCHECK_SANITIZED_BUILD
    EXPECT_TRUE(contains(out.reason, "SIGSEGV")) << out.reason;
#endif
  }
  // Without a reset in between, the restarted estimator fixes as it should.
  const FixOutcome after = client->fix(ping);
  EXPECT_EQ(after.kind, FixKind::kOk) << after.reason;
}

TEST(HostilePlugins, HangInResetCostsOneFixDeadlineAndIsATimeout) {
  tried(Fault::kPlugin);
  auto client = open_configured(test_plugins::kHangInReset, options_with_timeout(0.3));
  const auto t0 = std::chrono::steady_clock::now();
  client->reset();
  const FixOutcome out = client->fix(exact_ping(standard_config(), Vec3(40, 60, 10)));
  const double elapsed_s = seconds_since(t0);
  EXPECT_EQ(out.kind, FixKind::kTimeout) << out.reason;
  EXPECT_TRUE(contains(out.reason, "reset() did not answer within 0.3 s")) << out.reason;
  EXPECT_LT(elapsed_s, 3.0) << "one 0.3 s deadline, not the 10 s setup deadline";
}

TEST(HostilePlugins, ASweepOfAPluginThatCrashesInResetHasNoPassingCell) {
  tried(Fault::kPlugin);
  const fs::path dir = test_support::fresh_scratch_dir("reset_crash_sweep");
  const test_support::RunResult r =
      test_support::run_cli(std::string("sweep --estimator ") + test_plugins::kCrashInReset +
                                " --spacing-m 25 --refine-levels 0 -o " + dir.string(),
                            true);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  std::ifstream cells(dir / "cells.csv");
  std::string line;
  std::getline(cells, line);  // header
  int rows = 0;
  while (std::getline(cells, line)) {
    ++rows;
    EXPECT_TRUE(contains(line, "CRASH")) << line;
    EXPECT_FALSE(contains(line, "PASS")) << line;
  }
  EXPECT_GT(rows, 0);
}

// fork_and_linger's options: its child's pid in DIR/child.pid (DIR created).
EstimatorOptions linger_options(const fs::path& dir, bool detach) {
  fs::create_directories(dir);
  EstimatorOptions options = options_with_timeout(5.0);
  options.options["pid_file"] = (dir / "child.pid").string();
  if (detach) options.options["detach"] = "1";
  return options;
}

TEST(HostilePlugins, ForkedProcessesEndWithTheirHost) {
  tried(Fault::kPlugin);
  const fs::path dir = test_support::fresh_scratch_dir("fork_linger");
  const EstimatorOptions options = linger_options(dir, false);
  pid_t child = -1;
  {
    auto client = open_configured(test_plugins::kForkAndLinger, options);
    EXPECT_EQ(client->fix(exact_ping(standard_config(), Vec3(40, 60, 10))).kind, FixKind::kOk);
    child = read_pid_file((dir / "child.pid").string(), 5.0);
    ASSERT_GT(child, 0);
    EXPECT_TRUE(process_running(child));
  }
  EXPECT_TRUE(ends_within(child, 5.0)) << "the plugin's child " << child << " outlived the run";
  EXPECT_TRUE(transport_test::no_children_left());
}

TEST(HostilePlugins, AForkedProcessCannotLeaveTheGroupByDaemonizing) {
  tried(Fault::kPlugin);
  const fs::path dir = test_support::fresh_scratch_dir("fork_setsid");
  const EstimatorOptions options = linger_options(dir, true);
  pid_t child = -1;
  {
    auto client = open_estimator(test_plugins::kForkAndLinger, options);
    std::string outcome;
    // setsid() in the child is denied and ends the host as a violation, seen
    // while create() answers or at a fix soon after (the child runs on its own).
    try {
      client->configure(standard_config());
      for (int i = 0; i < 100 && !contains(outcome, "SANDBOX_VIOLATION"); ++i) {
        outcome = client->fix(exact_ping(standard_config(), Vec3(40, 60, 10))).reason;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    } catch (const SetupError& e) {
      outcome = e.what();
    }
    EXPECT_TRUE(contains(outcome, "SANDBOX_VIOLATION")) << outcome;
    child = read_pid_file((dir / "child.pid").string(), 5.0);
  }
  ASSERT_GT(child, 0);
  EXPECT_TRUE(ends_within(child, 5.0)) << "the daemonized child " << child << " escaped";
}

TEST(HostilePlugins, HostDyingWhileItsForkHoldsThePipeIsACrashAtOnce) {
  tried(Fault::kPlugin);
  auto client = open_configured(test_plugins::kForkThenCrash, options_with_timeout(20.0));
  const auto t0 = std::chrono::steady_clock::now();
  const FixOutcome out = client->fix(exact_ping(standard_config(), Vec3(40, 60, 10)));
  EXPECT_EQ(out.kind, FixKind::kCrash) << out.reason;
  EXPECT_LT(seconds_since(t0), 10.0) << "a crash, not the 20 s deadline";
  client = nullptr;
  EXPECT_TRUE(transport_test::no_children_left());
}

TEST(HostilePlugins, PrintingAtLoadTimeDoesNotBreakTheHandshake) {
  tried(Fault::kPlugin);
  auto client = open_configured(test_plugins::kPrintAtLoad, options_with_timeout(5.0));
  const FixOutcome out = client->fix(exact_ping(standard_config(), Vec3(40, 60, 10)));
  EXPECT_EQ(out.kind, FixKind::kOk) << out.reason;
  EXPECT_NEAR((position_or_nan(out) - Vec3(40, 60, 10)).norm(), 0.0, 1e-6);
}

TEST(HostilePlugins, TheHostAndItsForksEndWhenTheHarnessIsKilled) {
  tried(Fault::kInterruption);
  const fs::path dir = test_support::fresh_scratch_dir("harness_killed");
  fs::create_directories(dir);
  // The plugin forks in create(); the sweep then runs long enough to be killed.
  const pid_t harness = test_support::spawn_cli(
      {"sweep", "--estimator", test_plugins::kForkAndLinger, "--estimator-opt",
       "pid_file=" + (dir / "child.pid").string(), "--spacing-m", "0.5", "--refine-levels", "0",
       "-o", (dir / "out").string()},
      (dir / "log.txt").string());
  ASSERT_GT(harness, 0);
  const pid_t child = read_pid_file((dir / "child.pid").string(), 30.0);
  ASSERT_GT(child, 0);
  ASSERT_TRUE(process_running(child));
  kill(harness, SIGKILL);
  test_support::wait_cli(harness);
  EXPECT_TRUE(ends_within(child, 5.0)) << "the plugin's child outlived the killed harness";
}

}  // namespace
}  // namespace lblcheck::reliability
