// Reading ping logs: the columns found, and every malformed input an
// InputError naming the file, line, column and field.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "logs/ping_log.h"
#include "scenarios/scenario.h"
#include "tests/support/paper_scenario.h"

namespace lblcheck::logs {
namespace {

using test_support::paper;

std::string error_of(const std::string& text, const Scenario& s = paper()) {
  try {
    parse_ping_log(text, "log.csv", s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PingLog, ReadsColumnsByBeaconIdInAnyOrder) {
  const PingLog log = parse_ping_log(
      "# a comment\n"
      "t_s,depth_m,B4,twtt_B2_s,B1,B3,heading_deg,speed_mps,x_m,y_m,battery_v\n"
      "0,10,0.4,0.2,0.1,0.3,90,1.5,50,50,24.1\n"
      "2,,nan,,0.11,0.31,,,,,\n",
      "log.csv", paper());
  ASSERT_EQ(log.pings.size(), 2u);
  EXPECT_EQ(log.pings[0].twtt_s, (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
  EXPECT_EQ(log.pings[0].line, 3u);
  EXPECT_EQ(*log.pings[0].depth_m, 10.0);
  EXPECT_EQ(*log.pings[0].heading_deg, 90.0);
  EXPECT_EQ(*log.pings[0].truth_end_m, Eigen::Vector2d(50, 50));
  EXPECT_EQ(log.ignored_columns, std::vector<std::string>{"battery_v"});
  // Missing replies (empty or NaN) are no reply; an empty depth no reading.
  EXPECT_TRUE(std::isnan(log.pings[1].twtt_s[1]));
  EXPECT_TRUE(std::isnan(log.pings[1].twtt_s[3]));
  EXPECT_FALSE(log.pings[1].depth_m.has_value());
  EXPECT_FALSE(log.pings[1].truth_end_m.has_value());
}

TEST(PingLog, ReadsAMissionsPingsCsvByPosition) {
  const PingLog log = parse_ping_log(
      "# lblcheck mission: scenario paper\n"
      "t_s,true_x_m,true_y_m,fix_valid,fix_x_m,fix_y_m,twtt_1_s,twtt_2_s,twtt_3_s,twtt_4_s,"
      "fix_kind\n"
      "0,10,10,1,10,10,0.1,0.2,,0.4,OK\n",
      "pings.csv", paper());
  EXPECT_TRUE(log.mission_form);
  EXPECT_EQ(log.truth_columns, "true_x_m,true_y_m");
  EXPECT_EQ(*log.pings[0].depth_m, paper().mission->depth_m);  // the mission flew at it
  EXPECT_TRUE(std::isnan(log.pings[0].twtt_s[2]));
}

TEST(PingLog, LatLonTruthNeedsTheOriginAndIsPlacedInTheLocalFrame) {
  EXPECT_NE(
      error_of("t_s,B1,B2,B3,B4,depth_m,lat,lon\n0,0.1,0.1,0.1,0.1,10,45,10\n").find("no origin"),
      std::string::npos);
  Scenario geo = paper();
  geo.origin = LatLon{45.0, 10.0};
  const PingLog log =
      parse_ping_log("t_s,B1,B2,B3,B4,depth_m,lat,lon\n0,0.1,0.1,0.1,0.1,10,45.01666666666667,10\n",
                     "log.csv", geo);
  EXPECT_NEAR(log.pings[0].truth_end_m->y(), 111132.0 / 60, 0.05);
  EXPECT_NE(error_of("t_s,B1,B2,B3,B4,depth_m,lat,lon\n0,0.1,0.1,0.1,0.1,10,95,10\n", geo)
                .find("log.csv:2:7"),
            std::string::npos);
}

TEST(PingLog, MalformedInputNamesFileLineAndColumn) {
  const std::string header = "t_s,B1,B2,B3,B4,depth_m\n";
  struct Case {
    std::string text, expected;
  } cases[] = {
      {header + "0,0.1,0.1,abc,0.1,10\n",
       "log.csv:2:4: field 'B3': column 4 (B3): 'abc' is not a number"},
      {header + "0,0.1,0.1,0.1,0.1,10\n1,0.1,-0.1,0.1,0.1,10\n", "log.csv:3:3"},
      {header + "0,0.1,0.1,0.1,0.1,inf\n", "log.csv:2:6: field 'depth_m'"},
      {header + "5,0.1,0.1,0.1,0.1,10\n4,0.1,0.1,0.1,0.1,10\n", "time goes backwards"},
      {header + ",0.1,0.1,0.1,0.1,10\n", "every ping needs its time"},
      {header + "0,0.1,0.1,0.1\n", "log.csv:2"},
      {header, "no pings"},
      {"", "the log is empty"},
      {"t_s,B1,B2,B3,depth_m\n0,1,1,1,10\n", "no reply-time column for beacon 'B4'"},
      {"t_s,B1,B2,B3,B4,twtt_B9_s,depth_m\n0,1,1,1,1,1,10\n",
       "beacon 'B9', which the scenario does not have (its beacons: B1, B2, B3, B4"},
      {"t_s,B1,B2,B3,B4\n0,1,1,1,1\n", "no 'depth_m' column"},
      {"B1,B2,B3,B4,depth_m\n1,1,1,1,10\n", "no 't_s' column"},
      {"t_s,B1,twtt_B1_s,B2,B3,B4,depth_m\n0,1,1,1,1,1,10\n", "two reply-time columns"},
      {"t_s,B1,B2,B3,B4,depth_m,x_m\n0,1,1,1,1,10,5\n", "without 'y_m'"},
      {"t_s,B1,B2,B3,B4,depth_m,t_s\n0,1,1,1,1,10,0\n", "appears twice"},
  };
  for (const Case& c : cases) {
    EXPECT_NE(error_of(c.text).find(c.expected), std::string::npos)
        << "input:\n"
        << c.text << "\ngot: " << error_of(c.text);
  }
}

TEST(PingLog, NeverCrashesOnGarbage) {
  std::string text = "t_s,B1,B2,B3,B4,depth_m\n";
  for (int i = 0; i < 256; ++i) text += static_cast<char>((i * 37) % 256);
  EXPECT_NE(error_of(text), "no error");
  EXPECT_NE(error_of(std::string("t_s,B1,B2,B3,B4,depth_m\n0,\"1,1,1,1,10\n")), "no error");
}

}  // namespace
}  // namespace lblcheck::logs
