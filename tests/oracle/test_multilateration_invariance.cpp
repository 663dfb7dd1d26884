// Frame properties of the oracle: the fix does not depend on the order of the
// beacons, and moves with the array under translation (UTM-sized offsets
// included: the problem is centred internally) and rotation.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>

#include "tests/oracle/test_multilateration_util.h"

namespace lblcheck {
namespace {

using mlat_test::gen_uniform;

// Noisy pings: invariance must hold for the least-squares fix, not only for
// exact replies where every formulation agrees.
constexpr double kSigmaS = 2e-5;
// Agreement required: 1e-6 m plus 1e-4 of the fix's own standard deviation.
// Along a weakly observed direction (vertical outside the array, VDOP ~30)
// Gauss-Newton converges only linearly on noisy replies, so the fix is known
// to the solver's tolerance times the DOP, not to rounding.
double same_fix_tol_m(const OracleFix& fix) {
  const double trace = fix.covariance_m2.trace();
  return 1e-6 + (std::isfinite(trace) ? 1e-4 * std::sqrt(trace) : 0.0);
}

RC_GTEST_PROP(MultilaterationInvariance, BeaconOrderDoesNotMatter, ()) {
  LblConfig config = mlat_test::paper_square();
  config.beacons.push_back({"B5", {50, -30, 4}});
  config.beacons.push_back({"B6", {140, 60, 16}});
  const bool with_depth = *rc::gen::arbitrary<bool>();
  std::mt19937_64 rng(*rc::gen::inRange(0, 1 << 30));
  const Vec3 truth(*gen_uniform(-50, 150), *gen_uniform(-50, 150), *gen_uniform(1, 19));
  Ping ping = mlat_test::ping_from(config, truth, with_depth, kSigmaS, &rng);
  if (*rc::gen::arbitrary<bool>()) ping.twtt_s[*rc::gen::inRange(0, 6)] = std::nan("");
  std::vector<int> order(config.beacons.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 shuffler(*rc::gen::inRange(0, 1 << 30));
  std::shuffle(order.begin(), order.end(), shuffler);
  LblConfig permuted = config;
  Ping permuted_ping = ping;
  for (size_t i = 0; i < order.size(); ++i) {
    permuted.beacons[i] = config.beacons[order[i]];
    permuted_ping.twtt_s[i] = ping.twtt_s[order[i]];
  }
  const OracleFix a = solve_fix(config, ping);
  const OracleFix b = solve_fix(permuted, permuted_ping);
  RC_ASSERT(a.geometry == b.geometry);
  RC_ASSERT(a.usable == b.usable);
  RC_ASSERT((a.pos_end_m - b.pos_end_m).norm() <= same_fix_tol_m(a));
  RC_ASSERT(std::abs(a.hdop - b.hdop) <= 1e-6 * a.hdop);
  // Residuals follow their beacons.
  for (size_t i = 0; i < b.beacons_used.size(); ++i) {
    const int original = order[b.beacons_used[i]];
    const auto it = std::find(a.beacons_used.begin(), a.beacons_used.end(), original);
    RC_ASSERT(it != a.beacons_used.end());
    RC_ASSERT(std::abs(a.residuals_m[it - a.beacons_used.begin()] - b.residuals_m[i]) <=
              same_fix_tol_m(a));
  }
}

RC_GTEST_PROP(MultilaterationInvariance, TranslationIncludingUtmOffsets, ()) {
  const LblConfig config =
      *rc::gen::arbitrary<bool>() ? mlat_test::paper_square() : mlat_test::tilted_array();
  const bool with_depth = *rc::gen::arbitrary<bool>();
  // UTM eastings/northings are up to ~800 km / 10000 km; 500 km in x and y
  // already costs 9 decimal digits of a naive (uncentred) formulation. The z
  // offset stays >= 0 so that no mirror solution crosses the sea surface,
  // which would change the (documented, physical) choice of the primary.
  const Vec3 offset(*gen_uniform(-5e5, 5e5), *gen_uniform(-5e5, 5e5), *gen_uniform(0, 5));
  std::mt19937_64 rng(*rc::gen::inRange(0, 1 << 30));
  const Vec3 truth(*gen_uniform(-50, 150), *gen_uniform(-50, 150), *gen_uniform(1, 19));
  const Ping ping = mlat_test::ping_from(config, truth, with_depth, kSigmaS, &rng);
  Ping moved_ping = ping;
  if (moved_ping.depth_m) *moved_ping.depth_m += offset.z();
  const LblConfig moved = mlat_test::transformed(config, Eigen::Matrix3d::Identity(), offset);
  const OracleFix a = solve_fix(config, ping);
  const OracleFix b = solve_fix(moved, moved_ping);
  RC_ASSERT(a.geometry == b.geometry);
  if (a.mirror_pos_end_m) {
    RC_ASSERT(b.mirror_pos_end_m.has_value());
    RC_ASSERT(mlat_test::same_pair(a.pos_end_m + offset, *a.mirror_pos_end_m + offset, b.pos_end_m,
                                   *b.mirror_pos_end_m, 1e-6));
  } else {
    RC_ASSERT((a.pos_end_m + offset - b.pos_end_m).norm() <= 1e-6);
  }
  if (!a.mirror_pos_end_m)
    RC_ASSERT(mlat_test::same_covariance(a.covariance_m2, b.covariance_m2, 1e-6));
}

// Rotations about the vertical keep a depth reading meaningful; without depth
// (tilted array) any rotation is allowed.
RC_GTEST_PROP(MultilaterationInvariance, Rotation, ()) {
  const bool with_depth = *rc::gen::arbitrary<bool>();
  const LblConfig config = with_depth ? mlat_test::paper_square() : mlat_test::tilted_array();
  Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(*gen_uniform(-M_PI, M_PI), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (!with_depth) {
    const Eigen::Vector3d axis(*gen_uniform(-1, 1), *gen_uniform(-1, 1), *gen_uniform(-1, 1));
    RC_PRE(axis.norm() > 0.1);
    rotation = Eigen::AngleAxisd(*gen_uniform(-M_PI, M_PI), axis.normalized()).toRotationMatrix();
  }
  std::mt19937_64 rng(*rc::gen::inRange(0, 1 << 30));
  const Vec3 truth(*gen_uniform(-50, 150), *gen_uniform(-50, 150), *gen_uniform(1, 19));
  const Ping ping = mlat_test::ping_from(config, truth, with_depth, kSigmaS, &rng);
  const OracleFix a = solve_fix(config, ping);
  const OracleFix b = solve_fix(mlat_test::transformed(config, rotation, Vec3::Zero()), ping);
  // A tilt changes what is horizontal, hence HDOP and possibly the class.
  if (with_depth) RC_ASSERT(a.geometry == b.geometry);
  RC_ASSERT((rotation * a.pos_end_m - b.pos_end_m).norm() <= same_fix_tol_m(a));
  const Eigen::Matrix3d rotated_cov = rotation * a.covariance_m2 * rotation.transpose();
  RC_ASSERT(mlat_test::same_covariance(rotated_cov, b.covariance_m2, 1e-6));
  RC_ASSERT(std::abs(a.gdop - b.gdop) <= 1e-6 * a.gdop);
  if (with_depth) RC_ASSERT(std::abs(a.hdop - b.hdop) <= 1e-6 * a.hdop);
}

}  // namespace
}  // namespace lblcheck
