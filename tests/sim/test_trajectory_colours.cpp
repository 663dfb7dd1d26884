// The trajectory figure keeps one colour per element from mission to
// mission, the paper's (blue path, black fixes, red beacons) plus green for
// missing fixes: beacons are red whether or not any fix was missing (a
// figure without missing fixes once drew them in the "no fix" green).
#include <gtest/gtest.h>

#include <array>
#include <filesystem>

#include "reports/palette.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"
#include "sim/mission_report.h"
#include "sim/mission_runner.h"
#include "tests/reports/png_pixels.h"
#include "tests/support/scratch_dir.h"
#include "transport/estimator_client.h"

namespace lblcheck::sim {
namespace {

// Pixels of exactly `colour` (anti-aliasing blends the edges; the cores of
// the markers keep the colour).
int pixels_of(const reports::test::RgbImage& image, reports::Rgb colour) {
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.at(x, y) == std::array<int, 3>{colour.r, colour.g, colour.b}) ++count;
    }
  }
  return count;
}

reports::test::RgbImage figure_of(const std::string& estimator, const std::string& name) {
  const Scenario scenario = load_scenario("paper");
  auto client = open_estimator(estimator, {});
  client->configure(make_lbl_config(scenario));
  MissionOptions options;
  const MissionResult result = run_mission(scenario, options, *client);
  const std::filesystem::path png = test_support::fresh_scratch_dir(name).string() + ".png";
  write_trajectory_png(scenario, result, "colours", png);
  const auto image = reports::test::read_rgb_png(png);
  EXPECT_TRUE(image.has_value()) << png;
  return image.value_or(reports::test::RgbImage{});
}

TEST(TrajectoryColours, BeaconsAreRedWithAndWithoutMissingFixes) {
  const reports::Rgb red = reports::series_colour(reports::colour::kRed);
  const reports::Rgb green = reports::series_colour(reports::colour::kGreen);
  const reports::test::RgbImage all_fixed = figure_of("builtin:reference", "colours_all_fixed");
  const reports::test::RgbImage with_holes = figure_of("builtin:paper-like", "colours_holes");
  EXPECT_GT(pixels_of(all_fixed, red), 20) << "beacon circles";
  EXPECT_EQ(pixels_of(all_fixed, green), 0) << "nothing is missing: no green";
  EXPECT_GT(pixels_of(with_holes, red), 20);
  EXPECT_GT(pixels_of(with_holes, green), 0) << "the missing fixes' crosses";
}

TEST(TrajectoryColours, ThePlannedPathIsDrawnInGreyUnderTheTruePath) {
  const reports::Rgb grey = reports::series_colour(reports::colour::kGrey);
  // The lanes' ends (the waypoints at y = 10 and 90 m) are straight grey
  // segments the vehicle's turns leave visible: hundreds of pixels.
  EXPECT_GT(pixels_of(figure_of("builtin:reference", "colours_planned"), grey), 300);
}

}  // namespace
}  // namespace lblcheck::sim
