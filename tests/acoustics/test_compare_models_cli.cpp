// `lblcheck compare-models` end to end: the files it writes and its exit
// codes for bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  const std::string cmd = std::string(LBLCHECK_CLI) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("lblcheck_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in && magic[1] == 'P' && magic[2] == 'N' && magic[3] == 'G';
}

TEST(CompareModelsCli, WritesTheTableAndBothFigures) {
  const fs::path dir = fresh_dir("compare_models");
  ASSERT_EQ(run("compare-models --scenario paper --threads 2 -o " + dir.string()), 0);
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
  EXPECT_EQ(run("compare-models --scenario paper --fan hexagonal -o " + dir.string()), 2);
  EXPECT_EQ(run("compare-models --scenario paper --threads 0 -o " + dir.string()), 2);
  EXPECT_EQ(run("compare-models --scenario paper --weights fancy -o " + dir.string()), 2);
  EXPECT_EQ(run("compare-models --scenario no/such/file.yaml -o " + dir.string()), 2);
  EXPECT_EQ(run("compare-models --scenario paper"), 2);  // -o is required
  EXPECT_FALSE(fs::exists(dir / "model_std.csv"));
  fs::remove_all(dir);
}

}  // namespace
