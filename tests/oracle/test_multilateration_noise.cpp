// Statistical consistency of the reported covariance (NEES), agreement of
// ceres::Covariance with the analytic sigma^2 (J^T J)^-1, the Cramer-Rao
// bound / DOP relation, and robust losses against one outlier reply.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "tests/oracle/test_multilateration_util.h"

namespace lblcheck {
namespace {

using mlat_test::ping_from;

// Mean NEES over many fixes of random positions (fixed seed) must lie in the
// 99 % interval of chi-square(trials * dof) / trials.
void expect_nees_consistent(const LblConfig& config, bool with_depth, int trials,
                            CovarianceSource source) {
  OracleOptions options;
  options.timing_sigma_s = 2e-5;
  options.covariance = source;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> where(0.0, 100.0), depth(1.0, 19.0);
  double nees_sum = 0.0;
  const int dof = with_depth ? 2 : 3;
  for (int t = 0; t < trials; ++t) {
    const Vec3 truth(where(rng), where(rng), depth(rng));
    const OracleFix fix = solve_fix(
        config, ping_from(config, truth, with_depth, options.timing_sigma_s, &rng), options);
    ASSERT_TRUE(fix.usable) << fix.message;
    ASSERT_EQ(fix.solved_dims, dof);
    const Eigen::VectorXd err = (fix.pos_end_m - truth).head(dof);
    const Eigen::MatrixXd cov = fix.covariance_m2.topLeftCorner(dof, dof);
    nees_sum += err.dot(cov.ldlt().solve(err));
  }
  const double k = static_cast<double>(trials) * dof;
  constexpr double kZ99 = 2.5758;  // two-sided 99 %
  EXPECT_GE(nees_sum, mlat_test::chi2_quantile(k, -kZ99)) << "covariance too pessimistic";
  EXPECT_LE(nees_sum, mlat_test::chi2_quantile(k, kZ99)) << "covariance too optimistic";
}

TEST(MultilaterationNoise, NeesIsChiSquareAtKnownDepthWithCeresCovariance) {
  expect_nees_consistent(mlat_test::paper_square(), true, 2000, CovarianceSource::kCeres);
}

TEST(MultilaterationNoise, NeesIsChiSquareIn3DWithAnalyticCovariance) {
  expect_nees_consistent(mlat_test::tilted_array(), false, 2000, CovarianceSource::kAnalytic);
}

// A covariance scaled by 4 (or a sigma convention off by 2) must fail the check.
TEST(MultilaterationNoise, NeesDetectsAWrongSigmaConvention) {
  const LblConfig config = mlat_test::paper_square();
  OracleOptions options;
  options.timing_sigma_s = 2e-5;
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> where(0.0, 100.0);
  double nees_sum = 0.0;
  const int trials = 500;
  for (int t = 0; t < trials; ++t) {
    const Vec3 truth(where(rng), where(rng), 10.0);
    // Noise on the round trip of sigma (i.e. one-way sigma / 2): half the assumed.
    const OracleFix fix = solve_fix(
        config, ping_from(config, truth, true, options.timing_sigma_s / 2, &rng), options);
    const Eigen::Vector2d err = (fix.pos_end_m - truth).head<2>();
    nees_sum += err.dot(fix.covariance_m2.topLeftCorner<2, 2>().ldlt().solve(err));
  }
  EXPECT_LT(nees_sum, mlat_test::chi2_quantile(2.0 * trials, -2.5758));
}

TEST(MultilaterationNoise, CeresCovarianceMatchesAnalyticJacobianForm) {
  const LblConfig config = mlat_test::tilted_array();
  std::mt19937_64 rng(3);
  OracleOptions ceres_options, analytic_options;
  analytic_options.covariance = CovarianceSource::kAnalytic;
  for (const bool with_depth : {true, false}) {
    for (const Vec3& truth : {Vec3(50, 50, 10), Vec3(5, 90, 3), Vec3(180, -40, 17)}) {
      const Ping ping = ping_from(config, truth, with_depth, 1e-5, &rng);
      const OracleFix a = solve_fix(config, ping, ceres_options);
      const OracleFix b = solve_fix(config, ping, analytic_options);
      ASSERT_TRUE(a.usable && b.usable);
      EXPECT_EQ(a.pos_end_m, b.pos_end_m);
      EXPECT_GT(a.covariance_m2.norm(), 0.0);
      EXPECT_LE((a.covariance_m2 - b.covariance_m2).norm(), 1e-8 * b.covariance_m2.norm())
          << a.covariance_m2 << "\nvs\n"
          << b.covariance_m2;
      if (with_depth) {
        EXPECT_EQ(a.covariance_m2.row(2).norm(), 0.0);  // depth taken as exact
      }
    }
  }
}

TEST(MultilaterationNoise, CramerRaoBoundIsRangeSigmaTimesDop) {
  const LblConfig config = mlat_test::paper_square();
  OracleOptions options;
  options.timing_sigma_s = 3e-5;
  const OracleFix fix = solve_fix(config, ping_from(config, Vec3(20, 70, 10), true), options);
  const double sigma_r = config.sound_speed_mps * options.timing_sigma_s;  // one-way convention
  EXPECT_DOUBLE_EQ(fix.range_sigma_m, sigma_r);
  EXPECT_NEAR(fix.crb_horizontal_m, sigma_r * fix.hdop, 1e-12);
  EXPECT_NEAR(fix.crb_horizontal_m, std::sqrt(fix.covariance_m2.topLeftCorner<2, 2>().trace()),
              1e-9);
  // At the centre of the square, at beacon depth, the four lines of sight
  // are at 90 degrees: H^T H = 2 I, so HDOP = sqrt(1/2 + 1/2) = 1.
  const OracleFix centre = solve_fix(config, ping_from(config, Vec3(50, 50, 10), true), options);
  EXPECT_NEAR(centre.hdop, 1.0, 1e-9);
  EXPECT_EQ(centre.geometry, GeometryClass::kWellPosed);
}

// Six beacons, one reply 15 m long (a late multipath arrival): a robust loss
// must cut the error of the plain least-squares fix.
TEST(MultilaterationNoise, RobustLossResistsOneOutlierReply) {
  LblConfig config;
  config.sound_speed_mps = mlat_test::kSoundSpeedMps;
  for (int i = 0; i < 6; ++i) {
    const double a = i * M_PI / 3.0;
    config.beacons.push_back(
        {mlat_test::beacon_id(i), Vec3(100 * std::cos(a), 100 * std::sin(a), 10)});
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> where(-60.0, 60.0);
  double err_none = 0.0, err_huber = 0.0, err_cauchy = 0.0;
  const int trials = 20;
  for (int t = 0; t < trials; ++t) {
    const Vec3 truth(where(rng), where(rng), 8.0);
    Ping ping = ping_from(config, truth, true, 1e-5, &rng);
    const int bad = t % 6;
    ping.twtt_s[bad] += 2.0 * 15.0 / config.sound_speed_mps;
    OracleOptions options;
    const OracleFix plain = solve_fix(config, ping, options);
    options.loss = RobustLoss::kHuber;
    const OracleFix huber = solve_fix(config, ping, options);
    options.loss = RobustLoss::kCauchy;
    const OracleFix cauchy = solve_fix(config, ping, options);
    ASSERT_TRUE(plain.usable && huber.usable && cauchy.usable);
    err_none += (plain.pos_end_m - truth).norm() / trials;
    err_huber += (huber.pos_end_m - truth).norm() / trials;
    err_cauchy += (cauchy.pos_end_m - truth).norm() / trials;
    // The robust fix leaves the outlier with the largest residual, by far.
    const auto& r = cauchy.residuals_m;
    const int worst = static_cast<int>(
        std::max_element(r.begin(), r.end(),
                         [](double a, double b) { return std::abs(a) < std::abs(b); }) -
        r.begin());
    EXPECT_EQ(cauchy.beacons_used[worst], bad);
  }
  EXPECT_LT(err_huber, 0.5 * err_none);
  EXPECT_LT(err_cauchy, 0.2 * err_none);
}

}  // namespace
}  // namespace lblcheck
