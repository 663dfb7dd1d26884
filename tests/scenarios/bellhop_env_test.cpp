// The Bellhop environment written for one beacon: the Acoustics Toolbox's
// .env layout line by line, receivers by horizontal range, and the
// boundaries Bellhop cannot take refused with the field named; a sloping
// site as BELLHOP3D's .env and .bty, its polar receivers near the grid's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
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

// The tokens of a comment-stripped line.
std::vector<double> numbers_of(const std::string& line) {
  std::vector<double> v;
  std::istringstream in(line);
  for (std::string token; in >> token;)
    if (token != "/") v.push_back(std::stod(token));
  return v;
}

Scenario sloping_site() {
  return load_scenario(std::string(LBLCHECK_SOURCE_DIR) +
                       "/scenarios/examples/sloping_thermocline.yaml");
}

// Where BELLHOP3D puts receiver (range, bearing) of a source at (sx, sy):
// theta counter-clockwise from +x (its influence routines' cos, sin).
struct PolarPoint {
  double x_m, y_m;
};
PolarPoint polar_point(const BellhopEnvironment& env, const Beacon& b, const BellhopReceiver& r) {
  const double range_m = 1000.0 * env.ranges_km.at(r.polar_range_index);
  const double theta = env.bearings_deg.at(r.polar_bearing_index) * std::numbers::pi / 180.0;
  return {b.pos_end_m.x() + range_m * std::cos(theta), b.pos_end_m.y() + range_m * std::sin(theta)};
}

// Every grid receiver has a polar receiver within the grid's spacing / sqrt 2
// (half a step in range, half a step of arc), and offset_m says how far.
void expect_polar_receivers_cover_the_grid(const Scenario& s, const Beacon& b,
                                           const BellhopEnvironment& env, double spacing_m) {
  ASSERT_EQ(env.receivers.size(), static_cast<size_t>(s.grid.size()));
  EXPECT_TRUE(std::is_sorted(env.ranges_km.begin(), env.ranges_km.end()));
  EXPECT_TRUE(std::adjacent_find(env.bearings_deg.begin(), env.bearings_deg.end(),
                                 [](double a, double c) { return c <= a; }) ==
              env.bearings_deg.end())
      << "Bellhop needs increasing bearings";
  for (std::size_t i = 1; i < env.ranges_km.size(); ++i)
    EXPECT_LE(1000.0 * (env.ranges_km[i] - env.ranges_km[i - 1]), spacing_m + 1e-9);
  double worst_m = 0.0;
  for (const BellhopReceiver& r : env.receivers) {
    const Vec3 p = s.grid.point(r.index);
    const PolarPoint q = polar_point(env, b, r);
    const double off_m = std::hypot(q.x_m - p.x(), q.y_m - p.y());
    EXPECT_NEAR(r.offset_m, off_m, 1e-9) << "receiver " << r.index;
    worst_m = std::max(worst_m, off_m);
  }
  EXPECT_LE(worst_m, spacing_m / std::sqrt(2.0) + 1e-9);
}

TEST(Bellhop3dEnv, ASlopingSiteIsABellhop3dRunWithItsPlaneAsTheBty) {
  const Scenario s = sloping_site();
  ASSERT_TRUE(s.water.has_sloping_bottom());
  const Beacon& b3 = s.beacons[2];  // (100, 100), over the deep corner
  const BellhopEnvironment env = bellhop_environment(s, "B3");
  ASSERT_TRUE(env.three_d);
  const auto lines = lines_of(env.env_text);
  ASSERT_GE(lines.size(), 29u);
  EXPECT_NE(lines[0].find("BELLHOP3D"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[3], "'CVW'");
  // The profile reaches the deepest corner of the bathymetry.
  const auto mesh = numbers_of(lines[4]);
  ASSERT_EQ(mesh.size(), 3u);
  EXPECT_EQ(lines[5], "  0 1530 /");
  EXPECT_EQ(lines[6], "  15 1530 /");
  EXPECT_EQ(lines[7], "  25 1490 /");
  EXPECT_EQ(lines[8], "  50 1490 /");
  std::size_t k = 9;
  while (k < lines.size() && lines[k].rfind("'", 0) != 0) ++k;  // the profile's end, held
  ASSERT_LT(k, lines.size());
  EXPECT_EQ(lines[k], "'R~' 0.0") << "rigid, bathymetry from the .bty";
  EXPECT_EQ(numbers_of(lines[k + 2]), std::vector<double>{0.1}) << "Sx (km)";
  EXPECT_EQ(numbers_of(lines[k + 4]), std::vector<double>{0.1}) << "Sy (km)";
  EXPECT_EQ(numbers_of(lines[k + 6]), std::vector<double>{10.0}) << "Sz (m)";
  EXPECT_EQ(numbers_of(lines[k + 8]), std::vector<double>{10.0}) << "Rz (m)";
  EXPECT_EQ(numbers_of(lines[k + 9]), std::vector<double>{double(env.ranges_km.size())});
  EXPECT_EQ(numbers_of(lines[k + 10]).size(), env.ranges_km.size());
  EXPECT_EQ(numbers_of(lines[k + 11]), std::vector<double>{double(env.bearings_deg.size())});
  EXPECT_EQ(numbers_of(lines[k + 12]).size(), env.bearings_deg.size());
  EXPECT_EQ(lines[k + 13], "'AG RR3'") << "arrivals, point source, full 3-D";
  const auto box = numbers_of(lines.back());
  ASSERT_EQ(box.size(), 4u) << "step, box x (km), box y (km), box depth (m)";

  // The .bty: the tilted plane at the corners of a rectangle that holds the
  // beam box, so every ray stays over the bathymetry.
  const auto bty = lines_of(env.bty_text);
  ASSERT_EQ(bty.size(), 7u);
  EXPECT_EQ(bty[0], "'R'");
  const auto xs = numbers_of(bty[2]), ys = numbers_of(bty[4]);
  ASSERT_EQ(xs.size(), 2u);
  ASSERT_EQ(ys.size(), 2u);
  EXPECT_LE(1000.0 * xs[0], 100.0 - 1000.0 * box[1]);
  EXPECT_GE(1000.0 * xs[1], 100.0 + 1000.0 * box[1]);
  EXPECT_LE(1000.0 * ys[0], 100.0 - 1000.0 * box[2]);
  EXPECT_GE(1000.0 * ys[1], 100.0 + 1000.0 * box[2]);
  const BottomPlane& plane = s.water.bathymetry->plane;
  double deepest_m = 0.0;
  for (int iy = 0; iy < 2; ++iy) {
    const auto row = numbers_of(bty[5 + iy]);
    ASSERT_EQ(row.size(), 2u);
    for (int ix = 0; ix < 2; ++ix) {
      const double want_m = plane.depth_at(1000.0 * xs[ix], 1000.0 * ys[iy]);
      EXPECT_NEAR(row[ix], want_m, 1e-5 * want_m) << "corner " << ix << "," << iy;
      deepest_m = std::max(deepest_m, want_m);
    }
  }
  EXPECT_NEAR(mesh[2], deepest_m, 1e-5 * deepest_m);
  EXPECT_NEAR(box[3], deepest_m + 1.0, 1e-5 * deepest_m);
  for (const BellhopReceiver& r : env.receivers) {
    EXPECT_LT(std::abs(r.x_m - 100.0), 1000.0 * box[1]);
    EXPECT_LT(std::abs(r.y_m - 100.0), 1000.0 * box[2]);
  }
  // 10 x 8 cells over 100 m: 10 m by 12.5 m, so polar steps of 10 m.
  expect_polar_receivers_cover_the_grid(s, b3, env, 10.0);
  // From the corner every receiver lies in the quadrant toward the site.
  EXPECT_GE(env.bearings_deg.front(), 180.0);
  EXPECT_LE(env.bearings_deg.back(), 270.0);
}

TEST(Bellhop3dEnv, ABeaconInsideTheGridSeesReceiversAllRound) {
  Scenario s = sloping_site();
  s.beacons[0].pos_end_m = Vec3(52.0, 47.0, 10.0);
  const BellhopEnvironment env = bellhop_environment(s, "B1");
  ASSERT_GT(env.bearings_deg.size(), 2u);
  const double span_deg = env.bearings_deg.back() - env.bearings_deg.front();
  EXPECT_GT(span_deg, 300.0) << "receivers all round";
  EXPECT_LT(span_deg, 360.0) << "no bearing twice";
  expect_polar_receivers_cover_the_grid(s, s.beacons[0], env, 10.0);
  // The arc starts in the widest gap between receivers' bearings and may
  // end past 360: receivers either side of its start still map near them.
  int after_start = 0, before_start = 0;
  for (const BellhopReceiver& r : env.receivers) {
    if (r.polar_bearing_index == 0) ++after_start;
    if (r.polar_bearing_index + 1 == static_cast<int>(env.bearings_deg.size())) ++before_start;
  }
  EXPECT_GT(after_start, 0);
  EXPECT_GT(before_start, 0);
}

TEST(Bellhop3dEnv, ABottomThatReachesTheSurfaceInTheBeamBoxIsRefused) {
  Scenario s = sloping_site();
  s.water.bathymetry->plane = BottomPlane{25.0, 0.3, 0.0};  // 25 m at x = 0, -7 m at x = -107
  try {
    bellhop_environment(s, "B1");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "water.bathymetry");
    EXPECT_NE(std::string(e.what()).find("beam box"), std::string::npos) << e.what();
  }
}

TEST(Bellhop3dEnv, ALevelSurveyIsTheFlatRangeSymmetricRun) {
  Scenario s = load_scenario("paper");
  const BellhopEnvironment flat = bellhop_environment(s, "B2");
  s.water.bathymetry = fit_bathymetry({{0, 0, 20}, {100, 0, 20}, {0, 100, 20}});
  const BellhopEnvironment level = bellhop_environment(s, "B2");
  EXPECT_FALSE(level.three_d);
  EXPECT_TRUE(level.bty_text.empty());
  EXPECT_EQ(level.env_text, flat.env_text);
}

}  // namespace
}  // namespace lblcheck
