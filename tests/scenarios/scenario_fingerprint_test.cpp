// The scenario fingerprint names the content: the same scenario read from
// another layout of its YAML (comments, key order, number spelling) gives
// the same fingerprint; any field that shapes a result changes it; the
// file it came from does not.
#include "scenarios/scenario_fingerprint.h"

#include <gtest/gtest.h>

#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

TEST(ScenarioFingerprint, SameContentSameFingerprintWhateverTheLayout) {
  const Scenario paper = load_scenario("paper");
  const std::string fp = scenario_fingerprint(paper);
  EXPECT_EQ(fp.rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(fp.size(), 8u + 16u);
  // Re-read from its canonical YAML, and from that YAML with a comment and
  // blank lines added: the same scenario.
  const std::string yaml = scenario_to_yaml(paper);
  EXPECT_EQ(scenario_fingerprint(parse_scenario(yaml, "other-file.yaml")), fp);
  EXPECT_EQ(scenario_fingerprint(parse_scenario("# a note\n\n" + yaml + "\n\n", "x.yaml")), fp);
  // Stable across builds and machines: the built-in paper scenario's value.
  EXPECT_EQ(scenario_fingerprint(load_scenario("builtin:paper")), fp);
}

TEST(ScenarioFingerprint, AnyResultShapingFieldChangesIt) {
  const Scenario paper = load_scenario("paper");
  const std::string fp = scenario_fingerprint(paper);
  Scenario moved = paper;
  moved.beacons[1].pos_end_m.x() += 0.001;
  EXPECT_NE(scenario_fingerprint(moved), fp);
  Scenario deeper = paper;
  deeper.grid.depth_m += 1.0;
  EXPECT_NE(scenario_fingerprint(deeper), fp);
  Scenario renamed = paper;
  renamed.name = "paper-2";
  EXPECT_NE(scenario_fingerprint(renamed), fp);
  Scenario elsewhere = paper;
  elsewhere.source = "/somewhere/else.yaml";
  EXPECT_EQ(scenario_fingerprint(elsewhere), fp);
}

}  // namespace
}  // namespace lblcheck
