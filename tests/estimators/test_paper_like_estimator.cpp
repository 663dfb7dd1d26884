// builtin:paper-like: the planted defect (a NO_FIX hole of radius
// ~stall_threshold_m around the beacon centroid, for exact times) and
// nothing else wrong.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "lblcheck/conformance/battery.h"
#include "transport/estimator_client.h"

namespace lblcheck {
namespace {

using conformance::exact_ping;
using conformance::standard_config;

std::unique_ptr<EstimatorClient> open(const std::string& spec,
                                      std::map<std::string, std::string> options = {}) {
  EstimatorOptions o;
  o.options = std::move(options);
  auto client = open_estimator(spec, o);
  client->configure(standard_config());
  return client;
}

TEST(PaperLikeEstimator, NoFixAtTheCentreWithExactTimes) {
  const FixOutcome fix =
      open("builtin:paper-like")->fix(exact_ping(standard_config(), {50, 50, 10}));
  EXPECT_EQ(fix.kind, FixKind::kNoFix);
  EXPECT_FALSE(fix.pos_end_m.has_value());
  EXPECT_NE(fix.reason.find("stalled"), std::string::npos) << fix.reason;
}

TEST(PaperLikeEstimator, TheHoleHasTheRadiusOfTheStallThreshold) {
  auto client = open("builtin:paper-like");
  for (double angle_deg = 0; angle_deg < 360; angle_deg += 30) {
    const double a = angle_deg * M_PI / 180.0;
    const Vec3 inside(50 + 4.0 * std::cos(a), 50 + 4.0 * std::sin(a), 10);
    const Vec3 outside(50 + 6.5 * std::cos(a), 50 + 6.5 * std::sin(a), 10);
    EXPECT_EQ(client->fix(exact_ping(standard_config(), inside)).kind, FixKind::kNoFix)
        << angle_deg;
    const FixOutcome fix = client->fix(exact_ping(standard_config(), outside));
    ASSERT_EQ(fix.kind, FixKind::kOk) << angle_deg << ": " << fix.reason;
    EXPECT_LT((position_or_nan(fix) - outside).norm(), 1e-6);
  }
}

TEST(PaperLikeEstimator, ZeroStallThresholdClosesTheHole) {
  const FixOutcome fix = open("builtin:paper-like", {{"stall_threshold_m", "0"}})
                             ->fix(exact_ping(standard_config(), {50, 50, 10}));
  ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
  EXPECT_LT((position_or_nan(fix) - Vec3(50, 50, 10)).norm(), 1e-9);
}

// Away from the hole it agrees with builtin:reference, inside and well
// outside the square: the sweep must blame the hole alone on the estimator.
TEST(PaperLikeEstimator, AgreesWithTheReferenceOutsideTheHole) {
  auto paper = open("builtin:paper-like");
  auto reference = open("builtin:reference");
  int compared = 0;
  for (double x = -200; x <= 300; x += 12.5)
    for (double y = -200; y <= 300; y += 12.5) {
      const Vec3 truth(x, y, 14);
      if (std::hypot(x - 50, y - 50) < 7.0) continue;
      const Ping ping = exact_ping(standard_config(), truth);
      const FixOutcome a = paper->fix(ping), b = reference->fix(ping);
      ASSERT_EQ(a.kind, FixKind::kOk) << "at " << x << ", " << y << ": " << a.reason;
      ASSERT_EQ(b.kind, FixKind::kOk);
      EXPECT_LT((position_or_nan(a) - position_or_nan(b)).norm(), 1e-6) << x << ", " << y;
      ++compared;
    }
  EXPECT_GT(compared, 1500);
}

TEST(PaperLikeEstimator, NeedsTheDepthSensor) {
  const FixOutcome fix =
      open("builtin:paper-like")
          ->fix(exact_ping(standard_config(), {20, 30, 10}, /*with_depth=*/false));
  EXPECT_EQ(fix.kind, FixKind::kNoFix);
  EXPECT_NE(fix.reason.find("depth"), std::string::npos);
}

TEST(PaperLikeEstimator, UnknownOptionFailsCreateNamingTheKey) {
  try {
    open("builtin:paper-like", {{"stall_threshold", "0"}});
    FAIL() << "accepted an unknown option";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("'stall_threshold'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lblcheck
