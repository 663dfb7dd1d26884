// `--times arr:...` through the binary: a sweep, a table and a mission on the
// paper's water with Bellhop arrivals written from the image method's closed
// form, the sweep's cells the same as with `--times image`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/replies/image_arr_text.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
using lblcheck::test_support::run_cli;

fs::path scratch(const std::string& name) {
  const fs::path dir = lblcheck::test_support::fresh_scratch_dir("bellhop_arr_cli_" + name);
  fs::create_directories(dir);
  return dir;
}

// The paper's water (scenarios/paper.yaml): 20 m, 1535 m/s, pressure-release
// surface, rigid bottom, 12 kHz, beacons and receivers at 10 m.
fs::path paper_arrivals(const fs::path& dir) {
  lblcheck::test_support::ImageWater w;
  w.c_mps = 1535.0;
  const fs::path file = dir / "paper.arr";
  std::ofstream(file) << lblcheck::test_support::image_arr_text(w, {10.0}, {10.0},
                                                                {0.01, 5, 10, 20, 40, 80, 150});
  return file;
}

std::vector<std::vector<std::string>> rows(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    for (std::string f; std::getline(l, f, ',');) fields.push_back(f);
    out.push_back(fields);
  }
  return out;
}

TEST(BellhopArrivalsCli, SweepWithArrivalsMatchesTheImageSweep) {
  const fs::path dir = scratch("sweep");
  const fs::path arr = paper_arrivals(dir);
  const std::string common =
      "sweep --estimator builtin:reference --spacing-m 10 --refine-levels 0 --trigger-v 0.013 ";
  const auto a =
      run_cli(common + "--times arr:" + arr.string() + " -o " + (dir / "arr").string(), true);
  const auto i = run_cli(common + "--times image -o " + (dir / "image").string(), true);
  ASSERT_LE(a.exit_code, 1) << a.output;
  ASSERT_EQ(a.exit_code, i.exit_code) << a.output << i.output;
  const auto got = rows(lblcheck::test_support::read_text(dir / "arr/cells.csv"));
  const auto want = rows(lblcheck::test_support::read_text(dir / "image/cells.csv"));
  ASSERT_GT(got.size(), 100u);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t r = 0; r < got.size(); ++r) {
    ASSERT_EQ(got[r].size(), want[r].size()) << "row " << r;
    for (std::size_t c = 0; c < got[r].size(); ++c) {
      if (got[r][c] == want[r][c]) continue;
      // Numbers may differ in their last digits (the arrivals are summed in
      // another order); words may not.
      char* end = nullptr;
      const double g = std::strtod(got[r][c].c_str(), &end);
      ASSERT_TRUE(end != got[r][c].c_str() && *end == '\0')
          << "row " << r << " column " << c << ": " << got[r][c] << " vs " << want[r][c];
      EXPECT_NEAR(g, std::strtod(want[r][c].c_str(), nullptr), 1e-6)
          << "row " << r << " column " << c;
    }
  }
}

TEST(BellhopArrivalsCli, TableAndMissionTakeArrivals) {
  const fs::path dir = scratch("table_mission");
  const fs::path arr = paper_arrivals(dir);
  const auto table = run_cli("table --times arr:" + arr.string() +
                                 " --trigger-v 0.005 --spacing-m 10 -o " + (dir / "t.csv").string(),
                             true);
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_NE(table.output.find("model arr:"), std::string::npos) << table.output;
  EXPECT_NE(lblcheck::test_support::read_text(dir / "t.csv").find("direct"), std::string::npos);
  const auto mission = run_cli(
      "mission --estimator builtin:reference --max-duration-s 20 --times arr:" + arr.string() +
          " -o " + (dir / "m").string(),
      true);
  ASSERT_EQ(mission.exit_code, 0) << mission.output;
  EXPECT_TRUE(fs::exists(dir / "m/pings.csv")) << mission.output;
}

TEST(BellhopArrivalsCli, BadArrivalsAreBadInput) {
  const fs::path dir = scratch("bad");
  std::ofstream(dir / "three.arr") << "'3D'\n12000\n";
  const auto bad = run_cli(
      "sweep --times arr:" + (dir / "three.arr").string() + " -o " + (dir / "out").string(), true);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("three.arr:1"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("3-D"), std::string::npos) << bad.output;
  const auto missing = run_cli(
      "sweep --times arr:" + (dir / "none.arr").string() + " -o " + (dir / "out2").string(), true);
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("does not exist"), std::string::npos) << missing.output;
  for (const char* command : {"sweep", "table", "mission"}) {
    const auto help = run_cli(std::string(command) + " --help", true);
    EXPECT_NE(help.output.find("arr:FILE.arr"), std::string::npos) << command;
  }
}

}  // namespace
