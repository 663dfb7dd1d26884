// Bad input never crashes: options, profiles and positions give clear
// InputErrors naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "replies/model_comparison.h"
#include "acoustics/internal/grt_general.h"
#include "acoustics/grt_model.h"
#include "acoustics/ray_fan.h"
#include "acoustics/ray_profile.h"
#include "core/errors.h"
#include "grt_test_util.h"
#include "replies/grt_scenario_options.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Runs `f`, expects an InputError whose message contains `needle`.
void expect_input_error(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError (expected one mentioning '" << needle << "')";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

void model_with(const GrtOptions& o) {
  GrtModel(Waveguide{}, Vec3(0, 0, 10), 100.0, o);
}

TEST(GrtInput, OptionsValidateThemselves) {
  const auto with = [](auto change) {
    GrtOptions o;
    change(o);
    return o;
  };
  expect_input_error([&] { model_with(with([](GrtOptions& o) { o.ray_spacing_deg = -1.0; })); },
                     "ray_spacing_deg");
  expect_input_error([&] { model_with(with([](GrtOptions& o) { o.ray_spacing_deg = kNaN; })); },
                     "ray_spacing_deg");
  expect_input_error([&] { model_with(with([](GrtOptions& o) { o.ray_spacing_deg = 1e-4; })); },
                     "ray_spacing_deg");
  expect_input_error([&] { model_with(with([](GrtOptions& o) { o.ray_spacing_deg = 45.0; })); },
                     "ray_spacing_deg");
  expect_input_error([&] { model_with(with([](GrtOptions& o) { o.c_weight = 0.0; })); }, "'c'");
  expect_input_error([&] { model_with(with([](GrtOptions& o) { o.a_per_rad2 = kNaN; })); }, "'a'");
  expect_input_error([&] { model_with(with([](GrtOptions& o) { o.max_bounces = -1; })); },
                     "max_bounces");
  expect_input_error(
      [&] { model_with(with([](GrtOptions& o) { o.min_amplitude_fraction = 2.0; })); },
      "min_amplitude_fraction");
  // Zero spacing means "derived": C and a that imply a usable spacing are fine.
  EXPECT_NO_THROW(model_with(GrtOptions{}));
}

TEST(GrtInput, FanSpacingMustBePositive) {
  for (double spacing : {0.0, -0.01, kNaN, 2.0, 1e-6})
    for (FanKind kind : {FanKind::kUniform, FanKind::kEqualSolidAngle})
      expect_input_error([&] { make_fan(kind, spacing); }, "spacing");
}

TEST(GrtInput, ScenarioParamsAreChecked) {
  GrtParams p;
  p.fan = "hexagonal";
  expect_input_error([&] { grt_options_from(p, 10, "scenario.yaml"); }, "fan");
  p.fan = "equal-solid-angle";
  EXPECT_EQ(grt_options_from(p, 10, "x").fan, FanKind::kEqualSolidAngle);
  p.ray_spacing_deg = -0.5;
  expect_input_error([&] { grt_options_from(p, 10, "x"); }, "ray_spacing_deg");
}

TEST(GrtInput, ProfilesMustBeOrderedAndCoverTheColumn) {
  const auto profile = [](std::vector<double> z, std::vector<double> c) {
    Waveguide w;
    w.sound_speed.depth_m = std::move(z);
    w.sound_speed.speed_mps = std::move(c);
    return w;
  };
  expect_input_error(
      [&] {
        make_layered_water(profile({0, 15, 10, 20}, {1500, 1501, 1502, 1503}));
      },
      "strictly increasing");
  expect_input_error(
      [&] {
        make_layered_water(profile({0, 10, 10, 20}, {1500, 1501, 1502, 1503}));
      },
      "strictly increasing");
  expect_input_error(
      [&] {
        make_layered_water(profile({0, 10, 15}, {1500, 1501, 1502}));
      },
      "cover");
  expect_input_error(
      [&] {
        make_layered_water(profile({2, 10, 20}, {1500, 1501, 1502}));
      },
      "cover");
  expect_input_error(
      [&] {
        make_layered_water(profile({0, kNaN, 20}, {1500, 1501, 1502}));
      },
      "finite");
  expect_input_error(
      [&] {
        make_layered_water(profile({0, 10, 20}, {1500, kNaN, 1502}));
      },
      "speed_mps[1]");
  expect_input_error([&] { make_layered_water(profile({0, 10, 20}, {1500, -3, 1502})); }, "> 0");
  expect_input_error(
      [&] {
        make_layered_water(profile({0, 20}, {1500, 1501, 1502}));
      },
      "one depth per speed");
  expect_input_error([&] { make_layered_water(profile({}, {})); }, "empty");
  Waveguide w;
  w.depth_m = kNaN;
  expect_input_error([&] { make_layered_water(w); }, "depth_m");
  w = Waveguide{};
  w.bottom_reflection = 1.5;
  expect_input_error([&] { make_layered_water(w); }, "bottom_reflection");
  // A profile reaching beyond the column is clipped to it.
  EXPECT_EQ(make_layered_water(profile({-5, 10, 30}, {1500, 1501, 1502})).layers.size(), 2u);
}

TEST(GrtInput, PositionsAreChecked) {
  expect_input_error([] { GrtModel(Waveguide{}, Vec3(0, 0, kNaN), 100.0, GrtOptions{}); },
                     "finite");
  expect_input_error([] { GrtModel(Waveguide{}, Vec3(0, 0, 25), 100.0, GrtOptions{}); },
                     "outside the water column");
  expect_input_error([] { GrtModel(Waveguide{}, Vec3(0, 0, 10), -1.0, GrtOptions{}); },
                     "max_range_m");
  const GrtModel m(Waveguide{}, Vec3(0, 0, 10), 100.0, GrtOptions{});
  expect_input_error([&] { m.arrivals(Vec3(kNaN, 0, 10)); }, "finite");
  expect_input_error([&] { m.arrivals(Vec3(10, 0, -1)); }, "outside the water column");
  expect_input_error([&] { m.arrivals(Vec3(0, 0, 10)); }, "coincide");
  expect_input_error([&] { m.arrivals(Vec3(150, 0, 10)); }, "beyond");
  expect_input_error([&] { m.trigger(Vec3(10, 0, 10), ToneBurst{}, -0.1); }, "level");
  expect_input_error(
      [] {
        grt_contributions_general(Waveguide{}, Vec3(0, 0, 10), {Vec3(0, 0, 10)}, GrtOptions{}, 1);
      },
      "coincide");
}

TEST(GrtInput, CompareModelsNeedsIsovelocityWater) {
  ModelComparisonSetup s;
  s.water = test::gradient_water(20.0, 1500.0, 0.5);
  s.beacons = test::paper_beacons();
  s.receivers_end_m = {Vec3(50, 50, 10)};
  expect_input_error([&] { compare_models(s); }, "constant sound speed");
  s.water = Waveguide{};
  s.receivers_end_m.clear();
  expect_input_error([&] { compare_models(s); }, "no receivers");
}

}  // namespace
}  // namespace lblcheck
