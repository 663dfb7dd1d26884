// `lblcheck replay-log`, end to end: the two sample logs, a mission's own
// pings.csv, a planted defect it must catch, and bad input (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lblcheck_test_plugins.h"
#include "reports/json_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using lblcheck::test_support::run_cli;
using lblcheck::test_support::RunResult;

const std::string kSamples = std::string(LBLCHECK_SOURCE_DIR) + "/logs/samples/";

nlohmann::json summary_of(const fs::path& dir) {
  return lblcheck::reports::read_json(dir / "summary.json");
}

void expect_report(const fs::path& dir) {
  for (const char* file : {"results.csv", "summary.json", "trajectory.png", "error.png",
                           "error_cdf.png", "junit.xml"}) {
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
  std::ifstream csv(dir / "results.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("line,t_s,replies,depth_m,", 0), 0u) << header;  // header row first
}

TEST(ReplayLogCli, NoisyMissionSampleWithDropouts) {
  const fs::path dir = lblcheck::test_support::fresh_scratch_dir("replay_log_noisy");
  const RunResult r = run_cli("replay-log " + kSamples + "mission_noisy.csv --scenario paper " +
                              "--estimator builtin:reference -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_report(dir);
  const nlohmann::json s = summary_of(dir);
  EXPECT_EQ(s["pings"], 316);
  EXPECT_EQ(s["estimator_failures"], 0);
  // 0.1 ms one-way noise is 0.15 m of range: the error against the truth
  // is of that size, and the dropouts show per beacon.
  EXPECT_GT(s["median_m"].get<double>(), 0.05);
  EXPECT_LT(s["median_m"].get<double>(), 0.4);
  for (const char* key : {"median_m", "p95_m", "cep50_m", "cep95_m", "drms2_m"}) {
    EXPECT_TRUE(s[key].is_number()) << key;
  }
  int missing = 0;
  for (const auto& b : s["beacons"]) missing += b["replies_missing"].get<int>();
  EXPECT_GT(missing, 30);
}

size_t line_count(const fs::path& file) {
  std::ifstream in(file);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

TEST(ReplayLogCli, ExportTumWritesEstimateOracleAndTruthForEvo) {
  const fs::path dir = lblcheck::test_support::fresh_scratch_dir("replay_log_tum");
  const RunResult r = run_cli("replay-log " + kSamples + "mission_noisy.csv --scenario paper " +
                              "--estimator builtin:reference --export tum -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = summary_of(dir);
  EXPECT_EQ(line_count(dir / "estimate.tum"), s["estimator_fixes"].get<size_t>());
  EXPECT_EQ(line_count(dir / "oracle.tum"), s["oracle_fixes"].get<size_t>());
  EXPECT_EQ(line_count(dir / "truth.tum"), s["pings"].get<size_t>()) << "every ping has a truth";
  std::ifstream in(dir / "estimate.tum");
  double t = 0, x = 0, y = 0, z = 0, qx = 1, qy = 1, qz = 1, qw = 0;
  in >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
  EXPECT_EQ(qw, 1.0) << "identity orientation";
  EXPECT_GE(x, -50.0);
  EXPECT_LE(x, 150.0);
  const RunResult bad = run_cli(
      "replay-log " + kSamples + "mission_noisy.csv --export kitti -o " + (dir / "bad").string(),
      true);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

TEST(ReplayLogCli, HandMadeSampleWithOutliersGapAndLatLon) {
  const fs::path dir = lblcheck::test_support::fresh_scratch_dir("replay_log_harbour");
  const RunResult r =
      run_cli("replay-log " + kSamples + "harbour_outliers_gap.csv --scenario " + kSamples +
              "harbour.yaml --estimator builtin:reference -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = summary_of(dir);
  ASSERT_EQ(s["outlier_pings"].size(), 3u) << s.dump(1);
  EXPECT_EQ(s["outlier_pings"][0]["t_s"], 20.0);
  EXPECT_EQ(s["outlier_pings"][0]["beacon"], "N1");  // t 20: beacon index 20 % 4 = 0
  EXPECT_EQ(s["outlier_pings"][1]["beacon"], "N1");  // t 44: 0
  ASSERT_EQ(s["gaps"].size(), 1u);
  EXPECT_EQ(s["gaps"][0]["from_t_s"], 50.0);
  EXPECT_EQ(s["gaps"][0]["to_t_s"], 80.0);
  // lat/lon truth, placed in the local frame: GNSS-grade agreement.
  EXPECT_LT(s["oracle_vs_truth"]["p95_m"].get<double>(), 0.1);
  EXPECT_TRUE(s["beacons"][1]["lat_deg"].is_number());  // both frames
  std::ifstream csv(dir / "results.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("est_lat_deg,est_lon_deg"), std::string::npos);
}

TEST(ReplayLogCli, AMissionsPingsCsvReplaysAsALog) {
  const fs::path mission = lblcheck::test_support::fresh_scratch_dir("replay_log_mission");
  ASSERT_EQ(run_cli("mission --estimator builtin:paper-like -o " + mission.string()).exit_code, 1);
  const nlohmann::json flown = summary_of(mission);
  const fs::path dir = lblcheck::test_support::fresh_scratch_dir("replay_log_mission_out");
  const RunResult r = run_cli(
      "replay-log " + (mission / "pings.csv").string() +
      " --scenario paper --estimator builtin:paper-like --noise-sigma-s 0 -o " + dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;  // the paper's central hole, again
  const nlohmann::json s = summary_of(dir);
  EXPECT_EQ(s["log_form"], "mission pings.csv");
  EXPECT_EQ(s["pings"], flown["pings"]);
  EXPECT_EQ(s["estimator_fixes"], flown["fixes"]);  // the same pings give the same fixes
  EXPECT_GT(s["estimator_failures"].get<int>(), 0);
  // The mission's replies are a moving vehicle's and the log gives the
  // oracle no velocity: the error the motion makes (~7 cm), no more.
  EXPECT_LT(s["p95_m"].get<double>(), 0.12);
}

TEST(ReplayLogCli, CatchesAHardCodedSoundSpeed) {
  // 1500 m/s in place of the paper's 1535: ranges 2.3 % short, fixes off by
  // metres except at the centre. The reference passes the same log.
  const fs::path dir = lblcheck::test_support::fresh_scratch_dir("replay_log_defect");
  const RunResult bad =
      run_cli("replay-log " + kSamples + "mission_noisy.csv --scenario paper " + "--estimator " +
              std::string(lblcheck::test_plugins::kHardcodedSoundSpeed) + " -o " + dir.string());
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  const nlohmann::json s = summary_of(dir);
  EXPECT_GT(s["estimator_failures"].get<int>(), 100);
  EXPECT_GT(s["estimator_minus_oracle"]["p95_m"].get<double>(), 1.0);
}

TEST(ReplayLogCli, BadInputExitsTwoNamingTheLine) {
  const fs::path dir = lblcheck::test_support::fresh_scratch_dir("replay_log_bad");
  fs::create_directories(dir);
  const fs::path log = dir / "bad.csv";
  auto run_on = [&](const std::string& text) {
    std::ofstream(log) << text;
    return run_cli("replay-log " + log.string() +
                       " --scenario paper --estimator builtin:reference " + "-o " +
                       (dir / "out").string(),
                   /*merge_stderr=*/true);
  };
  const RunResult malformed =
      run_on("t_s,B1,B2,B3,B4,depth_m\n0,0.1,0.1,0.1,0.1,10\n2,0.1,x,0.1,0.1,10\n");
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_NE(malformed.output.find("bad.csv:3:3: field 'B2'"), std::string::npos)
      << malformed.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));  // nothing written on bad input
  const RunResult unknown = run_on("t_s,B1,B2,B3,B4,B5,depth_m\n0,1,1,1,1,1,10\n");
  EXPECT_NE(unknown.exit_code, 2) << "an unknown plain column is ignored: " << unknown.output;
  const RunResult unknown_reply = run_on("t_s,B1,B2,B3,B4,twtt_B5_s,depth_m\n0,1,1,1,1,1,10\n");
  EXPECT_EQ(unknown_reply.exit_code, 2);
  EXPECT_NE(unknown_reply.output.find("'B5', which the scenario does not have"), std::string::npos)
      << unknown_reply.output;
  const RunResult missing = run_on("t_s,B1,B2,B3,depth_m\n0,1,1,1,10\n");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("no reply-time column for beacon 'B4'"), std::string::npos);
  const RunResult nan_time = run_on("t_s,B1,B2,B3,B4,depth_m\nnan,1,1,1,1,10\n");
  EXPECT_EQ(nan_time.exit_code, 2);
  EXPECT_NE(nan_time.output.find("bad.csv:2:1: field 't_s'"), std::string::npos) << nan_time.output;
}

}  // namespace
