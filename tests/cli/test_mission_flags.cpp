// The mission options `mission` and `hil-serve` share: registered once,
// with each command's helm default, and resolved into sim::MissionOptions.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli/mission_flags.h"
#include "core/errors.h"

namespace lblcheck::cli {
namespace {

sim::MissionOptions parse(const std::string& helm_default, std::vector<std::string> args) {
  CLI::App app{"test"};
  MissionFlags flags;
  add_mission_options(app, flags, helm_default, "estimator");
  std::reverse(args.begin(), args.end());  // CLI11 takes the vector last first
  app.parse(args);
  return resolve_mission_options(flags);
}

TEST(MissionFlags, EveryOptionReachesTheMissionOptions) {
  const sim::MissionOptions m =
      parse("simulator", {"--times", "image", "--trigger", "0.013", "--loop", "closed",
                          "--realtime", "--seed", "9", "--no-depth", "--max-duration-s", "40",
                          "--step-s", "0.05"});
  EXPECT_EQ(m.times, "image");
  EXPECT_DOUBLE_EQ(m.trigger_level, 0.013);
  EXPECT_EQ(m.loop, sim::LoopMode::kClosed);
  EXPECT_EQ(m.helm, sim::Helm::kSimulator);
  EXPECT_TRUE(m.realtime);
  EXPECT_EQ(m.seed, 9u);
  EXPECT_FALSE(m.give_depth);
  EXPECT_DOUBLE_EQ(m.max_duration_s, 40.0);
  EXPECT_DOUBLE_EQ(m.step_s, 0.05);
}

TEST(MissionFlags, AVehicleHelmByDefaultSteersOnlyInClosedLoop) {
  EXPECT_EQ(parse("vehicle", {}).helm, sim::Helm::kSimulator);  // open loop: the plan
  EXPECT_EQ(parse("vehicle", {"--loop", "closed"}).helm, sim::Helm::kVehicle);
  EXPECT_EQ(parse("simulator", {"--loop", "closed"}).helm, sim::Helm::kSimulator);
}

TEST(MissionFlags, AVehicleHelmAskedForInOpenLoopIsBadInputNamingTheLoop) {
  try {
    parse("simulator", {"--helm", "vehicle"});
    FAIL() << "accepted --helm vehicle in open loop";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--loop closed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse("simulator", {"--helm", "nobody"}), InputError);
  EXPECT_THROW(parse("simulator", {"--step-s", "0"}), InputError);
}

TEST(MissionFlags, TheHelpNamesWhoGetsTheDepth) {
  CLI::App app{"test"};
  MissionFlags flags;
  add_mission_options(app, flags, "vehicle", "vehicle software");
  const std::string help = app.help();
  EXPECT_NE(help.find("do not give the vehicle software the depth"), std::string::npos) << help;
  EXPECT_NE(help.find("--max-duration-s"), std::string::npos) << help;
}

}  // namespace
}  // namespace lblcheck::cli
