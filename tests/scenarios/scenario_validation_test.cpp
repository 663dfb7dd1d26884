// Every way a scenario file can be wrong gives an InputError naming the file,
// the line and column, and the field path, and saying how to fix it.
#include <gtest/gtest.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "core/seawater_sound_speed.h"

#include <string>

#include "core/errors.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

// A small valid scenario; each case replaces one line or adds some.
std::string scenario_text(const std::string& water = "water: {depth_m: 20, sound_speed_mps: 1535}",
                          const std::string& beacon2 = "  - {id: B2, x_m: 100, y_m: 0, z_m: 10}",
                          const std::string& extra = "") {
  return "name: t\n" + water + "\nbeacons:\n  - {id: B1, x_m: 0, y_m: 0, z_m: 10}\n" + beacon2 +
         "\n" + extra;
}
std::string with_extra(const std::string& extra) {
  return scenario_text("water: {depth_m: 20, sound_speed_mps: 1535}",
                       "  - {id: B2, x_m: 100, y_m: 0, z_m: 10}", extra);
}
std::string with_water(const std::string& water) {
  return scenario_text(water);
}
std::string with_beacon(const std::string& beacon2) {
  return scenario_text("water: {depth_m: 20, sound_speed_mps: 1535}", beacon2);
}

// 1-based line of the first line containing `marker`; 0 if none.
int line_of(const std::string& text, const std::string& marker) {
  const size_t at = text.find(marker);
  if (at == std::string::npos) {
    return 0;
  }
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

struct BadCase {
  std::string name;
  std::string yaml;
  std::string field;   // expected field path ("" = none)
  std::string marker;  // text on the line the error must point at ("" = no line check)
  std::string advice;  // a piece of the message that says what is wrong or how to fix it
};

// Keeps failure messages readable (GoogleTest would otherwise dump bytes).
void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

class RejectsBadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(RejectsBadScenario, NamingFileLineFieldAndFix) {
  const BadCase& c = GetParam();
  try {
    parse_scenario(c.yaml, "bad.yaml");
    FAIL() << "accepted:\n" << c.yaml;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.field(), c.field) << message;
    if (!c.marker.empty()) {
      const int line = line_of(c.yaml, c.marker);
      ASSERT_GT(line, 0) << "marker not in the text: " << c.marker;
      EXPECT_EQ(e.where().rfind("bad.yaml:" + std::to_string(line) + ":", 0), 0u)
          << "where = " << e.where() << ", expected line " << line;
    } else {
      EXPECT_EQ(e.where().rfind("bad.yaml", 0), 0u) << e.where();
    }
    EXPECT_NE(message.find(c.advice), std::string::npos)
        << "message lacks '" << c.advice << "': " << message;
  }
}

const BadCase kBadCases[] = {
    // A sloping bottom: the points, the plane through them, the site over it.
    {"BathymetryAndDepthBoth",
     with_water("water: {depth_m: 20, sound_speed_mps: 1535, bathymetry: [{x_m: 0, y_m: 0, "
                "depth_m: 20}, {x_m: 100, y_m: 0, depth_m: 25}, {x_m: 0, y_m: 100, depth_m: 20}]}"),
     "water.bathymetry", "bathymetry", "not both"},
    {"BathymetryTooFewPoints",
     with_water("water: {sound_speed_mps: 1535, bathymetry: [{x_m: 0, y_m: 0, depth_m: 20}, "
                "{x_m: 100, y_m: 0, depth_m: 25}]}"),
     "water.bathymetry", "bathymetry", "at least 3 points"},
    {"BathymetryCollinear",
     with_water("water: {sound_speed_mps: 1535, bathymetry: [{x_m: 0, y_m: 0, depth_m: 20}, "
                "{x_m: 50, y_m: 0, depth_m: 25}, {x_m: 100, y_m: 0, depth_m: 30}]}"),
     "water.bathymetry", "bathymetry", "lie on one line"},
    {"BathymetryPointDepthNotPositive",
     with_water("water:\n  sound_speed_mps: 1535\n  bathymetry:\n"
                "    - {x_m: 0, y_m: 0, depth_m: 20}\n    - {x_m: 100, y_m: 0, depth_m: 25}\n"
                "    - {x_m: 0, y_m: 100, depth_m: -3}"),
     "water.bathymetry[2].depth_m", "depth_m: -3", "must be finite and > 0 m"},
    {"BathymetryTooSteep",
     with_water("water: {sound_speed_mps: 1535, bathymetry: [{x_m: 0, y_m: 0, depth_m: 20}, "
                "{x_m: 100, y_m: 0, depth_m: 80}, {x_m: 0, y_m: 100, depth_m: 20}]}"),
     "water.bathymetry", "bathymetry", "steeper than the 20 deg"},
    {"BathymetryReachesTheSurface",
     with_water("water: {sound_speed_mps: 1535, bathymetry: [{x_m: 50, y_m: 0, depth_m: 5}, "
                "{x_m: 100, y_m: 0, depth_m: 15}, {x_m: 50, y_m: 100, depth_m: 5}]}"),
     "water.bathymetry", "bathymetry", "reaches the surface inside the site"},
    {"BeaconBelowTheSlopingBottom",
     scenario_text("water: {sound_speed_mps: 1535, bathymetry: [{x_m: 0, y_m: 0, depth_m: 12}, "
                   "{x_m: 100, y_m: 0, depth_m: 30}, {x_m: 0, y_m: 100, depth_m: 12}]}",
                   "  - {id: B2, x_m: 100, y_m: 0, z_m: 35}"),
     "beacons[1].z_m", "z_m: 35", "is below the bottom (water depth 30 m)"},
    // Unknown keys, at every level.
    {"UnknownTopLevelKey", with_extra("wter: 1\n"), "wter", "wter", "did you mean 'water'"},
    {"UnknownKeyInWater", with_water("water: {depth_m: 20, sound_speed_mps: 1535, salinity: 35}"),
     "water.salinity", "salinity", "unknown key 'salinity'"},
    {"UnknownKeyInBeacon", with_beacon("  - {id: B2, x_m: 100, y_m: 0, z: 10}"), "beacons[1].z",
     "z: 10", "did you mean 'z_m'"},
    {"UnknownKeyInProfileSample",
     with_water("water: {depth_m: 20, sound_speed_profile: [{depth_m: 0, speed_mps: 1500}, "
                "{depth_m: 20, speed: 1490}]}"),
     "water.sound_speed_profile[1].speed", "speed:", "did you mean 'speed_mps'"},
    {"CtdAndConstantSpeedBoth",
     with_water("water: {depth_m: 20, sound_speed_mps: 1535, ctd: [{depth_m: 0, temperature_c: "
                "12, salinity_psu: 35}]}"),
     "water.ctd", "ctd:", "not several"},
    {"CtdSampleOutsideTheEquation",
     with_water("water:\n  depth_m: 20\n  sound_speed_equation: mackenzie\n  ctd:\n"
                "    - {depth_m: 0, temperature_c: 12, salinity_psu: 35}\n"
                "    - {depth_m: 10, temperature_c: 12, salinity_psu: 5}"),
     "water.ctd[1]", "salinity_psu: 5", "salinity_psu 5 psu is outside 25 .. 40"},
    {"CtdDepthsNotIncreasing",
     with_water("water:\n  depth_m: 20\n  ctd:\n"
                "    - {depth_m: 5, temperature_c: 12, salinity_psu: 35}\n"
                "    - {depth_m: 5, temperature_c: 11, salinity_psu: 35}"),
     "water.ctd[1]", "temperature_c: 11", "increase strictly"},
    {"UnknownSoundSpeedEquation",
     with_water("water: {depth_m: 20, sound_speed_equation: delgrosso, ctd: [{depth_m: 0, "
                "temperature_c: 12, salinity_psu: 35}]}"),
     "water.sound_speed_equation", "delgrosso", "use unesco"},
    {"NegativeBeaconTurnaround",
     with_beacon("  - {id: B2, x_m: 100, y_m: 0, z_m: 10, turnaround_s: -0.01}"),
     "beacons[1].turnaround_s", "turnaround_s: -0.01", "must be 0 s or more"},
    {"NegativeReplyChannel",
     with_beacon("  - {id: B2, x_m: 100, y_m: 0, z_m: 10, reply_channel: -2}"),
     "beacons[1].reply_channel", "reply_channel", "numbered from 1"},
    {"UnknownRangingMode", with_extra("ranging: {mode: three_way}\n"), "ranging.mode", "three_way",
     "one_way"},
    {"ClockErrorWithTwoWayRanging",
     with_beacon("  - {id: B2, x_m: 100, y_m: 0, z_m: 10, clock: {offset_s: 0.001}}"),
     "beacons[1].clock", "offset_s: 0.001", "mode: one_way"},
    {"VehicleClockOffsetTooLarge",
     with_extra("ranging: {mode: one_way, vehicle_clock: {offset_s: 3600}}\n"),
     "ranging.vehicle_clock", "offset_s: 3600", "at most 10 s"},
    {"UnknownKeyInSignal", with_extra("signal: {freq_hz: 12000}\n"), "signal.freq_hz", "freq_hz",
     "Allowed keys: frequency_hz"},
    {"UnknownKeyInGrid", with_extra("receiver_grid: {nz: 3}\n"), "receiver_grid.nz", "nz",
     "unknown key 'nz'"},
    {"UnknownKeyInGrt", with_extra("grt: {C: 0.3}\n"), "grt.C", "C: 0.3", "did you mean 'c'"},
    {"UnknownKeyInMission", with_extra("mission:\n  speed: 1.5\n"), "mission.speed",
     "speed:", "did you mean 'speed_mps'"},
    {"UnknownKeyInEstimator", with_extra("estimator: {spec: builtin:reference, opts: {}}\n"),
     "estimator.opts", "opts", "did you mean 'options'"},
    {"UnknownKeyInPing", with_extra("pings:\n  - {twtt_s: [0.1, 0.2], depth: 10}\n"),
     "pings[0].depth", "depth:", "did you mean 'depth_m'"},
    {"RepeatedKey", with_extra("max_bounces: 3\nmax_bounces: 4\n"), "max_bounces", "max_bounces: 4",
     "appears twice"},
    {"NonScalarKey", with_extra("? [a, b]\n: 1\n"), "", "? [a", "plain name"},

    // Missing required fields.
    {"MissingWater", "name: t\nbeacons:\n  - {id: B1, x_m: 0, y_m: 0, z_m: 10}\n", "water",
     "name: t", "missing required field 'water'"},
    {"MissingWaterDepth", with_water("water: {sound_speed_mps: 1535}"), "water.depth_m",
     "water:", "add 'depth_m: 20'"},
    {"MissingSoundSpeed", with_water("water: {depth_m: 20}"), "water.sound_speed_mps",
     "water:", "sound_speed_profile"},
    {"MissingBeacons", "water: {depth_m: 20, sound_speed_mps: 1535}\n", "beacons", "water",
     "missing required field 'beacons'"},
    {"MissingBeaconDepth", with_beacon("  - {id: B2, x_m: 100, y_m: 0}"), "beacons[1].z_m",
     "id: B2", "missing required field 'z_m'"},
    {"MissingBeaconId", with_beacon("  - {x_m: 100, y_m: 0, z_m: 10}"), "beacons[1].id", "x_m: 100",
     "missing required field 'id'"},
    {"MissingPingTimes", with_extra("pings:\n  - {t_s: 1}\n"), "pings[0].twtt_s", "t_s: 1",
     "missing required field 'twtt_s'"},

    // Wrong types.
    {"TextForANumber", with_water("water: {depth_m: deep, sound_speed_mps: 1535}"), "water.depth_m",
     "deep", "expected a number, got 'deep'"},
    {"QuotedNumber", with_water("water: {depth_m: \"20\", sound_speed_mps: 1535}"), "water.depth_m",
     "depth_m", "remove the quotes"},
    {"ScalarForAMapping", with_water("water: 20"), "water", "water: 20", "expected a mapping"},
    {"MappingForAList", "water: {depth_m: 20, sound_speed_mps: 1535}\nbeacons: {id: B1}\n",
     "beacons", "beacons:", "expected a list"},
    {"FractionalCount", with_extra("receiver_grid: {nx: 10.5}\n"), "receiver_grid.nx",
     "nx:", "whole number"},
    {"NotABoolean", with_extra("receiver_grid: {cell_centred: maybe}\n"),
     "receiver_grid.cell_centred", "maybe", "expected true or false"},
    {"ScalarTriggerLevels", with_extra("trigger_levels: 0.01\n"), "trigger_levels",
     "trigger_levels", "expected a list"},
    {"ListForAnId", with_beacon("  - {id: [B2], x_m: 100, y_m: 0, z_m: 10}"), "beacons[1].id",
     "[B2]", "expected text"},
    {"EmptyValue", with_extra("turnaround_s:\n"), "turnaround_s",
     "turnaround_s:", "got an empty value"},
    {"ShortPriorPosition", with_extra("pings:\n  - {twtt_s: [0.1, 0.2], prior_m: [1, 2]}\n"),
     "pings[0].prior_m", "prior_m", "3 numbers"},
    {"TextReplyTime", with_extra("pings:\n  - {twtt_s: [0.1, soon]}\n"), "pings[0].twtt_s[1]",
     "soon", "null for no reply"},
    {"OptionsNotAMapping", with_extra("estimator: {options: [a]}\n"), "estimator.options",
     "options", "mapping"},

    // Depths and positions.
    {"NegativeWaterDepth", with_water("water: {depth_m: -5, sound_speed_mps: 1535}"),
     "water.depth_m", "depth_m: -5", "greater than 0"},
    {"ZeroWaterDepth", with_water("water: {depth_m: 0, sound_speed_mps: 1535}"), "water.depth_m",
     "depth_m: 0", "greater than 0"},
    {"BeaconAboveTheSurface", with_beacon("  - {id: B2, x_m: 100, y_m: 0, z_m: -1}"),
     "beacons[1].z_m", "z_m: -1", "above the surface"},
    {"BeaconBelowTheBottom", with_beacon("  - {id: B2, x_m: 100, y_m: 0, z_m: 25}"),
     "beacons[1].z_m", "z_m: 25", "below the bottom (water depth 20 m)"},
    {"DuplicateBeaconIds", with_beacon("  - {id: B1, x_m: 100, y_m: 0, z_m: 10}"), "beacons[1].id",
     "id: B1, x_m: 100", "used twice"},
    {"NoBeacons", "water: {depth_m: 20, sound_speed_mps: 1535}\nbeacons: []\n", "beacons",
     "beacons", "at least one beacon"},
    {"GridBelowTheBottom", with_extra("receiver_grid: {depth_m: 21}\n"), "receiver_grid.depth_m",
     "depth_m: 21", "below the bottom"},
    {"GridAboveTheSurface", with_extra("receiver_grid: {depth_m: -1}\n"), "receiver_grid.depth_m",
     "depth_m: -1", "above the surface"},
    {"ZeroColumns", with_extra("receiver_grid: {nx: 0}\n"), "receiver_grid.nx", "nx: 0",
     "1 or more"},
    {"NegativeRows", with_extra("receiver_grid: {ny: -2}\n"), "receiver_grid.ny", "ny: -2",
     "1 or more"},
    {"HugeGrid", with_extra("receiver_grid: {nx: 100000, ny: 100000}\n"), "receiver_grid",
     "receiver_grid", "at most"},
    {"ReversedGrid", with_extra("receiver_grid: {x0_m: 50, x1_m: 10}\n"), "receiver_grid.x1_m",
     "x1_m: 10", "less than x0_m"},
    {"MissionBelowTheBottom", with_extra("mission: {depth_m: 30}\n"), "mission.depth_m",
     "depth_m: 30", "below the bottom"},
    {"MissionFasterThanTheVehicle", with_extra("mission: {speed_mps: 3}\n"), "mission.speed_mps",
     "speed_mps: 3", "exceeds max_speed_mps"},

    // Sound speed.
    {"ZeroSoundSpeed", with_water("water: {depth_m: 20, sound_speed_mps: 0}"),
     "water.sound_speed_mps", "sound_speed_mps: 0", "greater than 0"},
    {"NegativeSoundSpeed", with_water("water: {depth_m: 20, sound_speed_mps: -1500}"),
     "water.sound_speed_mps", "-1500", "greater than 0"},
    {"BothSpeedAndProfile",
     with_water("water: {depth_m: 20, sound_speed_mps: 1500, sound_speed_profile: []}"),
     "water.sound_speed_profile", "sound_speed_profile", "not several"},
    {"ProfileSpeedZero",
     with_water("water: {depth_m: 20, sound_speed_profile: [{depth_m: 0, speed_mps: 1500}, "
                "{depth_m: 20, speed_mps: 0}]}"),
     "water.sound_speed_profile[1].speed_mps", "water:", "greater than 0"},
    {"ProfileOutOfOrder",
     "water:\n  depth_m: 20\n  sound_speed_profile:\n    - {depth_m: 0, speed_mps: 1500}\n"
     "    - {depth_m: 15, speed_mps: 1495}\n    - {depth_m: 10, speed_mps: 1490}\n"
     "    - {depth_m: 20, speed_mps: 1490}\nbeacons:\n  - {id: B1, x_m: 0, y_m: 0, z_m: 10}\n",
     "water.sound_speed_profile[2].depth_m", "depth_m: 10,", "increase strictly"},
    {"ProfileNotFromTheSurface",
     "water:\n  depth_m: 20\n  sound_speed_profile:\n    - {depth_m: 2, speed_mps: 1500}\n"
     "    - {depth_m: 20, speed_mps: 1490}\nbeacons:\n  - {id: B1, x_m: 0, y_m: 0, z_m: 10}\n",
     "water.sound_speed_profile[0].depth_m", "depth_m: 2,", "make the first depth_m 0"},
    {"ProfileNotToTheBottom",
     "water:\n  depth_m: 20\n  sound_speed_profile:\n    - {depth_m: 0, speed_mps: 1500}\n"
     "    - {depth_m: 12, speed_mps: 1490}\nbeacons:\n  - {id: B1, x_m: 0, y_m: 0, z_m: 10}\n",
     "water.sound_speed_profile[1].depth_m", "depth_m: 12", "add a sample at depth_m: 20"},
    {"ProfileOfOneSample",
     with_water("water: {depth_m: 20, sound_speed_profile: [{depth_m: 0, speed_mps: 1500}]}"),
     "water.sound_speed_profile", "water:", "write sound_speed_mps instead"},

    // NaN and infinity.
    {"NanDepth", with_water("water: {depth_m: .nan, sound_speed_mps: 1535}"), "water.depth_m",
     ".nan", "finite number"},
    {"InfBeaconX", with_beacon("  - {id: B2, x_m: .inf, y_m: 0, z_m: 10}"), "beacons[1].x_m",
     ".inf", "finite number"},
    {"NegativeInfGrid", with_extra("receiver_grid: {x0_m: -.inf}\n"), "receiver_grid.x0_m", "-.inf",
     "finite number"},
    {"NanTriggerLevel", with_extra("trigger_levels: [0.01, .NaN]\n"), "trigger_levels[1]", ".NaN",
     "finite number"},
    {"OverflowingNumber", with_extra("turnaround_s: 1e999\n"), "turnaround_s", "1e999",
     "too large"},
    {"NanPingDepth", with_extra("pings:\n  - {twtt_s: [0.1, 0.2], depth_m: .nan}\n"),
     "pings[0].depth_m", ".nan", "finite number"},
    {"InfPriorPosition", with_extra("pings:\n  - {twtt_s: [0.1, 0.2], prior_m: [0, .inf, 0]}\n"),
     "pings[0].prior_m[1]", ".inf", "finite number"},

    // Other ranges.
    {"ZeroTriggerLevel", with_extra("trigger_levels: [0.005, 0]\n"), "trigger_levels[1]",
     "trigger_levels", "greater than 0"},
    {"NegativeTriggerLevel", with_extra("trigger_levels: [-0.01]\n"), "trigger_levels[0]",
     "trigger_levels", "greater than 0"},
    {"NoTriggerLevels", with_extra("trigger_levels: []\n"), "trigger_levels", "trigger_levels",
     "at least one trigger level"},
    {"ReflectionAboveOne", with_extra("surface_reflection: -1.5\n"), "surface_reflection",
     "surface_reflection", "between -1 and 1"},
    {"NegativeTurnaround", with_extra("turnaround_s: -0.001\n"), "turnaround_s", "turnaround_s",
     "0 s or more"},
    {"NegativeBounces", with_extra("max_bounces: -1\n"), "max_bounces", "max_bounces", "between 0"},
    {"TooManyBounces", with_extra("max_bounces: 5000\n"), "max_bounces", "max_bounces",
     "between 0"},
    {"RampsLongerThanTheBurst", with_extra("signal: {duration_s: 0.0004}\n"), "signal.ramp_cycles",
     "signal", "fewer ramp cycles"},
    {"SampleRateBelowNyquist", with_extra("signal: {sample_rate_hz: 20000}\n"),
     "signal.sample_rate_hz", "sample_rate_hz", "twice frequency_hz"},
    {"ZeroFrequency", with_extra("signal: {frequency_hz: 0}\n"), "signal.frequency_hz",
     "frequency_hz", "greater than 0"},
    {"UnknownFan", with_extra("grt: {fan: spiral}\n"), "grt.fan", "spiral", "'equal-solid-angle'"},
    {"ZeroGaussianWidth", with_extra("grt: {a: 0}\n"), "grt.a", "a: 0", "greater than 0"},
    {"PingReplyCountDiffers", with_extra("pings:\n  - {twtt_s: [0.1, 0.2, 0.3]}\n"),
     "pings[0].twtt_s", "twtt_s", "has 3 reply times but the scenario has 2 beacons"},

    // Not YAML at all, or not one scenario.
    {"UnclosedBracket", with_extra("trigger_levels: [0.01, 0.02\nmax_bounces: 3\n"), "",
     "max_bounces: 3", "malformed YAML"},
    {"BadIndentation", "water:\n  depth_m: 20\n sound_speed_mps: 1535\n", "", " sound_speed_mps",
     "malformed YAML"},
    {"TwoDocuments", with_extra("---\nname: other\n"), "", "---", "exactly one"},
    {"EmptyFile", "", "", "", "the scenario is empty"},
    // yaml-cpp 0.7's LoadAll loops forever on this; it must be refused.
    {"StrayCommaAtTheTop", ", a\nwater: 1\n", "", ", a", "malformed YAML"},
    {"CommentsOnly", "# nothing here\n", "", "", "the scenario is empty"},
    {"TopLevelList", "- water\n", "", "- water", "expected a mapping"},
};

INSTANTIATE_TEST_SUITE_P(ScenarioValidation, RejectsBadScenario, ::testing::ValuesIn(kBadCases),
                         [](const auto& info) { return info.param.name; });

TEST(ScenarioValidation, ErrorPointsAtTheExactColumn) {
  const std::string text = with_beacon("  - {id: B2, x_m: 100, y_m: 0, z_m: 25}");
  try {
    parse_scenario(text, "dir/file.yaml");
    FAIL();
  } catch (const InputError& e) {
    // z_m starts at column 32 of line 5 (1-based).
    EXPECT_EQ(e.where(), "dir/file.yaml:5:32");
    EXPECT_EQ(std::string(e.what()).rfind("dir/file.yaml:5:32: field 'beacons[1].z_m': ", 0), 0u)
        << e.what();
  }
}

TEST(ScenarioValidation, MissingFileNamesThePathAndTheAlternative) {
  try {
    load_scenario("no/such/scenario.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "no/such/scenario.yaml");
    EXPECT_NE(std::string(e.what()).find("'paper'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_scenario("builtin:nonesuch"), InputError);
  EXPECT_THROW(load_scenario("tests"), InputError);  // a directory
}

TEST(ScenarioValidation, ScenarioBuiltInCodeIsCheckedToo) {
  Scenario s = load_scenario("paper");
  EXPECT_NO_THROW(validate_scenario(s));
  s.beacons[2].pos_end_m.z() = 30.0;
  try {
    validate_scenario(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "builtin:paper");
    EXPECT_EQ(e.field(), "beacons[2].z_m");
  }
  s = load_scenario("paper");
  s.water.depth_m = std::nan("");
  EXPECT_THROW(validate_scenario(s), InputError);
}

TEST(ScenarioValidation, NoReplyAndDeliberatelyBadTimesAreKeptForReplays) {
  const Scenario s =
      parse_scenario(with_extra("pings:\n  - {twtt_s: [null, .nan]}\n  - {twtt_s: [~, .inf]}\n"
                                "  - {twtt_s: [-0.5, 0], note: \"negative and zero times\"}\n"
                                "  - twtt_s:\n      -\n      - 0.1\n"),
                     "replay.yaml");
  ASSERT_EQ(s.pings.size(), 4u);
  EXPECT_TRUE(std::isnan(s.pings[0].twtt_s[0]));
  EXPECT_TRUE(std::isnan(s.pings[0].twtt_s[1]));
  EXPECT_TRUE(std::isnan(s.pings[1].twtt_s[0]));
  EXPECT_TRUE(std::isinf(s.pings[1].twtt_s[1]));
  EXPECT_EQ(s.pings[2].twtt_s[0], -0.5);
  EXPECT_EQ(s.pings[2].note, "negative and zero times");
  EXPECT_TRUE(std::isnan(s.pings[3].twtt_s[0]));  // an empty list item
  EXPECT_EQ(s.pings[3].twtt_s[1], 0.1);
}

TEST(ScenarioValidation, OmittedSectionsTakeTheDocumentedDefaults) {
  const Scenario s = parse_scenario(scenario_text(), "min.yaml");
  const Scenario defaults;
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.water.surface_reflection, -1.0);
  EXPECT_EQ(s.water.bottom_reflection, 1.0);
  EXPECT_EQ(s.signal.frequency_hz, defaults.signal.frequency_hz);
  EXPECT_EQ(s.grid.size(), 80);
  EXPECT_EQ(s.trigger_levels, defaults.trigger_levels);
  EXPECT_EQ(s.max_bounces, 10);
  EXPECT_EQ(s.grt.fan, "uniform");
  EXPECT_FALSE(s.mission.has_value());
  EXPECT_TRUE(s.pings.empty());
}

TEST(ScenarioValidation, ACtdCastBecomesTheProfileAtTheOriginsLatitude) {
  const std::string water =
      "water:\n  depth_m: 20\n  ctd:\n    - {depth_m: 1, temperature_c: 16, salinity_psu: 36}\n"
      "    - {depth_m: 15, temperature_c: 11, salinity_psu: 36.5}\n";
  const std::string beacons = "beacons: [{id: B1, x_m: 0, y_m: 0, z_m: 10}]\n";
  const Scenario s = parse_scenario(water + beacons, "ctd.yaml");
  const SoundSpeedProfile& p = s.water.sound_speed;
  ASSERT_EQ(p.depth_m, (std::vector<double>{0.0, 1.0, 15.0, 20.0}));
  EXPECT_DOUBLE_EQ(p.speed_mps[1],
                   unesco_sound_speed_mps(36.0, 16.0, pressure_dbar_at_depth(1.0, 45.0) / 10));
  EXPECT_NEAR(p.speed_mps[2], 1496.0, 2.0) << "11 degC, 36.5 psu near the surface";
  // With an origin, its latitude sets the pressure at depth.
  const Scenario at_equator =
      parse_scenario(water + "origin: {lat_deg: 0, lon_deg: 10}\n" + beacons, "ctd_equator.yaml");
  EXPECT_DOUBLE_EQ(at_equator.water.sound_speed.speed_mps[2],
                   unesco_sound_speed_mps(36.5, 11.0, pressure_dbar_at_depth(15.0, 0.0) / 10));
  const Scenario mackenzie = parse_scenario(
      "water:\n  depth_m: 20\n  sound_speed_equation: mackenzie\n  ctd:\n"
      "    - {depth_m: 0, temperature_c: 16, salinity_psu: 36}\n" +
          beacons,
      "ctd_mackenzie.yaml");
  EXPECT_DOUBLE_EQ(mackenzie.water.sound_speed.speed_mps[0],
                   mackenzie_sound_speed_mps(16.0, 36.0, 0.0));
}

TEST(ScenarioValidation, ACtdFileNextToTheScenarioIsReadAsTheInlineCastIs) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("lblcheck_ctd_file_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream csv(dir / "cast.csv");
    csv << "# CTD cast, harbour\ndepth_m,temperature_c,salinity_psu,oxygen\n1,16,36,7.1\n"
           "15,11,36.5,6.9\n";
  }
  const std::string beacons = "beacons: [{id: B1, x_m: 0, y_m: 0, z_m: 10}]\n";
  const Scenario from_file = parse_scenario("water: {depth_m: 20, ctd_file: cast.csv}\n" + beacons,
                                            (dir / "site.yaml").string());
  const Scenario inline_cast = parse_scenario(
      "water:\n  depth_m: 20\n  ctd:\n    - {depth_m: 1, temperature_c: 16, salinity_psu: 36}\n"
      "    - {depth_m: 15, temperature_c: 11, salinity_psu: 36.5}\n" +
          beacons,
      "inline.yaml");
  EXPECT_EQ(from_file.water.sound_speed.depth_m, inline_cast.water.sound_speed.depth_m);
  EXPECT_EQ(from_file.water.sound_speed.speed_mps, inline_cast.water.sound_speed.speed_mps);
  {
    std::ofstream csv(dir / "bad.csv");
    csv << "depth_m,temperature_c,salinity_psu\n1,16,36\n2,nan,36\n";
  }
  try {
    parse_scenario("water: {depth_m: 20, ctd_file: bad.csv}\n" + beacons,
                   (dir / "site.yaml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (dir / "bad.csv").string() + ":3") << e.what();
    EXPECT_EQ(e.field(), "temperature_c");
  }
  {
    std::ofstream csv(dir / "no_salinity.csv");
    csv << "depth_m,temperature_c\n1,16\n";
  }
  EXPECT_THROW(parse_scenario("water: {depth_m: 20, ctd_file: no_salinity.csv}\n" + beacons,
                              (dir / "site.yaml").string()),
               InputError);
  EXPECT_THROW(parse_scenario("water: {depth_m: 20, ctd_file: missing.csv}\n" + beacons,
                              (dir / "site.yaml").string()),
               InputError);
  std::filesystem::remove_all(dir);
}

TEST(ScenarioValidation, ProfileAndEstimatorOptionsAreRead) {
  const Scenario s = parse_scenario(
      "water:\n  depth_m: 20\n  sound_speed_profile:\n    - {depth_m: 0, speed_mps: 1500}\n"
      "    - {depth_m: 25, speed_mps: 1480}\n"
      "beacons: [{id: 7, x_m: 0, y_m: 0, z_m: 20}]\n"
      "estimator:\n  spec: tcp://127.0.0.1:4000\n  options: {gain: 0.5, mode: fast, n: 3}\n",
      "profile.yaml");
  EXPECT_FALSE(s.water.sound_speed.is_constant());
  EXPECT_DOUBLE_EQ(s.water.sound_speed.at(10.0), 1492.0);
  EXPECT_EQ(s.beacons[0].id, "7");
  EXPECT_EQ(s.estimator.spec, "tcp://127.0.0.1:4000");
  EXPECT_EQ(s.estimator.options.at("gain"), "0.5");
  EXPECT_EQ(s.estimator.options.at("mode"), "fast");
  EXPECT_EQ(s.estimator.options.size(), 3u);
}

}  // namespace
}  // namespace lblcheck
