// The bottom plane fitted through soundings: exact through 3 points, least
// squares beyond, exactly flat for equal depths, and refusals naming the field.
#include <gtest/gtest.h>

#include <cmath>

#include "core/bathymetry.h"
#include "core/errors.h"

namespace lblcheck {
namespace {

TEST(Bathymetry, ThreePointsGiveThePlaneThroughThem) {
  const Bathymetry b = fit_bathymetry({{0.0, 0.0, 20.0}, {100.0, 0.0, 25.0}, {0.0, 100.0, 18.0}});
  EXPECT_NEAR(b.plane.depth0_m, 20.0, 1e-12);
  EXPECT_NEAR(b.plane.slope_x, 0.05, 1e-15);
  EXPECT_NEAR(b.plane.slope_y, -0.02, 1e-15);
  for (const auto& p : b.points) EXPECT_NEAR(b.plane.depth_at(p.x_m, p.y_m), p.depth_m, 1e-12);
  EXPECT_EQ(b.deepest_m(), 25.0);
  EXPECT_FALSE(b.plane.is_flat());
}

TEST(Bathymetry, MorePointsAreFittedByLeastSquares) {
  // Points on z = 30 + 0.03 x - 0.01 y, then one raised and one lowered by
  // the same amount at points symmetric about the centroid: the fit is the
  // plane's, with the residuals' mean 0.
  std::vector<BathymetryPoint> pts;
  for (double x : {-50.0, 0.0, 50.0})
    for (double y : {-50.0, 0.0, 50.0}) pts.push_back({x, y, 30.0 + 0.03 * x - 0.01 * y});
  const Bathymetry exact = fit_bathymetry(pts);
  EXPECT_NEAR(exact.plane.slope_x, 0.03, 1e-14);
  EXPECT_NEAR(exact.plane.slope_y, -0.01, 1e-14);
  EXPECT_NEAR(exact.plane.depth0_m, 30.0, 1e-12);
  pts[4].depth_m += 0.9;  // the centre: shifts only the intercept, by 0.9 / 9
  const Bathymetry noisy = fit_bathymetry(pts);
  EXPECT_NEAR(noisy.plane.depth0_m, 30.1, 1e-12);
  EXPECT_NEAR(noisy.plane.slope_x, 0.03, 1e-14);
}

TEST(Bathymetry, EqualDepthsGiveExactlyTheFlatBottom) {
  const Bathymetry b =
      fit_bathymetry({{3.0, 7.0, 20.0}, {150.0, 2.0, 20.0}, {9.0, 90.0, 20.0}, {70.0, 70.0, 20.0}});
  EXPECT_TRUE(b.plane.is_flat());
  EXPECT_EQ(b.plane.depth0_m, 20.0);
  EXPECT_EQ(b.plane.depth_at(1234.5, -77.0), 20.0);
}

TEST(Bathymetry, MirrorAndNormal) {
  const BottomPlane plane{20.0, 0.1, -0.05};
  const Vec3 n = plane.outward_normal();
  EXPECT_NEAR(n.norm(), 1.0, 1e-15);
  EXPECT_GT(n.z(), 0.0);  // out of the water is down, through the bottom
  const Vec3 p(10.0, -30.0, 8.0);
  const Vec3 m = plane.mirror(p);
  EXPECT_NEAR(plane.signed_distance_m(m), -plane.signed_distance_m(p), 1e-12);
  EXPECT_NEAR((plane.mirror(m) - p).norm(), 0.0, 1e-12);
  // The midpoint lies on the plane and the segment is along the normal.
  const Vec3 mid = 0.5 * (p + m);
  EXPECT_NEAR(mid.z(), plane.depth_at(mid.x(), mid.y()), 1e-12);
  EXPECT_NEAR(std::abs((m - p).normalized().dot(n)), 1.0, 1e-14);
  EXPECT_NEAR(plane.slope_deg(), std::atan(std::hypot(0.1, 0.05)) * 180.0 / M_PI, 1e-12);
}

TEST(Bathymetry, RefusesUnusablePointsNamingTheField) {
  const auto field_of = [](std::vector<BathymetryPoint> pts) {
    try {
      fit_bathymetry(std::move(pts));
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(field_of({{0, 0, 20}, {100, 0, 25}}), "bathymetry");
  EXPECT_EQ(field_of({{0, 0, 20}, {50, 50, 25}, {100, 100, 30}}), "bathymetry");  // collinear
  EXPECT_EQ(field_of({{0, 0, 20}, {0, 0, 25}, {0, 0, 30}}), "bathymetry");        // one place
  EXPECT_EQ(field_of({{0, 0, 20}, {100, 0, 25}, {0, 100, 0}}), "bathymetry[2].depth_m");
  EXPECT_EQ(field_of({{0, 0, 20}, {NAN, 0, 25}, {0, 100, 10}}), "bathymetry[1].x_m");
  EXPECT_EQ(field_of({{0, 0, 20}, {100, 0, 25}, {0, 100, 18}}), "accepted");
  // Nearly collinear but not quite is a plane (a long thin survey line).
  EXPECT_EQ(field_of({{0, 0, 20}, {1000, 0, 25}, {500, 1, 22}}), "accepted");
}

}  // namespace
}  // namespace lblcheck
