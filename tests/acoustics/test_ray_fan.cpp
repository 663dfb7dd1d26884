// The fans and the Gaussian weights: the spacing that C and a imply, and
// the sum of the weights around an eigen-ray (the paper: "is unity").
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

#include "acoustics/grt_options.h"
#include "acoustics/ray_fan.h"
#include "tests/support/math_constants.h"

namespace lblcheck {
namespace {

using test_support::kDeg;
using test_support::kPi;

struct WeightSums {
  double quadrature = 0.0;  // sum of W dOmega / Omega_0
  double raw = 0.0;         // sum of W alone (the paper's formula, one ray = one unit)
};

// Over the whole fan, around the direction (declination, azimuth).
WeightSums weight_sums(const RayFan& fan, const GrtOptions& o, double dec, double az) {
  WeightSums s;
  const double omega0 = o.solid_angle_per_ray_sr();
  int first = 0, last = 0;
  fan.rows_between(dec - o.q_max_rad(), dec + o.q_max_rad(), first, last);
  for (int k = first; k < last; ++k) {
    const FanRow& row = fan.rows[static_cast<size_t>(k)];
    for (int m = 0; m < row.azimuth_count; ++m) {
      const double phi = m * row.azimuth_step_rad - az;
      const double c = std::sin(row.declination_rad) * std::sin(dec) +
                       std::cos(row.declination_rad) * std::cos(dec) * std::cos(phi);
      const double w = o.weight(std::acos(std::fmin(1.0, c)));
      if (w < o.min_weight) continue;
      s.quadrature += w * row.cell_solid_angle_sr / omega0;
      s.raw += w;
    }
  }
  return s;
}

TEST(GrtWeights, PaperConstantsImplyOneDegreeSpacing) {
  const GrtOptions o;  // C = 0.2841, a = 2930
  // C sum exp(-a q^2) over a grid of spacing d ~ C pi / (a d^2) = 1.
  EXPECT_NEAR(o.spacing_rad() / kDeg, 1.0, 1e-4);
  // The circle of reach: W = 6e-6 at q = sqrt(ln(C / 6e-6) / a) ~ 0.0606 rad.
  EXPECT_NEAR(o.q_max_rad(), 0.0606, 1e-4);
  EXPECT_NEAR(o.weight(o.q_max_rad()), 6e-6, 1e-12);
  const RayFan fan = make_fan(FanKind::kUniform, o.spacing_rad());
  EXPECT_EQ(fan.rows.size(), 180u);
  EXPECT_EQ(fan.ray_count(), 180u * 360u);
}

TEST(GrtWeights, CellsTileTheSphere) {
  for (FanKind kind : {FanKind::kUniform, FanKind::kEqualSolidAngle}) {
    for (double spacing_deg : {0.5, 1.0, 2.5}) {
      const RayFan fan = make_fan(kind, spacing_deg * kDeg);
      double total = 0.0;
      for (const FanRow& r : fan.rows) total += r.azimuth_count * r.cell_solid_angle_sr;
      EXPECT_NEAR(total, 4.0 * kPi, 1e-12) << to_string(kind) << " " << spacing_deg;
    }
  }
  // The equal-solid-angle fan needs about 4 pi / d^2 rays, the uniform 2 pi^2 / d^2.
  EXPECT_NEAR(make_fan(FanKind::kEqualSolidAngle, kDeg).ray_count(), 4.0 * kPi / (kDeg * kDeg),
              30.0);
}

// Away from the vertical the quadrature sum is 1 to 5e-4 for both fans; the
// raw sum is 1 / cos(declination) for the uniform fan (its rays crowd toward
// the poles) and ~1 for the equal-solid-angle fan.
RC_GTEST_PROP(GrtWeights, SumAroundAnEigenRayIsOne, ()) {
  const GrtOptions o;
  static const RayFan uniform = make_fan(FanKind::kUniform, o.spacing_rad());
  static const RayFan equal = make_fan(FanKind::kEqualSolidAngle, o.spacing_rad());
  const double dec = *rc::gen::inRange(-850, 850) * 0.1 * kDeg;
  const double az = *rc::gen::inRange(0, 3600) * 0.1 * kDeg;
  const WeightSums u = weight_sums(uniform, o, dec, az);
  const WeightSums e = weight_sums(equal, o, dec, az);
  RC_ASSERT(std::abs(u.quadrature - 1.0) < 5e-4);
  RC_ASSERT(std::abs(e.quadrature - 1.0) < 5e-4);
  RC_ASSERT(std::abs(u.raw * std::cos(dec) - 1.0) < 2e-2);
  if (std::abs(dec) < 80.0 * kDeg) RC_ASSERT(std::abs(e.raw - 1.0) < 1e-2);
}

// Near the vertical the rings around the pole sample a Gaussian as wide as
// their spacing: the quadrature over-counts by up to ~9 % at the pole, less
// with a finer fan. This is what drives GRT's error close to a beacon, where
// the many-bounce eigen-rays leave almost vertically (docs/grt.md).
TEST(GrtWeights, QuadratureErrorNearTheVerticalShrinksWithSpacing) {
  GrtOptions o;
  const RayFan coarse = make_fan(FanKind::kUniform, o.spacing_rad());
  const double at_pole = weight_sums(coarse, o, 89.9 * kDeg, 0.0).quadrature;
  EXPECT_GT(at_pole, 1.05);
  EXPECT_LT(at_pole, 1.10);
  EXPECT_NEAR(weight_sums(coarse, o, 85.0 * kDeg, 0.0).quadrature, 1.0, 2e-4);
  // Second order: halving the spacing divides the error by about 4.
  o.ray_spacing_deg = 0.5;
  const RayFan fine = make_fan(FanKind::kUniform, o.spacing_rad());
  const double fine_at_pole = weight_sums(fine, o, 89.9 * kDeg, 0.0).quadrature;
  EXPECT_GT(fine_at_pole, 1.0);
  EXPECT_LT(fine_at_pole - 1.0, (at_pole - 1.0) / 3.0);
}

}  // namespace
}  // namespace lblcheck
