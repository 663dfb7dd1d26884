// "Did you mean": the nearest subcommand names for a typo, and none for a
// word that is nothing like any of them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/parse_guards.h"

namespace lblcheck::cli {
namespace {

const std::vector<std::string> kNames{
    "arrivals", "conform", "diff",  "fix",   "fuzz",          "merge",        "mission",
    "replay",   "signal",  "sweep", "table", "trigger-bound", "trigger-study"};

TEST(ClosestNames, TyposFindTheSubcommand) {
  EXPECT_EQ(closest_names("swep", kNames), std::vector<std::string>{"sweep"});
  EXPECT_EQ(closest_names("sweeep", kNames), std::vector<std::string>{"sweep"});
  EXPECT_EQ(closest_names("misison", kNames), std::vector<std::string>{"mission"});  // a swap
  EXPECT_EQ(closest_names("conforn", kNames), std::vector<std::string>{"conform"});
}

TEST(ClosestNames, APrefixNamesEveryCommandItBegins) {
  EXPECT_EQ(closest_names("trig", kNames),
            (std::vector<std::string>{"trigger-bound", "trigger-study"}));
}

TEST(ClosestNames, NothingNearIsNoGuess) {
  EXPECT_TRUE(closest_names("frobnicate", kNames).empty());
  EXPECT_TRUE(closest_names("xy", kNames).empty());
}

}  // namespace
}  // namespace lblcheck::cli
