// End to end: `lblcheck fix` on the built-in paper scenario prints the
// oracle's fix as JSON, and rejects bad --twtt / --depth with exit code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/oracle/test_multilateration_util.h"
#include "tests/support/cli_runner.h"

namespace lblcheck {
namespace {

using lblcheck::test_support::run_cli;
using CliRun = lblcheck::test_support::RunResult;

// The paper's beacons in scenario order, as the command must use them.
std::string twtt_arg(const Vec3& truth, int no_reply = -1) {
  const LblConfig config = mlat_test::paper_square();
  const std::vector<double> twtt = mlat_test::twtt_from(config, truth);
  std::ostringstream out;
  out.precision(17);
  for (size_t i = 0; i < twtt.size(); ++i) {
    if (i) out << ",";
    if (static_cast<int>(i) == no_reply) {
      out << "nan";
    } else {
      out << twtt[i];
    }
  }
  return out.str();
}

class FixCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(LBLCHECK_CLI)) GTEST_SKIP() << "lblcheck not built";
  }
};

TEST_F(FixCli, PrintsTheFixAsJson) {
  const Vec3 truth(30, 70, 10);
  const CliRun run = run_cli("fix --scenario paper --depth 10 --twtt " + twtt_arg(truth));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json fix = nlohmann::json::parse(run.output);
  EXPECT_NEAR(fix["x_m"].get<double>(), truth.x(), 1e-6);
  EXPECT_NEAR(fix["y_m"].get<double>(), truth.y(), 1e-6);
  EXPECT_NEAR(fix["z_m"].get<double>(), truth.z(), 1e-9);
  EXPECT_EQ(fix["class"], "WELL_POSED");
  EXPECT_EQ(fix["termination"], "CONVERGED");
  EXPECT_TRUE(fix["usable"].get<bool>());
  EXPECT_GT(fix["hdop"].get<double>(), 0.0);
  for (const char* key : {"gdop", "crb_horizontal_m", "message", "residuals_m", "covariance_m2"})
    EXPECT_TRUE(fix.contains(key)) << key;
  EXPECT_EQ(fix["residuals_m"].size(), 4u);
  EXPECT_TRUE(fix["mirror"].is_null());
}

TEST_F(FixCli, WithoutDepthThePaperSquareIsAmbiguousWithBothSolutions) {
  const Vec3 truth(30, 70, 15);
  const CliRun run = run_cli("fix --scenario paper --twtt " + twtt_arg(truth));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json fix = nlohmann::json::parse(run.output);
  EXPECT_EQ(fix["class"], "AMBIGUOUS");
  ASSERT_TRUE(fix["mirror"].is_object());
  const Vec3 a(fix["x_m"], fix["y_m"], fix["z_m"]);
  const Vec3 b(fix["mirror"]["x_m"], fix["mirror"]["y_m"], fix["mirror"]["z_m"]);
  EXPECT_TRUE(mlat_test::same_pair(a, b, truth, Vec3(30, 70, 5), 1e-5));
}

TEST_F(FixCli, NanIsNoReplyAndTwoRepliesAreNotEnoughIn3D) {
  const CliRun run = run_cli("fix --scenario paper --twtt nan,nan," + std::string("0.05,0.06"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json fix = nlohmann::json::parse(run.output);
  EXPECT_EQ(fix["class"], "INSUFFICIENT");
  EXPECT_FALSE(fix["usable"].get<bool>());
  EXPECT_TRUE(fix["x_m"].is_null());
}

TEST_F(FixCli, BadInputExitsTwoNamingTheOption) {
  const CliRun short_list = run_cli("fix --scenario paper --twtt 0.05,0.06,0.07", true);
  EXPECT_EQ(short_list.exit_code, 2);
  EXPECT_NE(short_list.output.find("--twtt"), std::string::npos) << short_list.output;
  const CliRun negative = run_cli("fix --scenario paper --twtt 0.05,-0.06,0.07,0.08", true);
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.output.find("--twtt"), std::string::npos) << negative.output;
  const CliRun depth = run_cli("fix --scenario paper --depth inf --twtt 0.05,0.06,0.07,0.08", true);
  EXPECT_EQ(depth.exit_code, 2);
  EXPECT_NE(depth.output.find("--depth"), std::string::npos) << depth.output;
}

}  // namespace
}  // namespace lblcheck
