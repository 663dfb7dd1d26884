// builtin:reference without a depth: the 3-D solve and its choice between
// the two mirror roots of coplanar beacons (documented in reference_solver.h).
#include <gtest/gtest.h>

#include "lblcheck/conformance/battery.h"
#include "transport/estimator_client.h"

namespace lblcheck {
namespace {

using conformance::exact_ping;

FixOutcome fix_without_depth(const LblConfig& config, const Vec3& truth,
                             std::optional<Vec3> prior = std::nullopt) {
  auto client = open_estimator("builtin:reference", {});
  client->configure(config);
  Ping ping = exact_ping(config, truth, /*with_depth=*/false);
  ping.prior_pos_end_m = prior;
  return client->fix(ping);
}

LblConfig square_at_depth(double depth_m) {
  LblConfig config;
  const double corners[4][2] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  for (int i = 0; i < 4; ++i)
    config.beacons.push_back({std::to_string(i + 1), Vec3(corners[i][0], corners[i][1], depth_m)});
  return config;
}

TEST(Reference3d, BeaconsOffOnePlaneGiveTheUniqueFix) {
  LblConfig config = square_at_depth(40);
  config.beacons[1].pos_end_m.z() = 5;
  config.beacons[3].pos_end_m.z() = 25;
  for (const Vec3& truth : {Vec3(50, 50, 30), Vec3(20, 80, 2), Vec3(140, -30, 60)}) {
    const FixOutcome fix = fix_without_depth(config, truth);
    ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
    EXPECT_LT((position_or_nan(fix) - truth).norm(), 1e-6);
  }
}

TEST(Reference3d, CoplanarBeaconsTakeTheShallowerRootAndSaySo) {
  // Seabed-moored transponders at 40 m, the vehicle above them.
  const FixOutcome fix = fix_without_depth(square_at_depth(40), Vec3(30, 60, 15));
  ASSERT_EQ(fix.kind, FixKind::kOk);
  EXPECT_LT((position_or_nan(fix) - Vec3(30, 60, 15)).norm(), 1e-6);
  EXPECT_NE(fix.reason.find("shallower root"), std::string::npos) << fix.reason;
  EXPECT_EQ(fix.flags, kFlagAmbiguous) << "a convention chose, not the data";
  EXPECT_EQ(fix.used_beacons, 0b1111u);
}

TEST(Reference3d, OnlyAChoiceThePhysicsDidNotForceIsAmbiguous) {
  // The mirror root in the air: the surface decides, nothing is ambiguous.
  EXPECT_EQ(fix_without_depth(square_at_depth(5), Vec3(30, 60, 15)).flags, 0u);
  // Both roots in the water, the prior decides: still ambiguous.
  EXPECT_EQ(fix_without_depth(square_at_depth(40), Vec3(30, 60, 70), Vec3(25, 55, 60)).flags,
            kFlagAmbiguous);
  // Beacons off one plane: a unique answer.
  LblConfig config = square_at_depth(40);
  config.beacons[1].pos_end_m.z() = 5;
  EXPECT_EQ(fix_without_depth(config, Vec3(50, 50, 30)).flags, 0u);
}

TEST(Reference3d, ARootAboveTheSurfaceIsNeverChosen) {
  // Beacons at 5 m, vehicle at 15 m: the mirror root is at -5 m, in the air.
  const FixOutcome fix = fix_without_depth(square_at_depth(5), Vec3(30, 60, 15));
  ASSERT_EQ(fix.kind, FixKind::kOk);
  EXPECT_LT((position_or_nan(fix) - Vec3(30, 60, 15)).norm(), 1e-6);
}

TEST(Reference3d, APriorPicksTheRootOnItsSide) {
  // Vehicle BELOW beacons at 40 m: the default would be wrong, the prior fixes it.
  const FixOutcome fix = fix_without_depth(square_at_depth(40), Vec3(30, 60, 70), Vec3(25, 55, 60));
  ASSERT_EQ(fix.kind, FixKind::kOk);
  EXPECT_LT((position_or_nan(fix) - Vec3(30, 60, 70)).norm(), 1e-6);
  EXPECT_NE(fix.reason.find("prior"), std::string::npos) << fix.reason;
}

TEST(Reference3d, VehicleInTheBeaconPlaneFixes) {
  const FixOutcome fix = fix_without_depth(square_at_depth(40), Vec3(30, 60, 40));
  ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
  EXPECT_LT((position_or_nan(fix) - Vec3(30, 60, 40)).norm(), 1e-3);
}

TEST(Reference3d, ThreeBeaconsWithoutDepthStillFix) {
  LblConfig config = square_at_depth(40);
  config.beacons.pop_back();
  const FixOutcome fix = fix_without_depth(config, Vec3(30, 60, 10));
  ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
  EXPECT_LT((position_or_nan(fix) - Vec3(30, 60, 10)).norm(), 1e-6);
}

TEST(Reference3d, CollinearBeaconsGiveNoFix) {
  LblConfig config;
  for (int i = 0; i < 4; ++i)
    config.beacons.push_back({std::to_string(i), Vec3(30.0 * i, 10.0 * i, 5.0 * i)});
  const FixOutcome fix = fix_without_depth(config, Vec3(40, 25, 10));
  EXPECT_EQ(fix.kind, FixKind::kNoFix);
  EXPECT_NE(fix.reason.find("collinear"), std::string::npos) << fix.reason;
}

}  // namespace
}  // namespace lblcheck
