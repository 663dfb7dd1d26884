// Horizontal error statistics against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/error_stats.h"

namespace lblcheck {
namespace {

TEST(ErrorStats, CircularNormalRadiiAreTheClosedForms) {
  // Circular sigma: P(r <= R) = 1 - exp(-R^2 / 2 sigma^2), so
  // CEP50 = sigma sqrt(2 ln 2) and CEP95 = sigma sqrt(2 ln 20).
  const double sigma = 0.7;
  EXPECT_NEAR(circular_probability(sigma, sigma, sigma * std::sqrt(2 * std::log(2.0))), 0.5, 1e-12);
  // Four errors of length sigma sqrt 2 on the axes: second moments sigma^2 I.
  const double r = sigma * std::sqrt(2.0);
  std::vector<Eigen::Vector2d> errors{{r, 0}, {-r, 0}, {0, r}, {0, -r}};
  const HorizontalErrorStats s = horizontal_error_stats(errors);
  EXPECT_NEAR(s.cep50_m, sigma * std::sqrt(2 * std::log(2.0)), 1e-9);
  EXPECT_NEAR(s.cep95_m, sigma * std::sqrt(2 * std::log(20.0)), 1e-9);
  EXPECT_NEAR(s.drms2_m, 2 * sigma * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.median_m, r, 1e-12);
}

TEST(ErrorStats, LineErrorsAreAOneDimensionalNormal) {
  // All along x: CEP50 is the normal's 0.6745 sigma, CEP95 its 1.96 sigma.
  const std::vector<Eigen::Vector2d> errors{{2.0, 0}, {-2.0, 0}};
  const HorizontalErrorStats s = horizontal_error_stats(errors);
  EXPECT_NEAR(s.cep50_m, 2.0 * 0.674489750, 1e-6);
  EXPECT_NEAR(s.cep95_m, 2.0 * 1.959963985, 1e-6);
}

TEST(ErrorStats, PercentilesInterpolateAndSkipNonFinite) {
  std::vector<Eigen::Vector2d> errors;
  for (int k = 1; k <= 21; ++k) errors.push_back({0.0, static_cast<double>(k)});
  errors.push_back({std::nan(""), 0.0});
  const HorizontalErrorStats s = horizontal_error_stats(errors);
  EXPECT_EQ(s.count, 21);
  EXPECT_DOUBLE_EQ(s.median_m, 11.0);
  EXPECT_DOUBLE_EQ(s.p95_m, 20.0);  // (21 - 1) * 0.95 = 19: the 20th value
  EXPECT_TRUE(std::isnan(horizontal_error_stats({}).median_m));
}

TEST(ErrorStats, GaussianSamplesAgreeWithTheModel) {
  std::mt19937 rng(3);
  std::normal_distribution<double> nx(0.0, 1.0), ny(0.0, 0.4);
  std::vector<Eigen::Vector2d> errors;
  for (int i = 0; i < 40000; ++i) errors.push_back({nx(rng), ny(rng)});
  const HorizontalErrorStats s = horizontal_error_stats(errors);
  EXPECT_NEAR(s.cep50_m, s.median_m, 0.02);
  EXPECT_NEAR(s.cep95_m, s.p95_m, 0.04);
}

}  // namespace
}  // namespace lblcheck
