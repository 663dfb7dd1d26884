// The image method of a wedge (flat surface, tilted plane bottom) against
// closed forms: zero slope is the flat image method, one bottom bounce is
// the source mirrored across the tilted plane, swapping source and receiver
// changes nothing, and a wedge of angle pi / N has exactly 2 N eigen-rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "acoustics/image_method.h"
#include "acoustics/wedge_images.h"
#include "core/bathymetry.h"
#include "core/errors.h"

namespace lblcheck {
namespace {

Waveguide sloping_water(const BottomPlane& plane, double c_mps = 1500.0) {
  Waveguide w;
  w.sound_speed.speed_mps = {c_mps};
  w.bathymetry = Bathymetry{{}, plane};
  w.depth_m = plane.depth0_m;
  return w;
}

using Key = std::tuple<int, int, double>;  // surface, bottom, path
std::vector<Key> keys(const Arrivals& a) {
  std::vector<Key> out;
  for (const Arrival& x : a) out.emplace_back(x.surface_bounces, x.bottom_bounces, x.path_m);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(WedgeImages, ZeroSlopeIsTheFlatImageMethod) {
  Waveguide flat;
  flat.sound_speed.speed_mps = {1500.0};
  const BottomPlane level{20.0, 0.0, 0.0};
  const Vec3 s(3.0, -4.0, 7.5), r(61.0, 22.0, 13.0);
  const Arrivals expected = image_arrivals(flat, s, r, 12);
  std::vector<WedgeImage> images;
  wedge_images_into(level, s, r, 12, images);
  ASSERT_EQ(images.size(), expected.size());
  Arrivals from_images;
  for (const WedgeImage& w : images) {
    EXPECT_TRUE(w.valid);  // every image of a flat waveguide is an eigen-ray
    from_images.push_back({0.0, w.path_m, 0.0, w.surface_bounces, w.bottom_bounces});
  }
  const auto a = keys(from_images), b = keys(expected);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::get<0>(a[i]), std::get<0>(b[i]));
    EXPECT_EQ(std::get<1>(a[i]), std::get<1>(b[i]));
    EXPECT_NEAR(std::get<2>(a[i]), std::get<2>(b[i]), 1e-9 * std::get<2>(b[i]));
  }
  // A bottom barely tilted: the wedge's arrivals, through image_arrivals,
  // are the flat ones to the tilt's effect (1e-12 over 100 m).
  const Arrivals tilted = image_arrivals(sloping_water({20.0, 1e-14, 0.0}), s, r, 12);
  ASSERT_EQ(tilted.size(), expected.size());
  for (size_t i = 0; i < tilted.size(); ++i) {
    EXPECT_NEAR(tilted[i].time_s, expected[i].time_s, 1e-12);
    EXPECT_EQ(tilted[i].bounces(), expected[i].bounces());
    EXPECT_NEAR(tilted[i].amplitude, expected[i].amplitude, 1e-12);
  }
}

TEST(WedgeImages, OneBottomBounceIsTheSourceMirroredAcrossTheTiltedPlane) {
  // z = 20 + 0.1 x: the normal is (-0.1, 0, 1) / sqrt(1.01) and S = (0, 0, 10)
  // lies 10 / sqrt(1.01) above the plane, so its mirror is
  // S + 2 (10 / 1.01) (-0.1, 0, 1) = (-2 / 1.01, 0, 10 + 20 / 1.01).
  const BottomPlane plane{20.0, 0.1, 0.0};
  const Vec3 s(0.0, 0.0, 10.0), r(50.0, 10.0, 12.0);
  const Vec3 mirrored(-2.0 / 1.01, 0.0, 10.0 + 20.0 / 1.01);
  const double expected_m = (mirrored - r).norm();
  const Arrivals a = image_arrivals(sloping_water(plane), s, r, 3);
  const auto one = std::find_if(a.begin(), a.end(), [](const Arrival& x) {
    return x.surface_bounces == 0 && x.bottom_bounces == 1;
  });
  ASSERT_NE(one, a.end());
  EXPECT_NEAR(one->path_m, expected_m, 1e-12);
  EXPECT_NEAR(one->time_s, expected_m / 1500.0, 1e-9);
  EXPECT_NEAR(one->amplitude, 1.0 / expected_m, 1e-15);
  // Fermat: the path through the reflection point on the plane has that
  // length, and no other point of the plane gives a shorter one.
  const Vec3 p =
      mirrored + ((mirrored.z() - 20.0 - 0.1 * mirrored.x()) /
                  (mirrored.z() - 20.0 - 0.1 * mirrored.x() - (r.z() - 20.0 - 0.1 * r.x()))) *
                     (r - mirrored);
  EXPECT_NEAR(p.z(), plane.depth_at(p.x(), p.y()), 1e-12);
  EXPECT_NEAR((p - s).norm() + (r - p).norm(), expected_m, 1e-12);
  for (double dx : {-0.5, 0.5})
    for (double dy : {-0.5, 0.5}) {
      const Vec3 q(p.x() + dx, p.y() + dy, plane.depth_at(p.x() + dx, p.y() + dy));
      EXPECT_GT((q - s).norm() + (r - q).norm(), expected_m);
    }
  // The direct path and the surface bounce do not see the slope.
  EXPECT_NEAR(a.front().path_m, (r - s).norm(), 1e-12);
  const auto surface = std::find_if(a.begin(), a.end(), [](const Arrival& x) {
    return x.surface_bounces == 1 && x.bottom_bounces == 0;
  });
  ASSERT_NE(surface, a.end());
  EXPECT_NEAR(surface->path_m, (Vec3(s.x(), s.y(), -s.z()) - r).norm(), 1e-12);
}

TEST(WedgeImages, Reciprocity) {
  const Waveguide w = sloping_water({18.0, 0.06, -0.04});
  const Vec3 s(5.0, 40.0, 4.0), r(120.0, -15.0, 16.0);
  const auto ab = keys(image_arrivals(w, s, r, 10)), ba = keys(image_arrivals(w, r, s, 10));
  ASSERT_EQ(ab.size(), ba.size());
  for (size_t i = 0; i < ab.size(); ++i) {
    EXPECT_EQ(std::get<0>(ab[i]), std::get<0>(ba[i]));
    EXPECT_EQ(std::get<1>(ab[i]), std::get<1>(ba[i]));
    EXPECT_NEAR(std::get<2>(ab[i]), std::get<2>(ba[i]), 1e-9);
  }
}

// A wedge of angle pi / N: the images of the source form the dihedral group
// of order 2 N, each seen from every point inside along exactly one path, so
// there are 2 N eigen-rays whatever the bounce limit.
TEST(WedgeImages, AWedgeOfAnglePiOverNHasTwoNEigenRays) {
  for (int n : {3, 4, 6, 9}) {
    const double slope = std::tan(std::numbers::pi / n);
    const BottomPlane apex_on_y_axis{0.0, slope, 0.0};  // z = slope x: water at x > 0
    const Vec3 s(30.0, 0.0, 0.31 * slope * 30.0), r(47.0, 12.0, 0.77 * slope * 47.0);
    for (int max_bounces : {2 * n, 40}) {
      std::vector<WedgeImage> images;
      wedge_images_into(apex_on_y_axis, s, r, max_bounces, images);
      const auto valid =
          std::count_if(images.begin(), images.end(), [](const WedgeImage& w) { return w.valid; });
      EXPECT_EQ(valid, 2 * n) << "N = " << n << ", max_bounces " << max_bounces;
      // The valid images are distinct and all lie on the circle (about the
      // apex line) through the source.
      for (const WedgeImage& w : images) {
        if (!w.valid) continue;
        EXPECT_NEAR(std::hypot(w.image_end_m.x(), w.image_end_m.z()), std::hypot(s.x(), s.z()),
                    1e-9);
        EXPECT_NEAR(w.image_end_m.y(), s.y(), 1e-9);
      }
    }
  }
}

// Any wedge angle alpha, in the plane across the apex: unfolding the wedge
// about its apex puts the images at polar angles 2 m alpha +- phi_s (phi
// from the surface), and an image is seen from the receiver at angle phi_r
// along a straight line inside the unfolded wedges exactly when the two
// directions are less than pi apart. The eigen-rays are those images, with
// lengths from the law of cosines (plus the offset along the apex line).
// (Positions keep phi_s + phi_r away from 1, where a line through the apex
// itself makes two images coincide.)
TEST(WedgeImages, AnyWedgeAngleMatchesTheUnfoldedWedge) {
  for (const double alpha_deg : {20.0, 13.0, 7.5, 2.0}) {
    const double alpha = alpha_deg * std::numbers::pi / 180.0;
    const BottomPlane plane{0.0, std::tan(alpha), 0.0};
    for (const auto& [rho_s, phi_s, rho_r, phi_r, dy] :
         {std::tuple{30.0, 0.3, 80.0, 0.8, 12.0}, std::tuple{5.0, 0.9, 140.0, 0.15, -3.0},
          std::tuple{60.0, 0.5, 61.0, 0.45, 0.0}}) {
      // In the (x, z) plane across the apex (z down): polar angle from the surface.
      const Vec3 s(rho_s * std::cos(phi_s * alpha), 0.0, rho_s * std::sin(phi_s * alpha));
      const Vec3 r(rho_r * std::cos(phi_r * alpha), dy, rho_r * std::sin(phi_r * alpha));
      std::vector<double> expected;
      for (int m = -400; m <= 400; ++m) {
        for (const double psi : {2 * m * alpha + phi_s * alpha, 2 * m * alpha - phi_s * alpha}) {
          if (std::abs(psi - phi_r * alpha) >= std::numbers::pi) continue;
          expected.push_back(std::sqrt(rho_s * rho_s + rho_r * rho_r -
                                       2 * rho_s * rho_r * std::cos(psi - phi_r * alpha) +
                                       dy * dy));
        }
      }
      std::sort(expected.begin(), expected.end());
      std::vector<WedgeImage> images;
      wedge_images_into(plane, s, r, 400, images);
      std::vector<double> found;
      for (const WedgeImage& w : images)
        if (w.valid) found.push_back(w.path_m);
      std::sort(found.begin(), found.end());
      ASSERT_EQ(found.size(), expected.size()) << alpha_deg << " deg, rho_s " << rho_s;
      for (size_t i = 0; i < found.size(); ++i)
        EXPECT_NEAR(found[i], expected[i], 1e-9 * expected[i]) << alpha_deg << " deg, " << i;
    }
  }
}

TEST(WedgeImages, RefusesPointsBelowTheTiltedBottom) {
  const Waveguide w = sloping_water({20.0, 0.1, 0.0});
  // 25 m is in the water at x = 60 (bottom 26 m), below it at x = 0.
  EXPECT_NO_THROW(image_arrivals(w, Vec3(60.0, 0.0, 25.0), Vec3(10.0, 0.0, 5.0), 4));
  EXPECT_THROW(image_arrivals(w, Vec3(0.0, 0.0, 25.0), Vec3(10.0, 0.0, 5.0), 4), InputError);
}

}  // namespace
}  // namespace lblcheck
