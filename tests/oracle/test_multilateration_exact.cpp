// Exact replies must give the fix to 1e-6 m, inside the paper's square and
// well outside it, in 2-D (depth given) and in 3-D; and solving is deterministic.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstring>

#include "tests/oracle/test_multilateration_util.h"

namespace lblcheck {
namespace {

using mlat_test::paper_square;
using mlat_test::ping_from;

constexpr double kExactTolM = 1e-6;

TEST(MultilaterationExact, GridOverAndAroundThePaperSquareAtKnownDepth) {
  const LblConfig config = paper_square();
  // 5 m steps from 150 m outside one side to 150 m outside the other, at
  // three depths (the beacon plane and either side of it).
  for (double depth : {2.0, 10.0, 19.0}) {
    for (double x = -150.0; x <= 250.0; x += 25.0) {
      for (double y = -150.0; y <= 250.0; y += 25.0) {
        const Vec3 truth(x, y, depth);
        const OracleFix fix = solve_fix(config, ping_from(config, truth, true));
        ASSERT_EQ(fix.termination, OracleTermination::kConverged) << fix.message;
        ASSERT_TRUE(fix.usable);
        ASSERT_NE(fix.geometry, GeometryClass::kAmbiguous) << truth.transpose();
        EXPECT_LE((fix.pos_end_m - truth).norm(), kExactTolM) << truth.transpose();
        EXPECT_EQ(fix.solved_dims, 2);
        EXPECT_EQ(fix.pos_end_m.z(), depth);  // the depth reading is taken as exact
        for (double r : fix.residuals_m) EXPECT_LE(std::abs(r), kExactTolM);
      }
    }
  }
}

TEST(MultilaterationExact, TurnaroundDelayIsRemovedFromTheRoundTrip) {
  const LblConfig config = paper_square(/*turnaround_s=*/0.0123);
  const Vec3 truth(31.0, 77.0, 12.0);
  const OracleFix fix = solve_fix(config, ping_from(config, truth, true));
  EXPECT_LE((fix.pos_end_m - truth).norm(), kExactTolM);
  // Ignoring the turnaround would put every range 9.4 m long: a visible error.
  LblConfig no_turnaround = config;
  no_turnaround.turnaround_s = 0.0;
  EXPECT_GT((solve_fix(no_turnaround, ping_from(config, truth, true)).pos_end_m - truth).norm(),
            1.0);
}

RC_GTEST_PROP(MultilaterationExact, AnyPositionAtKnownDepth, ()) {
  const LblConfig config = paper_square(*mlat_test::gen_uniform(0.0, 0.05));
  const Vec3 truth(*mlat_test::gen_uniform(-400, 500), *mlat_test::gen_uniform(-400, 500),
                   *mlat_test::gen_uniform(0, 20));
  const OracleFix fix = solve_fix(config, ping_from(config, truth, true));
  RC_ASSERT(fix.usable);
  RC_ASSERT((fix.pos_end_m - truth).norm() <= kExactTolM);
}

// Random non-coplanar arrays of 4 to 6 beacons: a unique 3-D fix without depth.
RC_GTEST_PROP(MultilaterationExact, AnyPositionIn3DWithNonCoplanarBeacons, ()) {
  LblConfig config;
  config.sound_speed_mps = mlat_test::kSoundSpeedMps;
  const int n = *rc::gen::inRange(4, 7);
  for (int i = 0; i < n; ++i) {
    config.beacons.push_back({mlat_test::beacon_id(i), Vec3(*mlat_test::gen_uniform(-200, 200),
                                                            *mlat_test::gen_uniform(-200, 200),
                                                            *mlat_test::gen_uniform(0, 100))});
  }
  const Vec3 truth(*mlat_test::gen_uniform(-300, 300), *mlat_test::gen_uniform(-300, 300),
                   *mlat_test::gen_uniform(0, 100));
  const OracleFix fix = solve_fix(config, ping_from(config, truth, false));
  RC_PRE(fix.geometry == GeometryClass::kWellPosed);  // skips the rare near-coplanar draw
  RC_ASSERT(fix.usable);
  RC_ASSERT(fix.solved_dims == 3);
  RC_ASSERT((fix.pos_end_m - truth).norm() <= kExactTolM);
}

TEST(MultilaterationExact, TiltedArrayWithoutDepthIsUnique) {
  const LblConfig config = mlat_test::tilted_array();
  for (const Vec3& truth :
       {Vec3(50, 50, 10), Vec3(10, 80, 3), Vec3(-120, 40, 19), Vec3(90, 5, 0)}) {
    const OracleFix fix = solve_fix(config, ping_from(config, truth, false));
    ASSERT_TRUE(fix.usable) << fix.message;
    EXPECT_FALSE(fix.mirror_pos_end_m);
    EXPECT_NE(fix.geometry, GeometryClass::kAmbiguous);
    EXPECT_LE((fix.pos_end_m - truth).norm(), kExactTolM) << truth.transpose();
  }
}

TEST(MultilaterationExact, SameInputGivesBitIdenticalOutput) {
  const LblConfig config = paper_square();
  std::mt19937_64 rng(7);
  const Ping ping = ping_from(config, Vec3(20, 65, 10), true, 1e-5, &rng);
  const OracleFix a = solve_fix(config, ping);
  const OracleFix b = solve_fix(config, ping);
  EXPECT_EQ(std::memcmp(a.pos_end_m.data(), b.pos_end_m.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(std::memcmp(a.covariance_m2.data(), b.covariance_m2.data(), sizeof(double) * 9), 0);
  EXPECT_EQ(a.residuals_m, b.residuals_m);
  EXPECT_EQ(a.message, b.message);
}

}  // namespace
}  // namespace lblcheck
