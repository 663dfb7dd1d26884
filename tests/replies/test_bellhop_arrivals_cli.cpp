// `--times arr:...` through the binary: a sweep, a table and a mission on the
// paper's water with Bellhop arrivals written from the image method's closed
// form, the sweep's cells the same as with `--times image`; and
// `export-bellhop`'s files, for a flat site and for a sloping one.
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

TEST(ExportBellhopCli, AFlatSiteForBellhopASlopingOneForBellhop3d) {
  const fs::path dir = scratch("export");
  const auto flat = run_cli("export-bellhop --beacon B1 -o " + (dir / "flat").string(), true);
  ASSERT_EQ(flat.exit_code, 0) << flat.output;
  EXPECT_TRUE(fs::exists(dir / "flat" / "lblcheck_B1.env"));
  EXPECT_FALSE(fs::exists(dir / "flat" / "lblcheck_B1.bty")) << "a flat bottom needs none";
  const auto flat_rows = rows(lblcheck::test_support::read_text(dir / "flat" / "receivers.csv"));
  ASSERT_FALSE(flat_rows.empty());
  EXPECT_EQ(flat_rows[0], (std::vector<std::string>{"index", "x_m", "y_m", "range_km"}));
  EXPECT_NE(flat.output.find("bellhop.exe"), std::string::npos) << flat.output;

  const auto sloping = run_cli(
      "export-bellhop --scenario scenarios/examples/sloping_thermocline.yaml --beacon B3 -o " +
          (dir / "sloping").string(),
      true);
  ASSERT_EQ(sloping.exit_code, 0) << sloping.output;
  EXPECT_NE(sloping.output.find("bellhop3d.exe"), std::string::npos) << sloping.output;
  const std::string env = lblcheck::test_support::read_text(dir / "sloping" / "lblcheck_B3.env");
  const std::string bty = lblcheck::test_support::read_text(dir / "sloping" / "lblcheck_B3.bty");
  EXPECT_NE(env.find("'R~' 0.0"), std::string::npos) << env;
  EXPECT_EQ(bty.rfind("'R'", 0), 0u) << bty;
  const auto sloping_rows =
      rows(lblcheck::test_support::read_text(dir / "sloping" / "receivers.csv"));
  ASSERT_EQ(sloping_rows.size(), 81u) << "a header and the 10 x 8 grid";
  EXPECT_EQ(sloping_rows[0],
            (std::vector<std::string>{"index", "x_m", "y_m", "range_km", "bearing_deg",
                                      "polar_range_index", "polar_bearing_index", "offset_m"}));
  for (std::size_t i = 1; i < sloping_rows.size(); ++i)
    EXPECT_LE(std::stod(sloping_rows[i][7]), 10.0 / std::sqrt(2.0) + 1e-9) << "row " << i;

  const auto unknown = run_cli(
      "export-bellhop --scenario scenarios/examples/sloping_thermocline.yaml --beacon B7 -o " +
          (dir / "bad").string(),
      true);
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
}

}  // namespace
