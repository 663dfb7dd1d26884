// A scenario with `water.bathymetry`: the plane fitted through the points,
// depth_m its deepest point, a round trip through YAML, and a level survey
// that is exactly the flat bottom of `depth_m`.
#include <gtest/gtest.h>

#include <string>

#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

std::string site(const std::string& water) {
  return "name: slope\n" + water +
         "\nbeacons:\n  - {id: B1, x_m: 0, y_m: 0, z_m: 10}\n  - {id: B2, x_m: 100, y_m: 0, z_m: "
         "10}\n";
}

const std::string kSloping =
    "water:\n  sound_speed_mps: 1500\n  bathymetry:\n    - {x_m: 0, y_m: 0, depth_m: 20}\n"
    "    - {x_m: 100, y_m: 0, depth_m: 25}\n    - {x_m: 0, y_m: 100, depth_m: 22}\n"
    "    - {x_m: 100, y_m: 100, depth_m: 27}";

TEST(BathymetryScenario, FitsThePlaneAndKeepsTheDeepestPointAsDepth) {
  const Scenario s = parse_scenario(site(kSloping), "slope.yaml");
  ASSERT_TRUE(s.water.bathymetry.has_value());
  EXPECT_TRUE(s.water.has_sloping_bottom());
  EXPECT_EQ(s.water.bathymetry->points.size(), 4u);
  const BottomPlane& plane = s.water.bathymetry->plane;
  EXPECT_NEAR(plane.depth0_m, 20.0, 1e-12);
  EXPECT_NEAR(plane.slope_x, 0.05, 1e-14);
  EXPECT_NEAR(plane.slope_y, 0.02, 1e-14);
  EXPECT_EQ(s.water.depth_m, 27.0);
}

TEST(BathymetryScenario, RoundTripsThroughYaml) {
  const Scenario s = parse_scenario(site(kSloping), "slope.yaml");
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("bathymetry"), std::string::npos);
  const Scenario back = parse_scenario(yaml, "back.yaml");
  ASSERT_TRUE(back.water.bathymetry.has_value());
  ASSERT_EQ(back.water.bathymetry->points.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(back.water.bathymetry->points[i].x_m, s.water.bathymetry->points[i].x_m);
    EXPECT_EQ(back.water.bathymetry->points[i].depth_m, s.water.bathymetry->points[i].depth_m);
  }
  EXPECT_EQ(back.water.bathymetry->plane.slope_x, s.water.bathymetry->plane.slope_x);
  EXPECT_EQ(back.water.depth_m, s.water.depth_m);
  EXPECT_EQ(scenario_to_yaml(back), yaml);
}

TEST(BathymetryScenario, ALevelSurveyIsTheFlatBottom) {
  const Scenario level = parse_scenario(
      site("water: {sound_speed_mps: 1500, bathymetry: [{x_m: 0, y_m: 0, depth_m: 20}, {x_m: "
           "100, y_m: 0, depth_m: 20}, {x_m: 0, y_m: 100, depth_m: 20}]}"),
      "level.yaml");
  const Scenario flat =
      parse_scenario(site("water: {depth_m: 20, sound_speed_mps: 1500}"), "flat.yaml");
  EXPECT_FALSE(level.water.has_sloping_bottom());
  EXPECT_EQ(level.water.depth_m, flat.water.depth_m);
  EXPECT_EQ(level.water.bottom_plane().depth0_m, 20.0);
  EXPECT_TRUE(level.water.bottom_plane().is_flat());
}

}  // namespace
}  // namespace lblcheck
