// `lblcheck compare-models` end to end: the files it writes and its exit
// codes for bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;

using lblcheck::test_support::run_cli;
using lblcheck::test_support::RunResult;

// Bad input: exit 2 and a message that names `culprit` (an option or a file).
void expect_bad_input(const std::string& args, const std::string& culprit) {
  const RunResult r = run_cli(args, true);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(culprit), std::string::npos) << args << "\n" << r.output;
}

fs::path fresh_dir(const std::string& name) {
  return lblcheck::test_support::fresh_scratch_dir(name);
}

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in && magic[1] == 'P' && magic[2] == 'N' && magic[3] == 'G';
}

TEST(CompareModelsCli, WritesTheTableAndBothFigures) {
  const fs::path dir = fresh_dir("compare_models");
  const RunResult r = run_cli("compare-models --scenario paper --threads 2 -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("320 receiver-beacon pairs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("largest std_rel"), std::string::npos) << r.output;
  std::ifstream csv(dir / "model_std.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "receiver,beacon,x_m,y_m,range_m,std,std_rel");
  int rows = 0;
  double worst = 0.0;
  while (std::getline(csv, line)) {
    ++rows;
    worst = std::max(worst, std::stod(line.substr(line.rfind(',') + 1)));
  }
  EXPECT_EQ(rows, 80 * 4);
  EXPECT_LT(worst, 1e-9);
  EXPECT_TRUE(is_png(dir / "model_std.png"));
  EXPECT_TRUE(is_png(dir / "model_std_map.png"));
  fs::remove_all(dir);
}

TEST(CompareModelsCli, BadInputExitsWithTwo) {
  const fs::path dir = fresh_dir("compare_models_bad");
  expect_bad_input("compare-models --scenario paper --fan hexagonal -o " + dir.string(),
                   "hexagonal");
  expect_bad_input("compare-models --scenario paper --threads 0 -o " + dir.string(), "--threads");
  expect_bad_input("compare-models --scenario paper --weights fancy -o " + dir.string(), "fancy");
  expect_bad_input("compare-models --scenario no/such/file.yaml -o " + dir.string(),
                   "no/such/file.yaml");
  expect_bad_input("compare-models --scenario paper", "--output");  // -o is required
  EXPECT_FALSE(fs::exists(dir / "model_std.csv"));
  EXPECT_FALSE(fs::exists(dir)) << "bad input must be rejected before anything is written";
  fs::remove_all(dir);
}

}  // namespace
