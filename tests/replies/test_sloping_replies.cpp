// Reply times over a sloping bottom: a level survey is byte for byte the
// flat bottom (image and grt), a tilted one changes the image model's
// replies, GRT refuses it rather than drop the slope, and the direct-path
// map says where the direct path is shadowed or out-triggered.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "replies/direct_map_report.h"
#include "replies/direct_path_map.h"
#include "replies/reply_table.h"
#include "replies/trigger_study.h"
#include "scenarios/scenario.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/text_file.h"

namespace lblcheck {
namespace {

const std::string kExamples = std::string(LBLCHECK_SOURCE_DIR) + "/scenarios/examples/";

Scenario with_water(const std::string& water) {
  return parse_scenario(
      "name: t\nwater: " + water +
          "\nbeacons:\n  - {id: B1, x_m: 0, y_m: 0, z_m: 10}\n  - {id: B2, x_m: 100, y_m: 0, "
          "z_m: 10}\n  - {id: B3, x_m: 50, y_m: 100, z_m: 10}\n",
      "t.yaml");
}

void expect_identical(const ReplyTable& a, const ReplyTable& b) {
  ASSERT_EQ(a.entries.size(), b.entries.size());
  for (std::size_t i = 0; i < a.entries.size(); ++i) {
    EXPECT_EQ(a.entries[i].replied, b.entries[i].replied) << i;
    EXPECT_EQ(a.entries[i].one_way_s, b.entries[i].one_way_s) << i;  // exactly
    EXPECT_EQ(a.entries[i].bounces, b.entries[i].bounces) << i;
  }
}

TEST(SlopingReplies, ALevelSurveyGivesExactlyTheFlatReplies) {
  const Scenario flat = with_water("{depth_m: 20, sound_speed_mps: 1535}");
  const Scenario level = with_water(
      "{sound_speed_mps: 1535, bathymetry: [{x_m: 0, y_m: 0, depth_m: 20}, {x_m: 100, y_m: 0, "
      "depth_m: 20}, {x_m: 0, y_m: 100, depth_m: 20}]}");
  for (const char* model : {"image", "grt"}) {
    SCOPED_TRACE(model);
    expect_identical(build_reply_table(flat, {model, 0.01, 10.0, 2}),
                     build_reply_table(level, {model, 0.01, 10.0, 2}));
  }
  // And with a profile, through GRT.
  const std::string profile =
      "sound_speed_profile: [{depth_m: 0, speed_mps: 1530}, {depth_m: 15, speed_mps: 1530}, "
      "{depth_m: 25, speed_mps: 1490}, {depth_m: 30, speed_mps: 1490}]";
  expect_identical(
      build_reply_table(with_water("{depth_m: 30, " + profile + "}"), {"grt", 0.005, 20.0, 2}),
      build_reply_table(with_water("{" + profile +
                                   ", bathymetry: [{x_m: 0, y_m: 0, depth_m: 30}, {x_m: 100, "
                                   "y_m: 0, depth_m: 30}, {x_m: 0, y_m: 100, depth_m: 30}]}"),
                        {"grt", 0.005, 20.0, 2}));
}

TEST(SlopingReplies, ATiltedBottomChangesTheImageReplies) {
  const Scenario sloping = load_scenario(kExamples + "sloping_site.yaml");
  ASSERT_TRUE(sloping.water.has_sloping_bottom());
  const ReplyTable a = build_reply_table(sloping, {"image", 0.013, 10.0, 2});
  std::size_t later = 0;
  for (const BeaconReply& e : a.entries) later += e.replied && e.bounces > 0;
  EXPECT_GT(later, 0u);  // some replies come from bounces
  // The same site over a flat bottom at the deepest sounding (what dropping
  // the slope would give) and at the shallowest: the replies differ.
  for (double depth_m : {28.0, 14.0}) {
    Scenario flat = sloping;
    flat.water.bathymetry.reset();
    flat.water.depth_m = depth_m;
    const ReplyTable b = build_reply_table(flat, {"image", 0.013, 10.0, 2});
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.entries.size(); ++i)
      differ += a.entries[i].one_way_s != b.entries[i].one_way_s;
    EXPECT_GT(differ, a.entries.size() / 4) << "flat at " << depth_m << " m";
  }
}

TEST(SlopingReplies, GrtOverASlopeInIsovelocityWaterIsTheImageModel) {
  const Scenario sloping = load_scenario(kExamples + "sloping_site.yaml");
  // (Not 0.01 V: beacons 100 m from a node have their direct peak exactly at
  // that level, where either model triggers or not on rounding.)
  for (double level : {0.005, 0.013}) {
    const ReplyTable grt = build_reply_table(sloping, {"grt", level, 20.0, 2});
    const ReplyTable image = build_reply_table(sloping, {"image", level, 20.0, 2});
    ASSERT_EQ(grt.entries.size(), image.entries.size());
    for (std::size_t i = 0; i < grt.entries.size(); ++i) {
      EXPECT_EQ(grt.entries[i].replied, image.entries[i].replied) << level << " " << i;
      EXPECT_EQ(grt.entries[i].bounces, image.entries[i].bounces) << level << " " << i;
      EXPECT_NEAR(grt.entries[i].one_way_s, image.entries[i].one_way_s, 1e-8) << level << " " << i;
    }
  }
}

TEST(SlopingReplies, AThermoclineOverASlopeIsTimedByGrtOnly) {
  const Scenario sloping = load_scenario(kExamples + "sloping_thermocline.yaml");
  const ReplyTable t = build_reply_table(sloping, {"grt", 0.005, 20.0, 2});
  std::size_t replied = 0;
  for (const BeaconReply& e : t.entries) replied += e.replied;
  EXPECT_GT(replied, t.entries.size() / 2);
  // image needs isovelocity water: the thermocline is refused there.
  EXPECT_THROW(build_reply_table(sloping, {"image", 0.005, 20.0, 1}), InputError);
}

TEST(DirectPathMap, StatusFromTheEigenRayAndTheReply) {
  BeaconReply none, direct, bounced;
  direct.replied = bounced.replied = true;
  bounced.bounces = 2;
  EXPECT_EQ(direct_status(true, direct), DirectStatus::kDirect);
  EXPECT_EQ(direct_status(true, bounced), DirectStatus::kOutTriggered);
  EXPECT_EQ(direct_status(true, none), DirectStatus::kMissed);
  EXPECT_EQ(direct_status(false, bounced), DirectStatus::kShadowed);
  EXPECT_EQ(direct_status(false, direct), DirectStatus::kShadowed);
  EXPECT_STREQ(direct_status_name(DirectStatus::kOutTriggered), "out_triggered");
}

TEST(DirectPathMap, TheSlopingSitesOutTriggeredNodesAreItsLaterReplies) {
  const Scenario sloping = load_scenario(kExamples + "sloping_site.yaml");
  TriggerStudyOptions options{"image", 10.0, 2};
  options.direct_map = true;
  const TriggerStudyResult r = run_trigger_study(sloping, options);
  ASSERT_EQ(r.direct_eigen_ray.size(), 4u);
  std::size_t out_triggered_total = 0;
  for (const TriggerStudyCell& c : r.cells) {
    std::size_t out_triggered = 0, shadowed = 0;
    for (std::size_t i = 0; i < c.nodes; ++i) {
      const DirectStatus s = direct_status(r.direct_eigen_ray[c.beacon][i], c.replies[i]);
      out_triggered += s == DirectStatus::kOutTriggered;
      shadowed += s == DirectStatus::kShadowed;
    }
    EXPECT_EQ(shadowed, 0u);  // straight rays in a convex wedge: never shadowed
    EXPECT_EQ(static_cast<double>(out_triggered) / c.nodes, c.later_fraction);
    out_triggered_total += out_triggered;
    // The shares the demo tabulates are these counts, and add up to 1.
    const DirectStatusShares shares = direct_status_shares(r, c);
    EXPECT_EQ(shares.out_triggered, c.later_fraction);
    EXPECT_EQ(shares.missed, c.none_fraction);
    EXPECT_EQ(shares.direct, c.direct_fraction);
    EXPECT_EQ(shares.shadowed, 0.0);
    EXPECT_NEAR(shares.direct + shares.missed + shares.out_triggered + shares.shadowed, 1.0, 1e-12);
  }
  EXPECT_GT(out_triggered_total, 0u);
}

TEST(DirectPathMap, SharesAndTheCsvNeedTheMapAndTheCsvHasARowPerLevelNodeAndBeacon) {
  const Scenario sloping = load_scenario(kExamples + "sloping_site.yaml");
  TriggerStudyOptions options{"image", 20.0, 1};
  const TriggerStudyResult without = run_trigger_study(sloping, options);
  EXPECT_THROW(direct_status_shares(without, without.cells.front()), InputError);
  const std::filesystem::path dir = test_support::fresh_scratch_dir("direct_map_csv");
  std::filesystem::create_directories(dir);
  EXPECT_THROW(write_direct_map_csv(sloping, options, without, dir / "no.csv"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "no.csv"));

  options.direct_map = true;
  const TriggerStudyResult r = run_trigger_study(sloping, options);
  write_direct_map_csv(sloping, options, r, dir / "direct_map.csv");
  std::istringstream csv(test_support::read_text(dir / "direct_map.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "level,x_m,y_m,beacon,direct_status,trigger_path,range_error_m");
  std::size_t rows = 0, out_triggered = 0;
  while (std::getline(csv, line)) {
    ++rows;
    if (line.find(",out_triggered,bounce:") != std::string::npos) ++out_triggered;
  }
  EXPECT_EQ(rows, r.cells.size() * static_cast<std::size_t>(r.grid.nx * r.grid.ny));
  std::size_t expected_out = 0;
  for (const TriggerStudyCell& c : r.cells) {
    expected_out += static_cast<std::size_t>(std::lround(c.later_fraction * c.nodes));
  }
  EXPECT_EQ(out_triggered, expected_out);
  EXPECT_TRUE(std::filesystem::exists(dir / "direct_map.csv.json"));
}

// The linear gradient of docs/grt.md (20 m, 1540 -> 1520 m/s): at 10 m depth the
// refracted direct path ends at 350.4 m (docs/grt.md), beyond which the
// direct path is shadowed.
TEST(DirectPathMap, GrtFindsTheGradientsShadowZone) {
  Scenario s = with_water(
      "{depth_m: 20, sound_speed_profile: [{depth_m: 0, speed_mps: 1540}, {depth_m: 20, "
      "speed_mps: 1520}]}");
  TableGrid grid;
  grid.x0_m = 300.0, grid.x1_m = 400.0, grid.nx = 6;  // 300, 320, ..., 400
  grid.y0_m = grid.y1_m = 0.0, grid.ny = 1;
  grid.depth_m = 10.0;
  s.beacons.resize(1);
  const auto exists = direct_eigen_rays(s, "grt", grid);
  ASSERT_EQ(exists.size(), 1u);
  const std::vector<bool> expected{true, true, true, false, false, false};
  EXPECT_EQ(exists[0], expected);
  EXPECT_THROW(direct_eigen_rays(s, "exact", grid), InputError);
}

}  // namespace
}  // namespace lblcheck
