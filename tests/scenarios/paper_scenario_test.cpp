// The built-in paper scenario holds the seed paper's set-up, and the copy
// compiled into the binary is the one in scenarios/paper.yaml.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "scenarios/scenario.h"
#include "tests/scenarios/scenario_compare.h"

namespace lblcheck {
namespace {

TEST(PaperScenario, HasThePapersWaterColumnAndSignal) {
  const Scenario s = load_scenario("paper");
  EXPECT_EQ(s.name, "paper");
  EXPECT_EQ(s.source, "builtin:paper");
  EXPECT_EQ(s.water.depth_m, 20.0);
  ASSERT_TRUE(s.water.sound_speed.is_constant());
  EXPECT_EQ(s.water.sound_speed.at(10.0), 1535.0);
  EXPECT_EQ(s.water.surface_reflection, -1.0);
  EXPECT_EQ(s.water.bottom_reflection, 1.0);
  EXPECT_EQ(s.turnaround_s, 0.0);
  EXPECT_EQ(s.signal.frequency_hz, 12000.0);
  EXPECT_EQ(s.signal.duration_s, 0.01);
  EXPECT_EQ(s.signal.ramp_cycles, 3);
  EXPECT_EQ(s.signal.source_level * s.signal.receiver_sensitivity, 1.0);
  EXPECT_EQ(s.max_bounces, 10);
  EXPECT_EQ(s.grt.c_weight, 0.2841);
  EXPECT_EQ(s.grt.a_per_rad2, 2930.0);
  EXPECT_EQ(s.trigger_levels, (std::vector<double>{0.005, 0.01, 0.013}));
  EXPECT_TRUE(s.pings.empty());
  EXPECT_TRUE(s.estimator.spec.empty());
}

TEST(PaperScenario, BeaconsAtTheCornersCounterClockwiseFromLowerLeft) {
  const Scenario s = load_scenario("paper");
  ASSERT_EQ(s.beacons.size(), 4u);
  const std::vector<std::pair<std::string, Vec3>> expected = {{"B1", Vec3(0, 0, 10)},
                                                              {"B2", Vec3(100, 0, 10)},
                                                              {"B3", Vec3(100, 100, 10)},
                                                              {"B4", Vec3(0, 100, 10)}};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(s.beacons[i].id, expected[i].first);
    EXPECT_EQ(s.beacons[i].pos_end_m, expected[i].second) << s.beacons[i].id;
  }
}

TEST(PaperScenario, EightyMidWaterReceiversOnACellCentredGrid) {
  const Scenario s = load_scenario("paper");
  ASSERT_EQ(s.grid.size(), 80);
  EXPECT_TRUE(s.grid.cell_centred);
  EXPECT_EQ(s.grid.point(0), Vec3(5, 6.25, 10));     // lower-left
  EXPECT_EQ(s.grid.point(7), Vec3(5, 93.75, 10));    // top of the first column
  EXPECT_EQ(s.grid.point(8), Vec3(15, 6.25, 10));    // column-wise numbering
  EXPECT_EQ(s.grid.point(79), Vec3(95, 93.75, 10));  // upper-right
  for (int i = 0; i < s.grid.size(); ++i) {
    for (const Beacon& b : s.beacons) {
      EXPECT_GT((s.grid.point(i) - b.pos_end_m).norm(), 1.0) << "receiver " << i << " on " << b.id;
    }
  }
}

TEST(PaperScenario, LawnmowerMission) {
  const Scenario s = load_scenario("paper");
  ASSERT_TRUE(s.mission.has_value());
  EXPECT_EQ(s.mission->x0_m, 10.0);
  EXPECT_EQ(s.mission->x1_m, 90.0);
  EXPECT_EQ(s.mission->lane_spacing_m, 10.0);
  EXPECT_EQ(s.mission->speed_mps, 1.5);
  EXPECT_EQ(s.mission->depth_m, 10.0);
  EXPECT_EQ(s.mission->ping_interval_s, 2.0);
}

TEST(PaperScenario, BuiltinNamesAndTheFileOnDiskAgree) {
  std::ifstream in(std::string(LBLCHECK_SOURCE_DIR) + "/scenarios/paper.yaml");
  std::stringstream file_text;
  file_text << in.rdbuf();
  ASSERT_FALSE(file_text.str().empty());
  EXPECT_EQ(builtin_paper_yaml(), file_text.str()) << "the compiled-in copy is stale: re-run cmake";

  const Scenario builtin = load_scenario("paper");
  EXPECT_EQ(testing::scenario_differences(builtin, load_scenario("builtin:paper")), "");
  const Scenario from_file =
      load_scenario(std::string(LBLCHECK_SOURCE_DIR) + "/scenarios/paper.yaml");
  EXPECT_EQ(testing::scenario_differences(builtin, from_file), "");
  EXPECT_EQ(from_file.source, std::string(LBLCHECK_SOURCE_DIR) + "/scenarios/paper.yaml");
}

TEST(PaperScenario, TheBuiltinSlopingSiteIsItsExampleFile) {
  std::ifstream in(std::string(LBLCHECK_SOURCE_DIR) +
                   "/scenarios/examples/sloping_thermocline.yaml");
  std::stringstream file_text;
  file_text << in.rdbuf();
  ASSERT_FALSE(file_text.str().empty());
  EXPECT_EQ(builtin_sloping_thermocline_yaml(), file_text.str())
      << "the compiled-in copy is stale: re-run cmake";
  const Scenario site = load_scenario("builtin:sloping_thermocline");
  EXPECT_EQ(site.source, "builtin:sloping_thermocline");
  EXPECT_FALSE(site.water.sound_speed.is_constant());
  try {
    load_scenario("builtin:no_such_site");
    ADD_FAILURE() << "an unknown built-in loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'sloping_thermocline'"), std::string::npos) << e.what();
  }
}

TEST(PaperScenario, RelativePathLoadsFromTheSourceRoot) {
  // Tests run with cwd = source root, as a user in the repository would.
  EXPECT_EQ(load_scenario("scenarios/paper.yaml").name, "paper");
}

}  // namespace
}  // namespace lblcheck
