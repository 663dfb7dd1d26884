// `lblcheck table`, `interp-error` and `trigger-study` end to end: the files
// they write and their exit codes for bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "replies/reply_table_csv.h"
#include "reports/json_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;

using lblcheck::test_support::run_cli;
using lblcheck::test_support::RunResult;

// Exit code of `lblcheck ARGS`, its stdout and stderr shown when an assertion fails.
RunResult run(const std::string& args) {
  return run_cli(args, true);
}

// Bad input: exit 2 and an error message that names `culprit` (an option or a file).
void expect_bad_input(const std::string& args, const std::string& culprit) {
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find("lblcheck: error: "), std::string::npos) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(culprit), std::string::npos) << args << "\n" << r.output;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = lblcheck::test_support::fresh_scratch_dir(name);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TableCli, WritesASelfDescribingTableAndItsInterpolationError) {
  const fs::path dir = fresh_dir("table_cli");
  const fs::path csv = dir / "table.csv";
  const RunResult table =
      run("table --scenario paper --model image --trigger 0.005 --spacing-m 10 --threads 2 -o " +
          csv.string());
  ASSERT_EQ(table.exit_code, 0) << table.output;
  const std::string text = slurp(csv);
  // The header row first; the metadata and provenance in the sidecar.
  EXPECT_EQ(text.rfind("x_m,y_m,beacon,time_s,arrival\n", 0), 0u);
  const nlohmann::json sidecar = lblcheck::reports::read_json(csv.string() + ".json");
  EXPECT_EQ(sidecar["model"], "image");
  EXPECT_EQ(sidecar["trigger_level"], 0.005);
  EXPECT_EQ(sidecar["file"], "table.csv");
  const nlohmann::json& prov = sidecar["provenance"];
  EXPECT_NE(prov["lblcheck_version"].get<std::string>(), "unknown");
  EXPECT_FALSE(prov["lblcheck_version"].get<std::string>().empty());
  EXPECT_NE(prov["command_line"].get<std::string>().find("table --scenario paper"),
            std::string::npos);
  EXPECT_EQ(prov["scenario_fingerprint"].get<std::string>().rfind("fnv1a64:", 0), 0u);
  const lblcheck::ReplyTable t = lblcheck::load_reply_table(csv);
  EXPECT_EQ(t.entries.size(), 11u * 11u * 4u);
  EXPECT_EQ(t.lblcheck_version, prov["lblcheck_version"].get<std::string>());

  const fs::path out = dir / "err";
  const RunResult interp =
      run("interp-error --scenario paper --table " + csv.string() + " -o " + out.string());
  ASSERT_EQ(interp.exit_code, 0) << interp.output;
  const std::string err = slurp(out / "interp_error.csv");
  EXPECT_NE(err.find("x_m,y_m,beacon,error_s,error_m"), std::string::npos);
  // 101 x 101 fine points x 4 beacons, plus the header line (first).
  EXPECT_EQ(err.rfind("x_m,y_m,beacon,error_s,error_m\n", 0), 0u);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 101 * 101 * 4 + 1);
  EXPECT_TRUE(fs::exists(out / "interp_error.csv.json"));
  for (const char* b : {"B1", "B2", "B3", "B4"})
    EXPECT_TRUE(fs::exists(out / ("interp_error_" + std::string(b) + ".png"))) << b;
  fs::remove_all(dir);
}

TEST(TableCli, BadInputExitsTwo) {
  const fs::path dir = fresh_dir("table_cli_bad");
  const std::string o = " -o " + (dir / "t.csv").string();
  expect_bad_input("table --scenario paper --model image --spacing-m 10" + o,
                   "--trigger");  // no trigger
  expect_bad_input("table --scenario paper --model sonar --trigger 0.005" + o, "sonar");
  expect_bad_input("table --scenario paper --spacing-m 3" + o, "--spacing-m");
  expect_bad_input("table --scenario nowhere.yaml" + o, "nowhere.yaml");
  EXPECT_FALSE(fs::exists(dir / "t.csv"));
  {
    std::ofstream bad(dir / "bad.csv");
    bad << "# model: exact\nx_m,y_m\n";
  }
  expect_bad_input("interp-error --scenario paper --table " + (dir / "bad.csv").string() + " -o " +
                       (dir / "e").string(),
                   "bad.csv");
  expect_bad_input("interp-error --scenario paper --table " + (dir / "missing.csv").string() +
                       " -o " + (dir / "e").string(),
                   "missing.csv");
  expect_bad_input("trigger-study --scenario paper --model exact -o " + (dir / "s").string(),
                   "--model");
  expect_bad_input("trigger-study --scenario paper --spacing-m 0 -o " + (dir / "s").string(),
                   "--spacing-m");
  fs::remove_all(dir);
}

TEST(TableCli, TriggerStudyWritesItsTableAndMaps) {
  const fs::path dir = fresh_dir("trigger_study_cli");
  const RunResult study =
      run("trigger-study --scenario paper --spacing-m 20 --threads 2 -o " + dir.string());
  ASSERT_EQ(study.exit_code, 0) << study.output;
  const std::string csv = slurp(dir / "trigger_study.csv");
  EXPECT_EQ(csv.rfind("level,beacon,direct_fraction,later_fraction,none_fraction,"
                      "max_range_error_m,mean_range_error_m\n",
                      0),
            0u);
  EXPECT_NE(csv.find("0.005,B1,1,0,0,"), std::string::npos) << csv;
  const nlohmann::json sidecar = lblcheck::reports::read_json(dir / "trigger_study.csv.json");
  EXPECT_NEAR(sidecar["trigger_level_bound"].get<double>(), 0.00707, 5e-6) << sidecar.dump();
  EXPECT_EQ(sidecar["model"], "image");
  EXPECT_EQ(sidecar["spacing_m"], 20.0);
  EXPECT_TRUE(fs::exists(dir / "range_error_0_013_B3.png"));
  fs::remove_all(dir);
}

TEST(TableCli, TriggerStudyMapsTheDirectPathOfASlopingSite) {
  const fs::path dir = fresh_dir("direct_map_cli");
  const std::string site = std::string(LBLCHECK_SOURCE_DIR) + "/scenarios/examples/";
  const RunResult study =
      run("trigger-study --scenario " + site +
          "sloping_site.yaml --spacing-m 20 --threads 2 --direct-map -o " + dir.string());
  ASSERT_EQ(study.exit_code, 0) << study.output;
  const std::string csv = slurp(dir / "direct_map.csv");
  EXPECT_EQ(csv.rfind("level,x_m,y_m,beacon,direct_status,trigger_path,range_error_m\n", 0), 0u);
  // 3 levels x 36 nodes x 4 beacons, and the beacon's own node replies at once.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 36 * 4);
  EXPECT_NE(csv.find("0.005,0,0,B1,direct,direct,0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",out_triggered,bounce:"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(dir / "direct_map_0_013_B3.png"));
  EXPECT_TRUE(fs::exists(dir / "direct_map.csv.json"));
  const RunResult grt = run("trigger-study --scenario " + site +
                            "sloping_thermocline.yaml --model grt --spacing-m 20 --threads 2 "
                            "--direct-map -o " +
                            (dir / "g").string());
  ASSERT_EQ(grt.exit_code, 0) << grt.output;
  EXPECT_TRUE(fs::exists(dir / "g" / "direct_map_0_005_B1.png"));
  fs::remove_all(dir);
}

}  // namespace
