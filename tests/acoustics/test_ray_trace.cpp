// The ray tracer against closed forms: straight zig-zags in isovelocity
// water, and circular arcs in a linear gradient checked against the
// hyperbolic-geometry travel time, which does not use the tracer's formulas.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

#include "acoustics/ray_trace.h"
#include "grt_test_util.h"
#include "tests/support/math_constants.h"

namespace lblcheck {
namespace {

using test_support::kDeg;

TEST(RayTrace, IsovelocityRayIsAStraightLineInTheUnfoldedPlane) {
  const LayeredWater water = make_layered_water(Waveguide{});  // 20 m, 1535 m/s
  RayLimits limits;
  limits.max_reflections = 10;
  limits.max_range_m = 1e4;
  const double zs = 7.0, theta = 25.0 * kDeg;
  const RayPath ray = trace_ray(water, zs, theta, limits);
  ASSERT_EQ(ray.end, RayEnd::kReflections);
  // Start, 10 reflections, and the 11th meeting with a boundary where it stops.
  ASSERT_EQ(ray.nodes.size(), 12u);
  for (size_t i = 0; i < ray.nodes.size(); ++i) {
    const RayNode& n = ray.nodes[i];
    // Unfolded: every node on the line Z = zs + rho tan(theta).
    EXPECT_NEAR(n.z_unf_m, zs + n.rho_m * std::tan(theta), 1e-9) << i;
    EXPECT_NEAR(n.s_m, std::hypot(n.rho_m, n.z_unf_m - zs), 1e-9) << i;
    EXPECT_NEAR(n.t_s, n.s_m / 1535.0, 1e-14) << i;
    if (i > 0) {
      // First the bottom (heading down), then alternately.
      const int k = static_cast<int>(i);
      EXPECT_NEAR(n.z_unf_m, (k == 11 ? 11 : k) * 20.0, 1e-9) << i;
    }
  }
  const RayNode& last_reflected = ray.nodes[10];
  EXPECT_EQ(last_reflected.bottom_bounces, 5);
  EXPECT_EQ(last_reflected.surface_bounces, 5);
  EXPECT_DOUBLE_EQ(last_reflected.amplitude, std::pow(-1.0, 5));
}

TEST(RayTrace, AmplitudeFractionStopsTheRay) {
  Waveguide w;
  w.bottom_reflection = 0.5;
  w.surface_reflection = -0.5;
  const LayeredWater water = make_layered_water(w);
  RayLimits limits;
  limits.max_reflections = 100;
  limits.min_amplitude_fraction = 0.01;  // 0.5^7 < 0.01 < 0.5^6
  const RayPath ray = trace_ray(water, 10.0, 30.0 * kDeg, limits);
  EXPECT_EQ(ray.end, RayEnd::kAmplitude);
  EXPECT_EQ(ray.nodes.back().bounces(), 7);
}

// Every point of a ray that has not yet reflected lies on the circle through
// the source: its travel time must be the closed-form one, also after the
// ray has turned (water deep enough that it refracts before the bottom).
RC_GTEST_PROP(RayTrace, LinearGradientTimeMatchesClosedForm, ()) {
  const double g = *rc::gen::element(0.05, 0.5, -0.3);
  const double c0 = 1480.0;
  const Waveguide w = test::gradient_water(4000.0, c0, g);
  const LayeredWater water = make_layered_water(w);
  const double zs = *rc::gen::inRange(500, 3500);
  const double theta = *rc::gen::inRange(-700, 700) * 0.1 * kDeg;
  RayLimits limits;
  limits.max_reflections = 0;
  limits.max_range_m = 3000.0;
  const RayPath ray = trace_ray(water, zs, theta, limits);
  const double c_s = c0 + g * zs;
  for (int i = 1; i <= 30; ++i) {
    const double rho = 3000.0 * i / 30.0;
    const RayAtRange at = ray_at_range(ray, rho);
    if (!at.reached || at.extrapolated) break;
    const double z = at.z_unf_m;  // no reflection yet: unfolded = physical
    const double t = test::linear_gradient_time_s(g, c_s, c0 + g * z, rho, z - zs);
    RC_ASSERT(std::abs(at.t_s - t) < 1e-9 * t + 1e-12);
    // Snell's law: cos(theta) / c is the same everywhere on the ray.
  }
  for (const RayNode& n : ray.nodes)
    RC_ASSERT(std::abs(n.seg.cos_t / n.seg.c_mps - ray.p_s_per_m) < 1e-15);
}

TEST(RayTrace, TurningRayComesBackUpInADownwardIncreasingProfile) {
  const Waveguide w = test::gradient_water(4000.0, 1480.0, 0.2);
  const LayeredWater water = make_layered_water(w);
  RayLimits limits;
  limits.max_reflections = 0;
  limits.max_range_m = 20000.0;
  const RayPath ray = trace_ray(water, 1000.0, 5.0 * kDeg, limits);
  int turns = 0;
  for (const auto& n : ray.nodes) turns = std::max(turns, n.turns);
  EXPECT_GE(turns, 1);
  // The turning depth is where c = c_source / cos(theta0).
  const double c_turn = (1480.0 + 0.2 * 1000.0) / std::cos(5.0 * kDeg);
  const double z_turn = (c_turn - 1480.0) / 0.2;
  double z_max = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const RayAtRange at = ray_at_range(ray, 10.0 * i);
    if (at.reached && !at.extrapolated) z_max = std::max(z_max, at.z_unf_m);
  }
  EXPECT_NEAR(z_max, z_turn, 0.05);
}

TEST(RayTrace, CollinearLayersTraceLikeOneLayer) {
  Waveguide one = test::gradient_water(20.0, 1500.0, 0.4);
  one.sound_speed.depth_m = {0.0, 20.0};
  one.sound_speed.speed_mps = {1500.0, 1508.0};
  Waveguide many = one;
  many.sound_speed.depth_m = {0.0, 3.0, 9.5, 14.0, 20.0};
  many.sound_speed.speed_mps = {1500.0, 1501.2, 1503.8, 1505.6, 1508.0};
  RayLimits limits;
  limits.max_reflections = 6;
  limits.max_range_m = 500.0;
  for (double theta_deg : {-40.0, -3.0, 0.0, 2.0, 35.0}) {
    const RayPath a = trace_ray(make_layered_water(one), 8.0, theta_deg * kDeg, limits);
    const RayPath b = trace_ray(make_layered_water(many), 8.0, theta_deg * kDeg, limits);
    for (double rho = 5.0; rho < 400.0; rho += 37.0) {
      const RayAtRange x = ray_at_range(a, rho), y = ray_at_range(b, rho);
      ASSERT_EQ(x.reached, y.reached);
      if (!x.reached) continue;
      EXPECT_NEAR(x.z_unf_m, y.z_unf_m, 1e-8) << theta_deg << " " << rho;
      EXPECT_NEAR(x.t_s, y.t_s, 1e-12) << theta_deg << " " << rho;
    }
  }
}

TEST(RayTrace, ClosestApproachOfAStraightRay) {
  const LayeredWater water = make_layered_water(Waveguide{});
  RayLimits limits;
  limits.max_reflections = 4;
  limits.max_range_m = 300.0;
  const double zs = 10.0, theta = 12.0 * kDeg;
  const RayPath ray = trace_ray(water, zs, theta, limits);
  // A target off the unfolded line: projection and perpendicular distance.
  const double rho = 60.0, z = 25.0;
  const RayApproach ca = closest_approach(ray, rho, z);
  ASSERT_TRUE(ca.found);
  const double along = rho * std::cos(theta) + (z - zs) * std::sin(theta);
  const double across = std::abs(-rho * std::sin(theta) + (z - zs) * std::cos(theta));
  EXPECT_NEAR(ca.s_m, along, 1e-9);
  EXPECT_NEAR(ca.miss_m, across, 1e-9);
  EXPECT_NEAR(ca.t_s, along / 1535.0, 1e-13);
  EXPECT_EQ(ca.bottom_bounces, 1);  // Z = 25 lies in the first (mirrored) copy
  // Behind the source: no approach.
  EXPECT_FALSE(closest_approach(ray, -50.0, zs).found);
}

}  // namespace
}  // namespace lblcheck
