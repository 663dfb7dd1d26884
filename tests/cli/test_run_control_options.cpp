// --threads registered once, with the one limit of core/run_control.h, and
// RunControl's own queries.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <string>
#include <vector>

#include "cli/run_control_options.h"

namespace lblcheck::cli {
namespace {

int parse_threads(ZeroThreads zero, const std::string& value) {
  CLI::App app{"test"};
  int threads = -7;
  add_threads_option(app, threads, zero);
  std::vector<std::string> args{value, "--threads"};  // CLI11 takes them last first
  app.parse(args);
  return threads;
}

TEST(RunControlOptions, ThreadsTakesZeroToTheOneLimit) {
  EXPECT_EQ(parse_threads(ZeroThreads::kOnePerCore, "0"), 0);
  EXPECT_EQ(parse_threads(ZeroThreads::kOnePerCore, "3"), 3);
  EXPECT_EQ(parse_threads(ZeroThreads::kOnePerCore, std::to_string(kMaxThreads)), kMaxThreads);
  EXPECT_THROW(parse_threads(ZeroThreads::kOnePerCore, std::to_string(kMaxThreads + 1)),
               CLI::ValidationError);
  EXPECT_THROW(parse_threads(ZeroThreads::kOnePerCore, "-1"), CLI::ValidationError);
}

TEST(RunControlOptions, WhereZeroIsRefusedTheRangeStartsAtOne) {
  EXPECT_EQ(parse_threads(ZeroThreads::kRefused, "1"), 1);
  EXPECT_THROW(parse_threads(ZeroThreads::kRefused, "0"), CLI::ValidationError);
  EXPECT_THROW(parse_threads(ZeroThreads::kRefused, std::to_string(kMaxThreads + 1)),
               CLI::ValidationError);
}

TEST(RunControlOptions, TheErrorNamesTheFlag) {
  try {
    parse_threads(ZeroThreads::kOnePerCore, "5000");
    FAIL() << "accepted 5000 threads";
  } catch (const CLI::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("--threads"), std::string::npos) << e.what();
  }
}

TEST(RunControlOptions, LeftOutThreadsMeansOnePerCoreAndTheHelpSaysSo) {
  CLI::App app{"test"};
  RunControl control;
  control.threads = 5;
  add_run_control_options(app, control);
  EXPECT_EQ(control.threads, 0);
  std::vector<std::string> none;
  app.parse(none);
  EXPECT_EQ(control.threads, 0);
  EXPECT_GE(control.thread_count(), 1);
  const std::string help = app.help();
  EXPECT_NE(help.find("0 (one per hardware thread) .. " + std::to_string(kMaxThreads)),
            std::string::npos)
      << help;
}

TEST(RunControl, StopAndProgressAreOptional) {
  RunControl control;
  EXPECT_FALSE(control.stop_requested());
  control.progress("nobody listens");  // no callback: nothing happens
  std::atomic<bool> stop{false};
  control.stop = &stop;
  EXPECT_FALSE(control.stop_requested());
  stop = true;
  EXPECT_TRUE(control.stop_requested());
  std::vector<std::string> lines;
  control.on_progress = [&](const std::string& line) { lines.push_back(line); };
  control.progress("half way");
  EXPECT_EQ(lines, std::vector<std::string>{"half way"});
  control.threads = 3;
  EXPECT_EQ(control.thread_count(), 3);
}

TEST(RunControl, AnInterruptibleRunTurnsCtrlCIntoTheStopFlag) {
  RunControl control;
  {
    const InterruptibleRun run(control);
    ASSERT_NE(control.stop, nullptr);
    EXPECT_FALSE(control.stop_requested());
    std::raise(SIGINT);
    EXPECT_TRUE(control.stop_requested());
  }
  EXPECT_EQ(control.stop, nullptr);  // the flag does not outlive the run
}

}  // namespace
}  // namespace lblcheck::cli
