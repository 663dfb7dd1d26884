// builtin:reference with the depth known (the harness's normal case):
// accuracy anywhere, dropouts, bad input, outliers, options.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "lblcheck/conformance/battery.h"
#include "transport/estimator_client.h"

namespace lblcheck {
namespace {

using conformance::exact_ping;
using conformance::standard_config;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::unique_ptr<EstimatorClient> reference(const LblConfig& config,
                                           std::map<std::string, std::string> options = {}) {
  EstimatorOptions o;
  o.options = std::move(options);
  auto client = open_estimator("builtin:reference", o);
  client->configure(config);
  return client;
}

LblConfig square(double side_m, const Vec3& offset_m, double beacon_depth_m = 10.0) {
  LblConfig config;
  const double corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i)
    config.beacons.push_back(
        {std::to_string(i + 1),
         offset_m + Vec3(side_m * corners[i][0], side_m * corners[i][1], beacon_depth_m)});
  return config;
}

// Exact replies give a fix within 1 um, inside and outside the array, for
// arrays from 20 m to 2 km, offset anywhere up to 5000 km.
RC_GTEST_PROP(ReferenceEstimator, ExactRepliesGiveTheTruthAnywhere, ()) {
  const double side_m = *rc::gen::inRange(20, 2000);
  const double ox = *rc::gen::inRange(-5000, 5000) * 1e3, oy = *rc::gen::inRange(-5000, 5000) * 1e3;
  const Vec3 offset(ox, oy, 0.0);
  const LblConfig config = square(side_m, offset, *rc::gen::inRange(0, 200));
  // Up to one side outside the square in every direction.
  const double u = *rc::gen::inRange(-1000, 2000) / 1000.0;
  const double v = *rc::gen::inRange(-1000, 2000) / 1000.0;
  const Vec3 truth = offset + Vec3(u * side_m, v * side_m, *rc::gen::inRange(1, 300));
  for (const Beacon& b : config.beacons) RC_PRE((truth - b.pos_end_m).norm() > 0.01);
  const FixOutcome fix = reference(config)->fix(exact_ping(config, truth));
  RC_ASSERT(fix.kind == FixKind::kOk);
  RC_ASSERT((position_or_nan(fix) - truth).norm() < 1e-6);
}

TEST(ReferenceEstimator, CentreOfTheSquareFixesExactly) {
  const LblConfig config = standard_config();
  const FixOutcome fix = reference(config)->fix(exact_ping(config, Vec3(50, 50, 10)));
  ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
  EXPECT_LT((position_or_nan(fix) - Vec3(50, 50, 10)).norm(), 1e-9);
  EXPECT_EQ(fix.reason, "");
}

TEST(ReferenceEstimator, TwoRepliesAtKnownDepthGiveNoFix) {
  const LblConfig config = standard_config();
  Ping ping = exact_ping(config, Vec3(30, 60, 10));
  ping.twtt_s[0] = ping.twtt_s[2] = kNaN;
  const FixOutcome fix = reference(config)->fix(ping);
  EXPECT_EQ(fix.kind, FixKind::kNoFix);
  EXPECT_FALSE(fix.pos_end_m.has_value());
  EXPECT_NE(fix.reason.find("2 replies"), std::string::npos) << fix.reason;
}

TEST(ReferenceEstimator, CollinearBeaconsGiveNoFixWithAReason) {
  LblConfig config;
  for (int i = 0; i < 4; ++i) config.beacons.push_back({std::to_string(i), Vec3(30.0 * i, 0, 10)});
  const FixOutcome fix = reference(config)->fix(exact_ping(config, Vec3(40, 25, 10)));
  EXPECT_EQ(fix.kind, FixKind::kNoFix);
  EXPECT_NE(fix.reason.find("collinear"), std::string::npos) << fix.reason;
}

TEST(ReferenceEstimator, CoincidentBeaconsThatBothReplyAreInvalidInput) {
  LblConfig config = standard_config();
  config.beacons.push_back({"B5", config.beacons[2].pos_end_m});
  const FixOutcome fix = reference(config)->fix(exact_ping(config, Vec3(30, 60, 10)));
  EXPECT_EQ(fix.kind, FixKind::kInvalidInput);
  EXPECT_NE(fix.reason.find("beacons 3 and 5"), std::string::npos) << fix.reason;
}

TEST(ReferenceEstimator, BadReplyTimesAndDepthsAreInvalidInputNamingTheBeacon) {
  const LblConfig config = standard_config();
  auto client = reference(config);
  const Ping good = exact_ping(config, Vec3(30, 60, 10));
  for (double bad : {std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity(), -1.0, 0.0, 1e300}) {
    Ping ping = good;
    ping.twtt_s[3] = bad;
    const FixOutcome fix = client->fix(ping);
    EXPECT_EQ(fix.kind, FixKind::kInvalidInput) << bad;
    EXPECT_NE(fix.reason.find("beacon 4"), std::string::npos) << fix.reason;
  }
  Ping ping = good;
  ping.depth_m = std::numeric_limits<double>::infinity();
  EXPECT_EQ(client->fix(ping).kind, FixKind::kInvalidInput);
  ping = good;
  ping.prior_pos_end_m = Vec3(kNaN, 0, 0);
  EXPECT_EQ(client->fix(ping).kind, FixKind::kInvalidInput);
}

TEST(ReferenceEstimator, ASingleOutlierIsRejectedAndNamed) {
  LblConfig config = standard_config();
  config.beacons.push_back({"B5", Vec3(50, -40, 12)});
  const Vec3 truth(35, 62, 10);
  Ping ping = exact_ping(config, truth);
  ping.twtt_s[2] += 2.0 * 10.0 / config.sound_speed_mps;  // beacon 3 reads 10 m long (multipath)
  const FixOutcome fix = reference(config)->fix(ping);
  ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
  EXPECT_LT((position_or_nan(fix) - truth).norm(), 1e-6);
  EXPECT_NE(fix.reason.find("beacon 3 rejected"), std::string::npos) << fix.reason;
}

TEST(ReferenceEstimator, InconsistentRangesGiveNoFixNeverASilentError) {
  const LblConfig config = standard_config();
  Ping ping = exact_ping(config, Vec3(35, 62, 10));
  ping.twtt_s[0] += 2.0 * 15.0 / config.sound_speed_mps;
  ping.twtt_s[2] -= 2.0 * 12.0 / config.sound_speed_mps;
  const FixOutcome fix = reference(config)->fix(ping);
  EXPECT_EQ(fix.kind, FixKind::kNoFix);
  EXPECT_NE(fix.reason.find("inconsistent"), std::string::npos) << fix.reason;
}

TEST(ReferenceEstimator, ThreeInconsistentRepliesCannotIsolateTheOutlier) {
  const LblConfig config = standard_config();
  Ping ping = exact_ping(config, Vec3(35, 62, 10));
  ping.twtt_s[3] = kNaN;
  ping.twtt_s[0] += 2.0 * 15.0 / config.sound_speed_mps;
  const FixOutcome fix = reference(config)->fix(ping);
  EXPECT_EQ(fix.kind, FixKind::kNoFix);
  EXPECT_NE(fix.reason.find("too few replies"), std::string::npos) << fix.reason;
}

TEST(ReferenceEstimator, OutlierThresholdIsAnOption) {
  const LblConfig config = standard_config();
  Ping ping = exact_ping(config, Vec3(35, 62, 10));
  ping.twtt_s[0] += 2.0 * 15.0 / config.sound_speed_mps;
  const FixOutcome fix = reference(config, {{"outlier_rms_m", "100"}})->fix(ping);
  EXPECT_EQ(fix.kind, FixKind::kOk);  // tolerated: the user asked for it
  EXPECT_GT((position_or_nan(fix) - Vec3(35, 62, 10)).norm(), 1.0);
}

TEST(ReferenceEstimator, GivesACovarianceWithNoDepthVarianceWhenDepthIsKnown) {
  const LblConfig config = standard_config();
  const FixOutcome fix = reference(config)->fix(exact_ping(config, Vec3(20, 70, 10)));
  ASSERT_TRUE(fix.covariance_m2.has_value());
  const Eigen::Matrix3d& cov = *fix.covariance_m2;
  EXPECT_LT((cov - cov.transpose()).norm(), 1e-15);
  EXPECT_GT(cov(0, 0), 0.0);
  EXPECT_GT(cov(1, 1), 0.0);
  EXPECT_EQ(cov(2, 2), 0.0);
}

TEST(ReferenceEstimator, UnknownOrBadOptionsFailCreateNamingTheKey) {
  EXPECT_THROW(
      {
        try {
          reference(standard_config(), {{"outlier_rms", "2"}});
        } catch (const SetupError& e) {
          EXPECT_NE(std::string(e.what()).find("'outlier_rms'"), std::string::npos) << e.what();
          throw;
        }
      },
      SetupError);
  EXPECT_THROW(reference(standard_config(), {{"max_iterations", "lots"}}), SetupError);
  EXPECT_THROW(reference(standard_config(), {{"max_iterations", "0"}}), SetupError);
}

TEST(ReferenceEstimator, UnusableConfigFailsCreate) {
  LblConfig config = standard_config();
  config.sound_speed_mps = 0.0;
  EXPECT_THROW(reference(config), SetupError);
  config = standard_config();
  config.beacons[1].pos_end_m.x() = kNaN;
  EXPECT_THROW(reference(config), SetupError);
  config = standard_config();
  config.turnaround_s = -0.1;
  EXPECT_THROW(reference(config), SetupError);
}

}  // namespace
}  // namespace lblcheck
