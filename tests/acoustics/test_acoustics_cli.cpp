// `lblcheck arrivals | signal | trigger-bound` through the built binary, on
// the built-in paper scenario: output formats, numbers and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

using lblcheck::test_support::run_cli;
using lblcheck::test_support::RunResult;

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::vector<std::string> fields;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      fields.push_back(cell);
    }
    rows.push_back(fields);
  }
  return rows;
}

TEST(OracleCli, ArrivalsOnThePaperScenarioPrintsSortedCsv) {
  const RunResult r = run_cli("arrivals --scenario paper --source 0,0,10 --receiver 43.4,0,10");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = csv_rows(r.output);
  ASSERT_EQ(rows.size(), 22u);  // header + direct + 2 x 10 bounces (max_bounces: 10)
  EXPECT_EQ(rows[0], (std::vector<std::string>{"index", "time_s", "path_m", "amplitude",
                                               "surface_bounces", "bottom_bounces"}));
  double previous_s = 0.0;
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 6u);
    EXPECT_EQ(std::stoi(rows[i][0]), static_cast<int>(i - 1));
    const double t = std::stod(rows[i][1]);
    EXPECT_GE(t, previous_s);
    previous_s = t;
    EXPECT_NEAR(t, std::stod(rows[i][2]) / 1535.0, 1e-15);
  }
  EXPECT_NEAR(std::stod(rows[1][1]), 0.0282, 1e-4);  // the paper's direct arrival
  EXPECT_EQ(rows[1][4] + rows[1][5], "00");
}

TEST(OracleCli, ArrivalsBadInputExitsTwo) {
  EXPECT_EQ(run_cli("arrivals --scenario paper --source 0,0,10 --receiver 0,0,10").exit_code, 2);
  EXPECT_EQ(run_cli("arrivals --scenario paper --source 0,0,25 --receiver 9,0,10").exit_code, 2);
  EXPECT_EQ(run_cli("arrivals --scenario paper --source 0,nan,5 --receiver 9,0,10").exit_code, 2);
  EXPECT_EQ(run_cli("arrivals --scenario paper --source 0,0 --receiver 9,0,10").exit_code, 2);
  const RunResult r = run_cli("arrivals --scenario paper --source 1,1,1 --receiver 1,1,1", true);
  EXPECT_NE(r.output.find("coincide"), std::string::npos) << r.output;
}

TEST(OracleCli, TriggerBoundPrintsThePaperValueAndTheScenarioBound) {
  const RunResult r = run_cli("trigger-bound --r-max 150 --scenario paper");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("r_max_m=150 trigger_level_bound=0.00666667"), std::string::npos)
      << r.output;
  // The paper scenario's farthest grid point: (95, 93.75) from beacon (0, 0), 133.47 m.
  const double r_max_m = std::hypot(95.0, 93.75);
  EXPECT_NE(r.output.find("trigger_level_bound=" + std::to_string(1.0 / r_max_m).substr(0, 7)),
            std::string::npos)
      << r.output;
  EXPECT_EQ(run_cli("trigger-bound").exit_code, 2);
  EXPECT_EQ(run_cli("trigger-bound --r-max 0").exit_code, 2);
}

TEST(OracleCli, SignalWritesCsvAndPngAndPrintsReplies) {
  const auto dir = lblcheck::test_support::fresh_scratch_dir("oracle_cli_signal");
  const RunResult r = run_cli("signal --scenario paper --source 0,0,10 --receiver 43.4,0,10 -o '" +
                              dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto replies = csv_rows(r.output);
  ASSERT_EQ(replies.size(), 4u);  // header + the paper's three trigger levels
  EXPECT_EQ(replies[1][2], "direct");
  std::ifstream csv(dir / "signal.csv");
  std::stringstream text;
  text << csv.rdbuf();
  const auto rows = csv_rows(text.str());
  ASSERT_GT(rows.size(), 1000u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"time_s", "voltage"}));
  double peak = 0.0;
  for (size_t i = 1; i < rows.size(); ++i) {
    peak = std::max(peak, std::abs(std::stod(rows[i][1])));
  }
  EXPECT_GT(peak, 1.0 / 43.4 * 0.99);  // at least the direct arrival's amplitude
  std::ifstream png(dir / "signal.png", std::ios::binary);
  std::array<char, 8> magic{};
  png.read(magic.data(), magic.size());
  EXPECT_EQ(std::string(magic.data() + 1, 3), "PNG");
  std::filesystem::remove_all(dir);
}

}  // namespace
