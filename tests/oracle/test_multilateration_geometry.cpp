// Geometry classes: AMBIGUOUS with both (correct) solutions for two replies
// or collinear beacons at known depth and coplanar beacons without depth,
// INSUFFICIENT for too few replies, ILL_CONDITIONED far outside the array.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "tests/oracle/test_multilateration_util.h"

namespace lblcheck {
namespace {

using mlat_test::gen_uniform;
using mlat_test::paper_square;
using mlat_test::ping_from;

// Reflection of p across the vertical plane through the line a-b (2-D mirror).
Vec3 mirror_across_line(const Vec3& p, const Vec3& a, const Vec3& b) {
  Eigen::Vector2d dir = (b - a).head<2>().normalized();
  const Eigen::Vector2d rel = (p - a).head<2>();
  const Eigen::Vector2d foot = dir * dir.dot(rel);
  Vec3 out = p;
  out.head<2>() = a.head<2>() + 2.0 * foot - rel;
  return out;
}

void expect_ambiguous_pair(const OracleFix& fix, const Vec3& truth, const Vec3& mirror) {
  ASSERT_EQ(fix.geometry, GeometryClass::kAmbiguous) << fix.message;
  ASSERT_TRUE(fix.usable) << fix.message;
  ASSERT_TRUE(fix.mirror_pos_end_m.has_value());
  EXPECT_TRUE(mlat_test::same_pair(fix.pos_end_m, *fix.mirror_pos_end_m, truth, mirror, 1e-6))
      << "fix " << fix.pos_end_m.transpose() << " mirror " << fix.mirror_pos_end_m->transpose()
      << " expected " << truth.transpose() << " / " << mirror.transpose();
}

TEST(MultilaterationGeometry, TwoRepliesAtKnownDepthGiveBothCircleIntersections) {
  const LblConfig config = paper_square();
  for (const Vec3& truth : {Vec3(30, 60, 10), Vec3(70, 20, 4), Vec3(-40, 130, 18)}) {
    Ping ping = ping_from(config, truth, true);
    ping.twtt_s[2] = ping.twtt_s[3] = std::nan("");  // only B1 (0,0) and B2 (100,0) reply
    const OracleFix fix = solve_fix(config, ping);
    EXPECT_EQ(fix.replies_used, 2);
    expect_ambiguous_pair(
        fix, truth,
        mirror_across_line(truth, config.beacons[0].pos_end_m, config.beacons[1].pos_end_m));
  }
}

RC_GTEST_PROP(MultilaterationGeometry, CollinearBeaconsAtKnownDepthAnyOrientation, ()) {
  // 3 to 5 beacons on a random line, at different depths, anywhere (500 km too).
  const Vec3 origin(*gen_uniform(-5e5, 5e5), *gen_uniform(-5e5, 5e5), 0.0);
  const double heading = *gen_uniform(-M_PI, M_PI);
  const Vec3 dir(std::cos(heading), std::sin(heading), 0.0);
  LblConfig config;
  config.sound_speed_mps = mlat_test::kSoundSpeedMps;
  const int n = *rc::gen::inRange(3, 6);
  for (int i = 0; i < n; ++i) {
    Vec3 pos = origin + dir * (*gen_uniform(-200, 200));
    pos.z() = *gen_uniform(0, 20);
    config.beacons.push_back({mlat_test::beacon_id(i), pos});
  }
  const Vec3 side(-dir.y(), dir.x(), 0.0);
  const Vec3 truth = origin + dir * (*gen_uniform(-300, 300)) + side * (*gen_uniform(5, 300)) +
                     Vec3(0, 0, *gen_uniform(0, 20));
  const OracleFix fix = solve_fix(config, ping_from(config, truth, true));
  RC_PRE(fix.geometry != GeometryClass::kInsufficient);  // all beacons drawn at one point
  RC_ASSERT(fix.geometry == GeometryClass::kAmbiguous);
  RC_ASSERT(fix.mirror_pos_end_m.has_value());
  const Vec3 mirror = truth - 2.0 * side.dot(truth - origin) * side;
  RC_ASSERT(mlat_test::same_pair(fix.pos_end_m, *fix.mirror_pos_end_m, truth, mirror, 1e-6));
}

TEST(MultilaterationGeometry, CoplanarBeaconsWithoutDepthMirrorAboutTheirPlane) {
  const LblConfig config = paper_square();  // all four beacons at 10 m
  for (const Vec3& truth : {Vec3(30, 60, 4), Vec3(70, 20, 17), Vec3(-40, 130, 12)}) {
    const OracleFix fix = solve_fix(config, ping_from(config, truth, false));
    EXPECT_EQ(fix.solved_dims, 3);
    expect_ambiguous_pair(fix, truth, Vec3(truth.x(), truth.y(), 20.0 - truth.z()));
    // Primary rule: the shallower in-water solution (beacons are usually below).
    EXPECT_LT(fix.pos_end_m.z(), fix.mirror_pos_end_m->z());
  }
}

TEST(MultilaterationGeometry, APriorPicksTheNearerMirrorSolution) {
  const LblConfig config = paper_square();
  const Vec3 truth(30, 60, 17);
  Ping ping = ping_from(config, truth, false);
  ping.prior_pos_end_m = Vec3(31, 59, 15);
  const OracleFix fix = solve_fix(config, ping);
  EXPECT_EQ(fix.geometry, GeometryClass::kAmbiguous);
  EXPECT_LE((fix.pos_end_m - truth).norm(), 1e-6);
}

// The paper's own set-up without a depth sensor: vehicle and beacons all at
// 10 m. The mirror solutions coincide on the plane; the fix must converge
// there (not crawl along the flat normal direction) and stay usable.
TEST(MultilaterationGeometry, VehicleOnTheBeaconPlaneWithoutDepth) {
  const LblConfig config = paper_square();
  std::mt19937_64 rng(5);
  for (const double sigma_s : {0.0, 1e-5}) {
    for (const Vec3& truth : {Vec3(30, 60, 10), Vec3(5, 95, 10), Vec3(150, 40, 10)}) {
      const OracleFix fix = solve_fix(config, ping_from(config, truth, false, sigma_s, &rng));
      ASSERT_EQ(fix.termination, OracleTermination::kConverged) << fix.message;
      EXPECT_EQ(fix.geometry, GeometryClass::kAmbiguous);
      ASSERT_TRUE(fix.mirror_pos_end_m.has_value());
      // On the plane the range changes with the offset t only as t^2 / 2d, so
      // rounding of 1e-14 m in the ranges leaves t uncertain by ~1e-6 m, and
      // noise of 1.5 cm by ~0.5 m.
      const double tol_m = sigma_s == 0.0 ? 1e-5 : 0.5;
      EXPECT_LE((fix.pos_end_m - truth).norm(), tol_m) << fix.pos_end_m.transpose();
      EXPECT_LE(fix.iterations, 20);
      EXPECT_TRUE(std::isfinite(fix.hdop));  // horizontal is observable on the plane
    }
  }
}

TEST(MultilaterationGeometry, ThreeRepliesWithoutDepthAreAmbiguous) {
  const LblConfig config = mlat_test::tilted_array();  // any three beacons span a plane
  const Vec3 truth(40, 30, 9);
  Ping ping = ping_from(config, truth, false);
  ping.twtt_s[1] = std::nan("");
  const OracleFix fix = solve_fix(config, ping);
  ASSERT_EQ(fix.geometry, GeometryClass::kAmbiguous);
  // The mirror of the truth about the plane of beacons 0, 2, 3.
  const Vec3 a = config.beacons[0].pos_end_m, b = config.beacons[2].pos_end_m,
             c = config.beacons[3].pos_end_m;
  const Vec3 n = (b - a).cross(c - a).normalized();
  expect_ambiguous_pair(fix, truth, truth - 2.0 * n.dot(truth - a) * n);
}

TEST(MultilaterationGeometry, TooFewRepliesAreInsufficient) {
  const LblConfig config = paper_square();
  const Vec3 truth(30, 60, 10);
  const std::string nan = "nan";
  struct Case {
    std::vector<int> replying;
    bool with_depth;
  };
  for (const Case& c : {Case{{}, true}, Case{{2}, true}, Case{{}, false}, Case{{0, 3}, false}}) {
    Ping ping = ping_from(config, truth, c.with_depth);
    for (int i = 0; i < 4; ++i)
      if (std::find(c.replying.begin(), c.replying.end(), i) == c.replying.end())
        ping.twtt_s[i] = std::nan("");
    const OracleFix fix = solve_fix(config, ping);
    EXPECT_EQ(fix.geometry, GeometryClass::kInsufficient);
    EXPECT_EQ(fix.termination, OracleTermination::kTooFewReplies);
    EXPECT_FALSE(fix.usable);
    EXPECT_EQ(fix.replies_used, static_cast<int>(c.replying.size()));
    EXPECT_FALSE(fix.message.empty());
  }
}

TEST(MultilaterationGeometry, DegenerateArraysAreInsufficient) {
  // Without depth, beacons on one line leave a circle of solutions.
  LblConfig line;
  line.sound_speed_mps = mlat_test::kSoundSpeedMps;
  for (int i = 0; i < 4; ++i) line.beacons.push_back({"L", Vec3(25.0 * i, 10.0 * i, 5.0 * i)});
  const OracleFix a = solve_fix(line, ping_from(line, Vec3(10, 60, 8), false));
  EXPECT_EQ(a.geometry, GeometryClass::kInsufficient);
  EXPECT_FALSE(a.usable);
  // At known depth, beacons stacked on one vertical leave a circle too.
  LblConfig stack;
  stack.beacons = {{"S1", Vec3(5, 5, 2)}, {"S2", Vec3(5, 5, 18)}, {"S3", Vec3(5, 5, 10)}};
  const OracleFix b = solve_fix(stack, ping_from(stack, Vec3(40, 10, 8), true));
  EXPECT_EQ(b.geometry, GeometryClass::kInsufficient);
  EXPECT_FALSE(b.usable);
}

TEST(MultilaterationGeometry, FarOutsideTheSquareIsIllConditionedButExact) {
  const LblConfig config = paper_square();
  const Vec3 truth(2500, 1800, 10);
  const OracleFix fix = solve_fix(config, ping_from(config, truth, true));
  EXPECT_EQ(fix.geometry, GeometryClass::kIllConditioned) << fix.message;
  EXPECT_GT(fix.hdop, 10.0);
  EXPECT_TRUE(fix.usable);
  EXPECT_LE((fix.pos_end_m - truth).norm(), 1e-6);
  // The threshold is an option: raised above this HDOP, the same fix is well posed.
  OracleOptions lenient;
  lenient.hdop_threshold = 2.0 * fix.hdop;
  EXPECT_EQ(solve_fix(config, ping_from(config, truth, true), lenient).geometry,
            GeometryClass::kWellPosed);
}

// Nearly collinear beacons (the middle one 2 m off a 200 m line): full rank,
// and exact replies give the truth on either side.
TEST(MultilaterationGeometry, NearlyCollinearBeaconsExactRepliesEitherSide) {
  LblConfig config;
  config.sound_speed_mps = mlat_test::kSoundSpeedMps;
  config.beacons = {{"A", {0, 0, 10}}, {"B", {100, 2, 10}}, {"C", {200, 0, 10}}};
  for (const double side : {1.0, -1.0}) {
    for (const double x : {-50.0, 60.0, 140.0, 260.0}) {
      const Vec3 truth(x, side * 40.0, 6.0);
      const OracleFix fix = solve_fix(config, ping_from(config, truth, true));
      ASSERT_TRUE(fix.usable) << fix.message;
      EXPECT_LE((fix.pos_end_m - truth).norm(), 1e-6) << truth.transpose();
    }
  }
}

// With the middle beacon 0.5 m off the line and 1.5 cm range noise the
// linearised start is noise-amplified across the line and sometimes lands on
// the wrong side, where Ceres then finds the mirror's local minimum. The
// multi-start must never return that silently: either the fix is on the
// truth's side, or it is AMBIGUOUS with the mirror there. The control run
// (multi-start off) shows the case is hard, so the check has teeth.
TEST(MultilaterationGeometry, NearlyCollinearBeaconsNeverSilentlyOnTheWrongSide) {
  LblConfig config;
  config.sound_speed_mps = mlat_test::kSoundSpeedMps;
  const double offset_m = 0.5;
  config.beacons = {{"A", {0, 0, 10}}, {"B", {100, offset_m, 10}}, {"C", {200, 0, 10}}};
  OracleOptions multi, single;
  single.weak_geometry_ratio = 0.0;  // no mirror starts
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ux(-100, 300), uy(-80, 80);
  const auto side_of = [&](const Vec3& p) { return p.y() > offset_m / 2; };
  int silently_wrong = 0, control_wrong = 0;
  for (int k = 0; k < 1500; ++k) {
    const Vec3 truth(ux(rng), uy(rng), 6.0);
    if (std::abs(truth.y()) < 5.0) continue;  // too near the line to have a side
    const Ping ping = ping_from(config, truth, true, 1e-5, &rng);
    const OracleFix fix = solve_fix(config, ping, multi);
    ASSERT_TRUE(fix.usable) << fix.message;
    const bool right = side_of(fix.pos_end_m) == side_of(truth) ||
                       (fix.geometry == GeometryClass::kAmbiguous && fix.mirror_pos_end_m &&
                        side_of(*fix.mirror_pos_end_m) == side_of(truth));
    if (!right) ++silently_wrong;
    if (side_of(solve_fix(config, ping, single).pos_end_m) != side_of(truth)) ++control_wrong;
  }
  EXPECT_EQ(silently_wrong, 0);
  EXPECT_GT(control_wrong, 0) << "the control never failed: the case is not hard enough";
}

// A vehicle 6 m from the end beacon of an 870 m, nearly straight line: that
// beacon's range circle crosses the along-line constraint on both sides of
// the parallel through it, and on this noisy ping (a lblcheck fuzz
// reproducer) the far side fits better. The benchmark must return the better
// least-squares fit (before the per-beacon starts it returned the worse one,
// 3.7 m away, and counted a correct estimator as 3x worse than itself), and
// must not call a ping with two minima this close WELL_POSED.
TEST(MultilaterationGeometry, NearTheEndOfAThinLineTheBetterOfTheTwoNearBeaconFitsIsFound) {
  LblConfig config;
  config.sound_speed_mps = 1451.1232445421479;
  config.beacons = {{"B1", {0, -0.51115781981979158, 10}},
                    {"B2", {289.27349566664458, 7.9533249071617043, 10}},
                    {"B3", {578.54699133328916, 8.4961559070902659, 10}},
                    {"B4", {867.82048699993391, 8.5512549751491775, 10}}};
  Ping ping;
  ping.depth_m = 10;
  ping.twtt_s = {0.0087001133276877265, 0.39058374257584777, 0.78914875176263577,
                 1.1878558560673858};
  const auto sum_sq_m2 = [&](const Vec3& p) {
    double sum = 0.0;
    for (size_t i = 0; i < config.beacons.size(); ++i) {
      const double r = range_from_twtt_m(ping.twtt_s[i], config.sound_speed_mps, 0.0);
      sum += std::pow((p - config.beacons[i].pos_end_m).norm() - r, 2);
    }
    return sum;
  };
  const Vec3 truth_side(5.985, 1.491, 10);  // the worse local minimum, next to the truth
  const Vec3 far_side(6.055, -2.290, 10);   // the better one, across B1's parallel
  const OracleFix fix = solve_fix(config, ping);
  ASSERT_TRUE(fix.usable) << fix.message;
  EXPECT_LT((fix.pos_end_m - far_side).head<2>().norm(), 0.01) << fix.pos_end_m.transpose();
  EXPECT_LT(sum_sq_m2(fix.pos_end_m), sum_sq_m2(truth_side));
  EXPECT_NE(fix.geometry, GeometryClass::kWellPosed) << fix.message;
}

}  // namespace
}  // namespace lblcheck
