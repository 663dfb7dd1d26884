// scenario_to_yaml writes a scenario that parse_scenario reads back exactly,
// field by field: doubles to the last bit, NaN replies as null, awkward text
// (ids like "null" or "10", notes with quotes and newlines) as text.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "scenarios/scenario.h"
#include "tests/scenarios/scenario_compare.h"

namespace lblcheck {
namespace {

TEST(ScenarioRoundTrip, PaperSurvivesFieldByField) {
  const Scenario paper = load_scenario("paper");
  const std::string yaml = scenario_to_yaml(paper);
  const Scenario back = parse_scenario(yaml, "written.yaml");
  EXPECT_EQ(testing::scenario_differences(paper, back), "") << yaml;
  // Written once more, the text is stable (nothing drifts on re-saving).
  EXPECT_EQ(scenario_to_yaml(back), yaml);
}

TEST(ScenarioRoundTrip, WritesShortNumbersAndNullForNoReply) {
  Scenario s = load_scenario("paper");
  PingRecord ping;
  ping.twtt_s = {0.1, std::nan(""), std::numeric_limits<double>::infinity(), 0.1 + 0.2};
  ping.depth_m = 10.0;
  s.pings.push_back(ping);
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("twtt_s: [0.1, ~, .inf, 0.30000000000000004]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("trigger_levels: [0.005, 0.01, 0.013]"), std::string::npos) << yaml;
  EXPECT_EQ(testing::scenario_differences(s, parse_scenario(yaml, "w.yaml")), "");
}

TEST(ScenarioRoundTrip, TranspondersAndOneWayClocksSurvive) {
  Scenario s = load_scenario("paper");
  s.beacons[1].turnaround_s = 0.0125;
  s.beacons[3].turnaround_s = 0.0;  // its own, though equal to the default
  s.beacons[2].reply_channel = 7;
  s.ranging.one_way = true;
  s.ranging.vehicle_clock = {1.5e-4, -0.02, 100.0};
  s.ranging.beacon_clocks.assign(s.beacons.size(), ClockError{});
  s.ranging.beacon_clocks[0] = {-3e-5, 0.25, 0.0};
  const std::string yaml = scenario_to_yaml(s);
  const Scenario back = parse_scenario(yaml, "w.yaml");
  EXPECT_EQ(testing::scenario_differences(s, back), "") << yaml;
  EXPECT_NE(yaml.find("turnaround_s: 0.0125"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("one_way"), std::string::npos) << yaml;
  // Two-way scenarios are written as they always were: no ranging section.
  EXPECT_EQ(scenario_to_yaml(load_scenario("paper")).find("ranging"), std::string::npos);
}

const std::vector<std::string> kAwkwardText = {"B1",
                                               "null",
                                               "~",
                                               "true",
                                               "10",
                                               "1e3",
                                               "a: b",
                                               "# hash",
                                               "quote\"in",
                                               "back\\slash",
                                               " lead",
                                               "trail ",
                                               "[x]",
                                               "{y}",
                                               "-",
                                               "new\nline",
                                               "tab\there",
                                               "\xc3\xa9t\xc3\xa9",
                                               "'single'",
                                               "*alias",
                                               "&anchor",
                                               "!tag",
                                               "%",
                                               "@at",
                                               ".nan",
                                               "-.inf",
                                               "0x10",
                                               "yes",
                                               "builtin:paper-like"};

// A double in [0, 1) with all 53 bits random, so that printing must keep
// every digit to read back the same value.
double unit() {
  const auto bits = *rc::gen::arbitrary<uint64_t>();
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}
std::string awkward() {
  return *rc::gen::elementOf(kAwkwardText);
}
std::string any_text() {
  return *rc::gen::oneOf(rc::gen::elementOf(kAwkwardText),
                         rc::gen::container<std::string>(rc::gen::inRange<char>(32, 127)));
}
Vec3 any_position() {
  return Vec3((unit() - 0.5) * 1e6, (unit() - 0.5) * 1e7, unit() * 100);
}

Waveguide random_water() {
  Waveguide w;
  w.depth_m = 1.0 + 999.0 * unit();
  if (*rc::gen::arbitrary<bool>()) {
    const int n = *rc::gen::inRange(2, 6);
    w.sound_speed.depth_m.clear();
    w.sound_speed.speed_mps.clear();
    for (int i = 0; i < n; ++i) {
      const double z = i + 1 < n ? w.depth_m * i / (n - 1) : w.depth_m * (1.0 + unit());
      w.sound_speed.depth_m.push_back(z);
      w.sound_speed.speed_mps.push_back(1400.0 + 200.0 * unit());
    }
  } else {
    w.sound_speed.depth_m = {0.0};
    w.sound_speed.speed_mps = {1400.0 + 200.0 * unit()};
  }
  w.surface_reflection = 2.0 * unit() - 1.0;
  w.bottom_reflection = 2.0 * unit() - 1.0;
  return w;
}

ToneBurst random_signal() {
  ToneBurst t;
  t.frequency_hz = 1000.0 + 50000.0 * unit();
  t.ramp_cycles = *rc::gen::inRange(0, 6);
  t.duration_s = 2.0 * t.ramp_cycles / t.frequency_hz + 1e-3 + 0.1 * unit();
  t.sample_rate_hz = 2.0 * t.frequency_hz * (1.0 + unit()) + 1.0;
  t.source_level = 0.1 + unit();
  t.receiver_sensitivity = 0.1 + unit();
  return t;
}

void randomise_model(Scenario& s) {
  s.grid.x0_m = (unit() - 0.5) * 1000.0;
  s.grid.x1_m = s.grid.x0_m + 1000.0 * unit();
  s.grid.y0_m = (unit() - 0.5) * 1000.0;
  s.grid.y1_m = s.grid.y0_m + 1000.0 * unit();
  s.grid.nx = *rc::gen::inRange(1, 50);
  s.grid.ny = *rc::gen::inRange(1, 50);
  s.grid.depth_m = s.water.depth_m * unit();
  s.grid.cell_centred = *rc::gen::arbitrary<bool>();
  s.trigger_levels.resize(*rc::gen::inRange(1, 5));
  for (double& level : s.trigger_levels) {
    level = 1e-4 + unit();
  }
  s.max_bounces = *rc::gen::inRange(0, 1001);
  s.grt.c_weight = 0.01 + unit();
  s.grt.a_per_rad2 = 1.0 + 1e4 * unit();
  s.grt.ray_spacing_deg = 89.0 * unit();
  s.grt.fan = *rc::gen::element<std::string>("uniform", "equal-solid-angle");
  s.grt.min_amplitude_fraction = 0.99 * unit();
}

MissionSpec random_mission(double water_depth_m) {
  MissionSpec m;
  m.x0_m = (unit() - 0.5) * 1000.0;
  m.x1_m = m.x0_m + 100.0 * unit();
  m.y0_m = (unit() - 0.5) * 1000.0;
  m.y1_m = m.y0_m + 100.0 * unit();
  m.lane_spacing_m = 0.1 + 10.0 * unit();
  m.speed_mps = 0.1 + unit();
  m.max_speed_mps = m.speed_mps + unit();
  m.depth_m = water_depth_m * unit();
  m.ping_interval_s = 0.1 + 5.0 * unit();
  m.max_turn_rate_dps = 0.1 + 30.0 * unit();
  return m;
}

PingRecord random_ping(size_t beacons) {
  PingRecord p;
  p.t_s = (unit() - 0.5) * 1e5;
  for (size_t i = 0; i < beacons; ++i) {
    switch (*rc::gen::inRange(0, 5)) {
      case 0:
        p.twtt_s.push_back(std::nan(""));
        break;
      case 1:
        p.twtt_s.push_back(*rc::gen::element(std::numeric_limits<double>::infinity(),
                                             -std::numeric_limits<double>::infinity()));
        break;
      case 2:
        p.twtt_s.push_back(-unit());  // bad input kept for estimator tests
        break;
      default:
        p.twtt_s.push_back(unit());
    }
  }
  if (*rc::gen::arbitrary<bool>()) {
    p.depth_m = unit() * 100.0;
  }
  if (*rc::gen::arbitrary<bool>()) {
    p.prior_pos_end_m = any_position();
  }
  if (*rc::gen::arbitrary<bool>()) {
    p.true_pos_end_m = any_position();
  }
  p.note = any_text();
  return p;
}

// A valid scenario with every field drawn at random.
Scenario random_scenario() {
  Scenario s;
  s.name = any_text();
  s.water = random_water();
  const int beacons = *rc::gen::inRange(1, 9);
  for (int i = 0; i < beacons; ++i) {
    Vec3 pos((unit() - 0.5) * 1e6, (unit() - 0.5) * 1e7, s.water.depth_m * unit());
    s.beacons.push_back(Beacon{i == 0 ? awkward() : "beacon-" + std::to_string(i), pos});
  }
  s.turnaround_s = 0.1 * unit();
  s.signal = random_signal();
  randomise_model(s);
  if (*rc::gen::arbitrary<bool>()) {
    s.mission = random_mission(s.water.depth_m);
  }
  s.estimator.spec = *rc::gen::element<std::string>("", "builtin:reference", "exec:./est --x \"y\"",
                                                    "tcp://127.0.0.1:4000");
  const int options = *rc::gen::inRange(0, 4);
  for (int i = 0; i < options; ++i) {
    s.estimator.options[awkward()] = any_text();
  }
  const int pings = *rc::gen::inRange(0, 4);
  for (int i = 0; i < pings; ++i) {
    s.pings.push_back(random_ping(s.beacons.size()));
  }
  return s;
}

RC_GTEST_PROP(ScenarioRoundTrip, AnyValidScenarioSurvivesFieldByField, ()) {
  const Scenario s = random_scenario();
  validate_scenario(s);  // the generator makes valid scenarios only
  const std::string yaml = scenario_to_yaml(s);
  Scenario back;
  try {
    back = parse_scenario(yaml, "written.yaml");
  } catch (const InputError& e) {
    RC_FAIL(std::string(e.what()) + "\n" + yaml);
  }
  const std::string differences = testing::scenario_differences(s, back);
  RC_ASSERT(differences == "");
}

}  // namespace
}  // namespace lblcheck
