// The Bellhop environment written for one beacon: the Acoustics Toolbox's
// .env layout line by line, receivers by horizontal range, and the
// boundaries Bellhop cannot take refused with the field named.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "scenarios/bellhop_env.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line.substr(0, line.find(" !")));
  return lines;
}

TEST(BellhopEnv, ThePaperSiteForBeaconB2) {
  const Scenario s = load_scenario("paper");
  const BellhopEnvironment env = bellhop_environment(s, "B2");
  const auto lines = lines_of(env.env_text);
  ASSERT_GE(lines.size(), 18u);
  EXPECT_EQ(lines[1], "12000");  // the 12 kHz tone burst
  EXPECT_EQ(lines[2], "1");
  EXPECT_EQ(lines[3], "'CVW'") << "C-linear SSP, vacuum (pressure-release) surface";
  EXPECT_EQ(lines[4], "0 0.0 20");
  EXPECT_EQ(lines[5], "  0 1535 /");
  EXPECT_EQ(lines[6], "  20 1535 /") << "the profile ends at the bottom";
  EXPECT_EQ(lines[7], "'R' 0.0") << "rigid bottom (reflection +1)";
  EXPECT_EQ(lines[9], "  10 /") << "the source at B2's depth";
  EXPECT_EQ(lines[11], "  10 /") << "the receivers at the grid's depth";
  EXPECT_EQ(lines[12], std::to_string(env.ranges_km.size()));
  EXPECT_EQ(lines[14], "'A'") << "an arrivals run";
  ASSERT_EQ(env.receivers.size(), static_cast<size_t>(s.grid.size()));
  for (const BellhopReceiver& r : env.receivers) {
    const Vec3 p = s.grid.point(r.index);
    EXPECT_NEAR(r.range_km * 1000.0, std::hypot(p.x() - 100.0, p.y()), 1e-9);
    EXPECT_TRUE(std::binary_search(env.ranges_km.begin(), env.ranges_km.end(), r.range_km));
  }
  EXPECT_TRUE(std::is_sorted(env.ranges_km.begin(), env.ranges_km.end()));
}

TEST(BellhopEnv, AProfileIsCutAtTheBottom) {
  Scenario s = load_scenario("paper");
  s.water.sound_speed.depth_m = {0.0, 12.0, 40.0};
  s.water.sound_speed.speed_mps = {1530.0, 1500.0, 1490.0};
  const auto lines = lines_of(bellhop_environment(s, "B1").env_text);
  EXPECT_EQ(lines[5], "  0 1530 /");
  EXPECT_EQ(lines[6], "  12 1500 /");
  EXPECT_EQ(lines[7], "  20 1497.14286 /") << "interpolated at the 20 m bottom";
  EXPECT_EQ(lines[8], "'R' 0.0");
}

TEST(BellhopEnv, WhatBellhopCannotTakeIsRefusedNamingTheField) {
  Scenario s = load_scenario("paper");
  try {
    bellhop_environment(s, "B9");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("B1, B2, B3, B4"), std::string::npos) << e.what();
  }
  s.water.bottom_reflection = 0.5;
  try {
    bellhop_environment(s, "B1");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "bottom_reflection");
  }
}

}  // namespace
}  // namespace lblcheck
