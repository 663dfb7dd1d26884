// End-to-end: `lblcheck sweep` and `lblcheck replay` as a user runs them:
// exit codes, the report folder, reproducers that fail until the estimator
// is fixed, resume after SIGINT, and the page rendered by headless Chromium.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "lblcheck_test_plugins.h"
#include "reports/json_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = lblcheck::test_support::fresh_scratch_dir("sweep_cli_" + name);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using lblcheck::test_support::run_cli;
using lblcheck::test_support::RunResult;

// Runs the CLI with stdout and stderr captured together.
RunResult lblcheck(const std::string& args) {
  return run_cli(args, true);
}

TEST(SweepCli, DefaultSweepShowsThePaperHoleAndExitsOne) {
  const fs::path dir = temp_dir("paper");
  const RunResult sweep =
      lblcheck("sweep --spacing-m 5 --refine-levels 1 -o " + (dir / "out").string());
  ASSERT_EQ(sweep.exit_code, 1) << sweep.output;
  const auto regions = lblcheck::reports::read_json(dir / "out/regions.json");
  ASSERT_FALSE(regions.empty());
  EXPECT_EQ(regions[0]["attribution"], "ESTIMATOR_DEFECT");
  const auto b = regions[0]["bbox_m"].get<std::vector<double>>();
  EXPECT_TRUE(b[0] <= 50 && 50 <= b[2] && b[1] <= 50 && 50 <= b[3]);
  EXPECT_NE(sweep.output.find("R1 ESTIMATOR_DEFECT"), std::string::npos) << sweep.output;

  // The reproducer fails with the defective estimator and passes once fixed.
  const std::string repro = (dir / "out/reproducers/R1.yaml").string();
  const RunResult r1 = lblcheck("replay " + repro + " --estimator builtin:paper-like");
  EXPECT_EQ(r1.exit_code, 1) << r1.output;
  EXPECT_NE(r1.output.find("NO_FIX"), std::string::npos) << r1.output;
  const RunResult r2 = lblcheck("replay " + repro);  // the file's own spec
  EXPECT_EQ(r2.exit_code, 1) << r2.output;
  const RunResult r3 = lblcheck("replay " + repro + " --estimator builtin:reference");
  EXPECT_EQ(r3.exit_code, 0) << r3.output;
  const RunResult r4 = lblcheck("replay " + repro +
                                " --estimator builtin:paper-like --estimator-opt "
                                "stall_threshold_m=0");
  EXPECT_EQ(r4.exit_code, 0) << r4.output;
  fs::remove_all(dir);
}

TEST(SweepCli, ReferenceSweepExitsZero) {
  const fs::path dir = temp_dir("ref");
  const RunResult r =
      lblcheck("sweep --estimator builtin:reference --spacing-m 10 -o " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto summary = lblcheck::reports::read_json(dir / "summary.json");
  EXPECT_EQ(summary["failing_cells"], 0);
  EXPECT_EQ(summary["cells"], 100);
  // What the estimator declared is reported with its results.
  EXPECT_EQ(summary["capabilities"],
            "stateless, uses prior, covariance, solves without depth, flags, up to 16 beacons");
  fs::remove_all(dir);
}

TEST(SweepCli, BadInputExitsTwo) {
  const fs::path dir = temp_dir("bad");
  const RunResult l1 = lblcheck("sweep --times sonar -o " + dir.string());
  EXPECT_EQ(l1.exit_code, 2) << l1.output;
  EXPECT_NE(l1.output.find("sonar"), std::string::npos) << l1.output;
  for (const std::string& args :
       {"sweep --times table:" + (dir / "missing.csv").string() + " -o " + dir.string(),
        "sweep --area 1,2,3 -o " + dir.string(), "sweep --spacing-m -1 -o " + dir.string(),
        "sweep --estimator builtin:nonesuch -o " + dir.string(),
        "replay " + (dir / "missing.yaml").string(),
        // a scenario without pings
        std::string("replay scenarios/paper.yaml --estimator builtin:reference")}) {
    const RunResult r = lblcheck(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  }
  fs::remove_all(dir);
}

TEST(SweepCli, APriorOffsetExposesAnEstimatorThatTrustsItsPrior) {
  // prior_picks_root fixes right without a prior; with one 150 m south, past
  // the baseline of beacons 1 and 2, it takes the mirrored root everywhere.
  const fs::path dir = temp_dir("prior");
  const std::string plugin = lblcheck::test_plugins::kPriorPicksRoot;
  const std::string common = "sweep --estimator " + plugin + " --spacing-m 10 --refine-levels 0";
  const RunResult plain = lblcheck(common + " -o " + (dir / "plain").string());
  EXPECT_EQ(plain.exit_code, 0) << plain.output;
  const RunResult prior =
      lblcheck(common + " --prior-offset-m 0,-150 -o " + (dir / "prior").string());
  ASSERT_EQ(prior.exit_code, 1) << prior.output;
  const auto regions = lblcheck::reports::read_json(dir / "prior/regions.json");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0]["attribution"], "ESTIMATOR_DEFECT");
  // The reproducer carries the prior, so replay fails the same way.
  const std::string repro = (dir / "prior/reproducers/R1.yaml").string();
  EXPECT_NE(slurp(repro).find("prior_m"), std::string::npos);
  EXPECT_EQ(lblcheck("replay " + repro + " --estimator " + plugin).exit_code, 1);
  EXPECT_EQ(lblcheck("replay " + repro + " --estimator builtin:reference").exit_code, 0);
  EXPECT_EQ(lblcheck(common + " --prior-offset-m 1 -o " + (dir / "bad").string()).exit_code, 2);
  EXPECT_EQ(lblcheck(common + " --ping-time-s -5 -o " + (dir / "bad").string()).exit_code, 2);
}

TEST(SweepCli, StoppedSweepResumesToTheSameCellsCsv) {
  const fs::path dir = temp_dir("hook");
  const std::string common = "sweep --spacing-m 4 --refine-levels 2 -o ";
  const RunResult whole = lblcheck(common + (dir / "whole").string() + " --threads 2");
  ASSERT_EQ(whole.exit_code, 1) << whole.output;
  // 625 base cells: stop inside the base level, then resume on one thread.
  const RunResult stopped =
      lblcheck(common + (dir / "part").string() + " --threads 2 --stop-after-cells 500");
  EXPECT_EQ(stopped.exit_code, 1) << stopped.output;
  EXPECT_NE(stopped.output.find("--resume"), std::string::npos) << stopped.output;
  EXPECT_FALSE(fs::exists(dir / "part/cells.csv"));
  const RunResult resumed = lblcheck(common + (dir / "part").string() + " --resume --threads 1");
  EXPECT_EQ(resumed.exit_code, 1) << resumed.output;
  EXPECT_EQ(slurp(dir / "part/cells.csv"), slurp(dir / "whole/cells.csv"));
  EXPECT_EQ(slurp(dir / "part/regions.json"), slurp(dir / "whole/regions.json"));
  fs::remove_all(dir);
}

TEST(SweepCli, SigintMidwayThenResumeGivesTheSameCellsCsv) {
  const fs::path dir = temp_dir("sigint");
  const std::string cli = LBLCHECK_CLI;
  const std::string out = (dir / "part").string();
  std::vector<std::string> args = {cli,           "sweep", "--estimator", "builtin:reference",
                                   "--spacing-m", "0.5",   "-o",          out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (dir / "spawn.log").string();
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, cli.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  // Interrupt only once the sweep streams cells: its SIGINT handler is
  // installed before cells.partial is created, so a slow start (a loaded CI
  // machine, a sanitizer build) cannot turn this into a test of start-up.
  const fs::path partial = dir / "part" / "cells.partial";
  for (int i = 0; i < 3000; ++i) {
    std::error_code ec;
    const auto bytes = fs::file_size(partial, ec);
    if (!ec && bytes > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "SIGINT must be handled, not kill the sweep";
  const bool interrupted = !fs::exists(dir / "part/cells.csv");
  if (interrupted) {
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_NE(slurp(dir / "spawn.log").find("--resume"), std::string::npos);
  }
  const RunResult resumed =
      lblcheck("sweep --estimator builtin:reference --spacing-m 0.5 --resume -o " + out);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  const RunResult whole = lblcheck("sweep --estimator builtin:reference --spacing-m 0.5 -o " +
                                   (dir / "whole").string());
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_EQ(slurp(dir / "part/cells.csv"), slurp(dir / "whole/cells.csv"));
  fs::remove_all(dir);
}

}  // namespace
