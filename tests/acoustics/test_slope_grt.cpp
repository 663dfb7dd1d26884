// Rays over a sloping bottom (acoustics/slope_grt.h): in isovelocity water
// they are the wedge's image method; in a profile they are reciprocal and,
// as the slope vanishes, the flat-bottom GRT's eigen-rays.
#include <gtest/gtest.h>

#include <cmath>

#include "acoustics/grt_model.h"
#include "acoustics/image_method.h"
#include "acoustics/slope_grt.h"

namespace lblcheck {
namespace {

Waveguide sloping(const BottomPlane& plane, SoundSpeedProfile profile = {}) {
  Waveguide w;
  w.sound_speed = std::move(profile);
  w.bathymetry = Bathymetry{{}, plane};
  w.depth_m = plane.depth0_m;
  return w;
}

SoundSpeedProfile thermocline(double bottom_m) {
  SoundSpeedProfile p;
  p.depth_m = {0.0, 15.0, 25.0, bottom_m};
  p.speed_mps = {1530.0, 1530.0, 1490.0, 1490.0};
  return p;
}

TEST(SlopeGrt, IsovelocityIsTheWedgeImageMethod) {
  SoundSpeedProfile iso;
  iso.speed_mps = {1500.0};
  for (const BottomPlane& plane : {BottomPlane{20.0, 0.12, 0.02}, BottomPlane{25.0, -0.05, 0.08},
                                   BottomPlane{18.0, 0.0, 0.3}}) {
    const Waveguide w = sloping(plane, iso);
    const Vec3 s(0.0, 0.0, 10.0);
    const SlopeGrtModel model(w, s, 800.0, 6);
    for (const Vec3& r : {Vec3(60.0, 20.0, 10.0), Vec3(100.0, 100.0, 4.0), Vec3(5.0, 30.0, 15.0)}) {
      const Arrivals expected = image_arrivals(w, s, r, 6);
      const Arrivals got = model.arrivals(r);
      ASSERT_EQ(got.size(), expected.size()) << r.transpose();
      for (size_t i = 0; i < got.size(); ++i) {
        EXPECT_NEAR(got[i].time_s, expected[i].time_s, 1e-9) << i;
        EXPECT_NEAR(got[i].amplitude, expected[i].amplitude, 1e-6 * std::abs(expected[i].amplitude))
            << i;
        EXPECT_EQ(got[i].surface_bounces, expected[i].surface_bounces) << i;
        EXPECT_EQ(got[i].bottom_bounces, expected[i].bottom_bounces) << i;
      }
    }
  }
}

TEST(SlopeGrt, ReciprocalInAThermocline) {
  const Waveguide w = sloping({32.0, 0.1, -0.04}, thermocline(80.0));
  const Vec3 a(0.0, 0.0, 10.0), b(90.0, 40.0, 20.0);
  const auto ab = SlopeGrtModel(w, a, 800.0, 4).eigen_rays(b);
  const auto ba = SlopeGrtModel(w, b, 800.0, 4).eigen_rays(a);
  ASSERT_GT(ab.size(), 4u);
  ASSERT_EQ(ab.size(), ba.size());
  for (size_t i = 0; i < ab.size(); ++i) {
    EXPECT_NEAR(ab[i].time_s, ba[i].time_s, 1e-9) << i;
    EXPECT_EQ(ab[i].bottom_bounces, ba[i].bottom_bounces) << i;
    // A = 1 / sqrt(rho |dZ/dtheta0|) is reciprocal (Snell's law turns the
    // speed ratio and the launch angles into each other).
    EXPECT_NEAR(ab[i].spreading, ba[i].spreading, 1e-5 * ab[i].spreading) << i;
  }
}

// The example thermocline site (scenarios/examples/sloping_thermocline.yaml):
// from the far corner, every sequence of up to 10 reflections has its
// eigen-ray, including the steep ones whose isovelocity launch direction
// refraction turns onto another sequence.
TEST(SlopeGrt, EverySequenceIsFoundAcrossTheThermocline) {
  const Waveguide w = sloping({30.0, 0.15, 0.02}, thermocline(80.0));
  const Vec3 s(100.0, 100.0, 10.0);
  const SlopeGrtModel model(w, s, 800.0, 10);
  for (const Vec3& r : {Vec3(32.0, 0.0, 10.0), Vec3(35.0, 0.0, 10.0)}) {
    const auto rays = model.eigen_rays(r);
    EXPECT_EQ(rays.size(), 21u) << r.transpose();
    for (size_t i = 1; i < rays.size(); ++i) EXPECT_GE(rays[i].time_s, rays[i - 1].time_s);
  }
}

// Straight above the source the direct and surface rays are vertical: no
// azimuth to solve for, and the flat tracer's rays (the tilted bottom is
// never met on them).
TEST(SlopeGrt, AReceiverStraightAboveTheSourceHasItsVerticalRays) {
  SoundSpeedProfile iso;
  iso.speed_mps = {1500.0};
  const Vec3 s(10.0, 20.0, 20.0), r(10.0, 20.0, 5.0);
  const Waveguide w = sloping({25.0, 0.1, 0.0}, iso);
  const Arrivals got = SlopeGrtModel(w, s, 500.0, 4).arrivals(r);
  const Arrivals expected = image_arrivals(w, s, r, 4);
  ASSERT_EQ(got.size(), expected.size());
  EXPECT_NEAR(got[0].time_s, 15.0 / 1500.0, 1e-12);
  EXPECT_NEAR(got[0].amplitude, 1.0 / 15.0, 1e-9);
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].time_s, expected[i].time_s, 1e-9) << i;
    EXPECT_NEAR(got[i].amplitude, expected[i].amplitude, 1e-6 * std::abs(expected[i].amplitude));
  }
  // In the thermocline: the direct ray is the flat GRT's vertical one.
  const Waveguide t = sloping({32.0, 0.1, 0.0}, thermocline(80.0));
  const auto rays = SlopeGrtModel(t, Vec3(0.0, 0.0, 30.0), 500.0, 2).eigen_rays(Vec3(0, 0, 5));
  ASSERT_FALSE(rays.empty());
  EXPECT_EQ(rays[0].surface_bounces + rays[0].bottom_bounces, 0);
  // Time through the layers: 5 m at 1490, 10 m through 1490 -> 1530 (the
  // integral of dz / c: dz ln(c1 / c0) / (c1 - c0)), 10 m at 1530.
  const double expected_s = 5.0 / 1490.0 + 10.0 * std::log(1530.0 / 1490.0) / 40.0 + 10.0 / 1530.0;
  EXPECT_NEAR(rays[0].time_s, expected_s, 1e-9);
}

TEST(SlopeGrt, AVanishingSlopeIsTheFlatGrt) {
  const double slope = 1e-6;
  const Waveguide w = sloping({30.0, slope, 0.0}, thermocline(30.0));
  Waveguide flat = w;
  flat.bathymetry.reset();
  const Vec3 s(0.0, 0.0, 10.0);
  const SlopeGrtModel model(w, s, 800.0, 3);
  const GrtModel reference(flat, s, 800.0, GrtOptions{});
  for (const Vec3& r : {Vec3(40.0, 0.0, 18.0), Vec3(0.0, 120.0, 5.0), Vec3(70.0, -70.0, 12.0)}) {
    const auto got = model.eigen_rays(r);
    const auto want = reference.eigen_rays(r);
    ASSERT_FALSE(got.empty());
    for (const SlopeEigenRay& e : got) {
      // The flat eigen-ray with the same reflections and the nearest time.
      const EigenRay* best = nullptr;
      for (const EigenRay& f : want)
        if (f.surface_bounces == e.surface_bounces && f.bottom_bounces == e.bottom_bounces &&
            (best == nullptr || std::abs(f.time_s - e.time_s) < std::abs(best->time_s - e.time_s)))
          best = &f;
      ASSERT_NE(best, nullptr) << e.surface_bounces << "/" << e.bottom_bounces;
      // A slope of 1e-6 moves the bottom by < 1e-4 m over the paths here.
      EXPECT_NEAR(e.time_s, best->time_s, 2e-7) << r.transpose();
      EXPECT_NEAR(e.spreading, best->spreading, 1e-4 * best->spreading) << r.transpose();
    }
  }
}

}  // namespace
}  // namespace lblcheck
