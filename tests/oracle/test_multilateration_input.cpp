// Bad pings and options are statuses (kInvalidInput with a message naming the
// field), never exceptions or crashes.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <functional>
#include <limits>

#include "tests/oracle/test_multilateration_util.h"

namespace lblcheck {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct BadCase {
  const char* name;
  const char* field;  // must appear in the message
  std::function<void(LblConfig&, Ping&, OracleOptions&)> spoil;
};

TEST(MultilaterationInput, BadInputIsAStatusNamingTheField) {
  const std::vector<BadCase> cases = {
      {"infinite twtt", "twtt_s[1]",
       [](LblConfig&, Ping& p, OracleOptions&) { p.twtt_s[1] = kInf; }},
      {"negative twtt", "twtt_s[2]",
       [](LblConfig&, Ping& p, OracleOptions&) { p.twtt_s[2] = -0.1; }},
      {"twtt shorter than the turnaround", "turnaround",
       [](LblConfig& c, Ping& p, OracleOptions&) { c.turnaround_s = 1.0; }},
      {"too many times", "twtt_s",
       [](LblConfig&, Ping& p, OracleOptions&) { p.twtt_s.push_back(0.1); }},
      {"too few times", "twtt_s", [](LblConfig&, Ping& p, OracleOptions&) { p.twtt_s.pop_back(); }},
      {"NaN depth", "depth_m",
       [](LblConfig&, Ping& p, OracleOptions&) { p.depth_m = std::nan(""); }},
      {"infinite depth", "depth_m", [](LblConfig&, Ping& p, OracleOptions&) { p.depth_m = -kInf; }},
      {"NaN beacon", "beacons[3]",
       [](LblConfig& c, Ping&, OracleOptions&) { c.beacons[3].pos_end_m.y() = std::nan(""); }},
      {"zero sound speed", "sound_speed",
       [](LblConfig& c, Ping&, OracleOptions&) { c.sound_speed_mps = 0.0; }},
      {"NaN sound speed", "sound_speed",
       [](LblConfig& c, Ping&, OracleOptions&) { c.sound_speed_mps = std::nan(""); }},
      {"negative turnaround", "turnaround",
       [](LblConfig& c, Ping&, OracleOptions&) { c.turnaround_s = -1e-3; }},
      {"NaN prior", "prior",
       [](LblConfig&, Ping& p, OracleOptions&) { p.prior_pos_end_m = Vec3(0, kInf, 0); }},
      {"zero timing sigma", "timing_sigma_s",
       [](LblConfig&, Ping&, OracleOptions& o) { o.timing_sigma_s = 0.0; }},
      {"NaN hdop threshold", "hdop_threshold",
       [](LblConfig&, Ping&, OracleOptions& o) { o.hdop_threshold = std::nan(""); }},
      {"no iterations", "max_iterations",
       [](LblConfig&, Ping&, OracleOptions& o) { o.max_iterations = 0; }},
      {"negative loss scale", "loss_scale_m",
       [](LblConfig&, Ping&, OracleOptions& o) { o.loss_scale_m = -1.0; }},
  };
  for (const BadCase& c : cases) {
    LblConfig config = mlat_test::paper_square();
    Ping ping = mlat_test::ping_from(config, Vec3(30, 40, 10), true);
    OracleOptions options;
    c.spoil(config, ping, options);
    OracleFix fix;
    ASSERT_NO_THROW(fix = solve_fix(config, ping, options)) << c.name;
    EXPECT_EQ(fix.termination, OracleTermination::kInvalidInput) << c.name;
    EXPECT_FALSE(fix.usable) << c.name;
    EXPECT_NE(fix.message.find(c.field), std::string::npos) << c.name << ": " << fix.message;
  }
}

TEST(MultilaterationInput, NanIsNoReplyNotAnError) {
  const LblConfig config = mlat_test::paper_square();
  const Vec3 truth(30, 40, 10);
  Ping ping = mlat_test::ping_from(config, truth, true);
  ping.twtt_s[0] = std::nan("");
  const OracleFix fix = solve_fix(config, ping);
  EXPECT_EQ(fix.termination, OracleTermination::kConverged) << fix.message;
  EXPECT_EQ(fix.replies_used, 3);
  EXPECT_EQ(fix.beacons_used, (std::vector<int>{1, 2, 3}));
  EXPECT_LE((fix.pos_end_m - truth).norm(), 1e-6);
}

TEST(MultilaterationInput, DefaultOptionsAreValidAndEnumsHaveNames) {
  EXPECT_EQ(OracleOptions{}.validate(), "");
  EXPECT_STREQ(to_string(GeometryClass::kIllConditioned), "ILL_CONDITIONED");
  EXPECT_STREQ(to_string(OracleTermination::kTooFewReplies), "TOO_FEW_REPLIES");
  EXPECT_STREQ(to_string(RobustLoss::kCauchy), "cauchy");
}

// Huge but finite times: the ranges overflow to infinity and must be caught.
TEST(MultilaterationInput, OverflowingRangesAreInvalid) {
  LblConfig config = mlat_test::paper_square();
  config.sound_speed_mps = 1e300;
  Ping ping = mlat_test::ping_from(mlat_test::paper_square(), Vec3(30, 40, 10), true);
  ping.twtt_s[0] = 1e300;
  const OracleFix fix = solve_fix(config, ping);
  EXPECT_EQ(fix.termination, OracleTermination::kInvalidInput) << fix.message;
}

// Any doubles at all (NaN, infinities, 1e300, denormals, negative) for beacons,
// times, depth and speed: never a throw or crash, and a usable fix is finite.
RC_GTEST_PROP(MultilaterationInput, GarbageNeverCrashes, ()) {
  const auto any = [] {
    return rc::gen::oneOf(rc::gen::arbitrary<double>(), mlat_test::gen_uniform(-200, 200),
                          rc::gen::element(std::nan(""), kInf, -kInf, 1e300, -1e300, 0.0, 5e-324));
  };
  LblConfig config;
  const int n = *rc::gen::inRange(0, 6);
  for (int i = 0; i < n; ++i)
    config.beacons.push_back({mlat_test::beacon_id(i), Vec3(*any(), *any(), *any())});
  config.sound_speed_mps = *rc::gen::element(1535.0, *any());
  config.turnaround_s = *rc::gen::element(0.0, *any());
  Ping ping;
  const int m = *rc::gen::element(n, *rc::gen::inRange(0, 7));
  for (int i = 0; i < m; ++i)
    ping.twtt_s.push_back(*rc::gen::oneOf(any(), mlat_test::gen_uniform(0, 0.3)));
  if (*rc::gen::arbitrary<bool>()) ping.depth_m = *any();
  OracleFix fix;
  try {
    fix = solve_fix(config, ping);
  } catch (...) {
    RC_FAIL("solve_fix threw");
  }
  RC_ASSERT(!fix.message.empty());
  if (fix.usable) {
    RC_ASSERT(fix.pos_end_m.allFinite());
    RC_ASSERT(fix.termination == OracleTermination::kConverged);
  }
}

}  // namespace
}  // namespace lblcheck
