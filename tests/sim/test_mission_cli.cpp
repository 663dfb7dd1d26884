// `lblcheck mission` end to end: the three output files, the exact CSV
// header, the exit codes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "reports/json_io.h"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  const int rc =
      std::system((std::string(LBLCHECK_CLI) + " " + args + " > /dev/null 2>&1").c_str());
  return WEXITSTATUS(rc);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("lblcheck_test_mission_" + name);
  fs::remove_all(d);
  return d;
}

std::string first_data_line(const fs::path& csv, std::string* header) {
  std::ifstream in(csv);
  std::string line;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
  }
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
  EXPECT_GT(fs::file_size(d / "trajectory.png"), 1000u);
}

TEST(MissionCli, ReferenceExitsZero) {
  const fs::path d = fresh_dir("reference");
  EXPECT_EQ(run("mission --estimator builtin:reference --max-duration-s 60 -o " + d.string()), 0);
  const nlohmann::json s = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_EQ(s["fixes"].get<int>(), 31);
  EXPECT_DOUBLE_EQ(s["fix_rate"].get<double>(), 1.0);
}

TEST(MissionCli, BadInputExitsTwo) {
  const fs::path d = fresh_dir("bad");
  EXPECT_EQ(run("mission --loop sideways -o " + d.string()), 2);
  EXPECT_EQ(run("mission --times nonsense -o " + d.string()), 2);
  EXPECT_EQ(run("mission --step-s -1 -o " + d.string()), 2);
}

}  // namespace
