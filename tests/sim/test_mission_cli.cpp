// `lblcheck mission` end to end: the three output files, the exact CSV
// header, the exit codes, and an interrupted mission that keeps its outputs.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "reports/json_io.h"
#include "tests/sim/hil_test_support.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  return lblcheck::test_support::run_cli(args).exit_code;
}

fs::path fresh_dir(const std::string& name) {
  return lblcheck::test_support::fresh_scratch_dir("mission_" + name);
}

// The header is the first line (no comment lines before it).
std::string first_data_line(const fs::path& csv, std::string* header) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  *header = line;
  std::getline(in, line);
  return line;
}

TEST(MissionCli, PaperLikeWritesOutputsAndExitsOneForTheCentralHole) {
  const fs::path d = fresh_dir("paperlike");
  EXPECT_EQ(run("mission --estimator builtin:paper-like -o " + d.string()), 1);
  std::string header;
  first_data_line(d / "pings.csv", &header);
  EXPECT_EQ(header,
            "t_s,true_x_m,true_y_m,fix_valid,fix_x_m,fix_y_m,twtt_1_s,twtt_2_s,twtt_3_s,twtt_4_s,"
            "fix_kind");
  const nlohmann::json s = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_LT(s["fixes"].get<int>(), s["pings"].get<int>());
  ASSERT_EQ(s["missing_fix_intervals"].size(), 1u);
  EXPECT_NEAR(s["missing_fix_intervals"][0]["start_x_m"].get<double>(), 50.0, 1.0);
  for (const char* figure : {"trajectory.png", "error.png", "error_cdf.png"})
    EXPECT_GT(fs::file_size(d / figure), 1000u) << figure;
}

TEST(MissionCli, ReferenceExitsZero) {
  const fs::path d = fresh_dir("reference");
  EXPECT_EQ(run("mission --estimator builtin:reference --max-duration-s 60 -o " + d.string()), 0);
  const nlohmann::json s = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_EQ(s["fixes"].get<int>(), 31);
  EXPECT_DOUBLE_EQ(s["fix_rate"].get<double>(), 1.0);
}

TEST(MissionCli, CtrlCStopsARealtimeMissionAndKeepsEveryOutput) {
  const fs::path d = fresh_dir("sigint");
  const pid_t pid = lblcheck::test_support::spawn_cli(
      {"mission", "--realtime", "--estimator", "builtin:reference", "-o", d.string()},
      d.string() + ".log");
  ASSERT_GT(pid, 0);
  // Interrupt once two pings (t = 0 and 2 s) are streamed: the handler is in
  // place by then, whatever the machine's load.
  for (int i = 0; i < 3000 && lblcheck::test_support::csv_data_rows(d / "pings.csv") < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGINT);
  EXPECT_EQ(lblcheck::test_support::wait_cli(pid), 1) << "SIGINT is handled: exit 1, not killed";
  const nlohmann::json s = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_FALSE(s["complete"].get<bool>());
  EXPECT_EQ(s["stop_reason"], "interrupted");
  EXPECT_GE(s["pings"].get<int>(), 2);
  EXPECT_EQ(lblcheck::test_support::csv_data_rows(d / "pings.csv"), s["pings"].get<int>());
  EXPECT_GT(fs::file_size(d / "trajectory.png"), 1000u);
}

TEST(MissionCli, BadInputExitsTwo) {
  const fs::path d = fresh_dir("bad");
  EXPECT_EQ(run("mission --loop sideways -o " + d.string()), 2);
  EXPECT_EQ(run("mission --times nonsense -o " + d.string()), 2);
  EXPECT_EQ(run("mission --step-s -1 -o " + d.string()), 2);
}

}  // namespace
