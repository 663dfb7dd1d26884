// Bad input to the image method is a clear InputError, never a crash or a NaN.
#include <gtest/gtest.h>

#include <limits>

#include "core/errors.h"
#include "acoustics/image_method.h"
#include "tests/acoustics/image_test_util.h"

namespace lblcheck {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_input_error(const Waveguide& water, const Vec3& s, const Vec3& r, int n,
                        const std::string& field) {
  try {
    image_arrivals(water, s, r, n);
    ADD_FAILURE() << "no InputError for field " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(ImageMethodInput, CoincidentSourceAndReceiver) {
  expect_input_error(test::paper_water(), Vec3(5, 5, 10), Vec3(5, 5, 10), 10, "source_end_m");
}

TEST(ImageMethodInput, PointsOutsideTheWater) {
  const Waveguide w = test::paper_water();
  expect_input_error(w, Vec3(0, 0, -0.1), Vec3(10, 0, 10), 10, "source_end_m");
  expect_input_error(w, Vec3(0, 0, 10), Vec3(10, 0, 20.01), 10, "receiver_end_m");
  // The boundaries themselves are in the water.
  EXPECT_EQ(image_arrivals(w, Vec3(0, 0, 0), Vec3(10, 0, 20), 3).size(), 7u);
}

TEST(ImageMethodInput, NonFiniteCoordinates) {
  const Waveguide w = test::paper_water();
  for (double bad : {kNaN, kInf, -kInf}) {
    expect_input_error(w, Vec3(bad, 0, 10), Vec3(10, 0, 10), 10, "source_end_m");
    expect_input_error(w, Vec3(0, 0, 10), Vec3(10, bad, 10), 10, "receiver_end_m");
    expect_input_error(w, Vec3(0, 0, 10), Vec3(10, 0, bad), 10, "receiver_end_m");
  }
}

TEST(ImageMethodInput, BadWaveguide) {
  Waveguide w = test::paper_water();
  w.sound_speed.depth_m = {0.0, 20.0};
  w.sound_speed.speed_mps = {1535.0, 1520.0};
  try {
    image_arrivals(w, Vec3(0, 0, 10), Vec3(10, 0, 10), 10);
    ADD_FAILURE() << "a varying profile was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("isovelocity"), std::string::npos) << e.what();
  }
  w.sound_speed.speed_mps = {1535.0, 1535.0};  // uniform, written as a profile
  EXPECT_NO_THROW(image_arrivals(w, Vec3(0, 0, 10), Vec3(10, 0, 10), 10));

  for (double bad_c : {0.0, -1.0, kNaN}) {
    Waveguide c = test::paper_water();
    c.sound_speed.speed_mps = {bad_c};
    expect_input_error(c, Vec3(0, 0, 10), Vec3(10, 0, 10), 1, "sound_speed_mps");
  }
  for (double bad_d : {0.0, -20.0, kNaN, kInf}) {
    Waveguide d = test::paper_water();
    d.depth_m = bad_d;
    expect_input_error(d, Vec3(0, 0, 0), Vec3(10, 0, 0), 1, "depth_m");
  }
  Waveguide r = test::paper_water();
  r.bottom_reflection = 1.5;
  expect_input_error(r, Vec3(0, 0, 10), Vec3(10, 0, 10), 1, "bottom_reflection");
  r = test::paper_water();
  r.surface_reflection = kNaN;
  expect_input_error(r, Vec3(0, 0, 10), Vec3(10, 0, 10), 1, "surface_reflection");
}

TEST(ImageMethodInput, BounceLimit) {
  const Waveguide w = test::paper_water();
  expect_input_error(w, Vec3(0, 0, 10), Vec3(10, 0, 10), -1, "max_bounces");
  expect_input_error(w, Vec3(0, 0, 10), Vec3(10, 0, 10), 100001, "max_bounces");
  EXPECT_EQ(image_arrivals(w, Vec3(0, 0, 10), Vec3(10, 0, 10), 0).size(), 1u);
}

// A vertical pair (zero horizontal range) is a legal geometry: no 0/0.
TEST(ImageMethodInput, VerticalPairIsFine) {
  const Arrivals a = image_arrivals(test::paper_water(), Vec3(3, 4, 2), Vec3(3, 4, 12), 4);
  ASSERT_EQ(a.size(), 9u);
  EXPECT_DOUBLE_EQ(a.front().path_m, 10.0);
  for (const Arrival& x : a) {
    EXPECT_TRUE(std::isfinite(x.amplitude));
  }
}

}  // namespace
}  // namespace lblcheck
