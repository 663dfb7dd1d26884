// What a scenario runs: the mission, the estimator under test, recorded pings.
#include "scenarios/scenario_reader.h"

namespace lblcheck::scenario_reader {

MissionSpec read_mission(YamlReader& reader, const LocatedNode& at) {
  const auto fields =
      reader.mapping(at, {"x0_m", "y0_m", "x1_m", "y1_m", "lane_spacing_m", "speed_mps", "depth_m",
                          "ping_interval_s", "max_turn_rate_dps", "max_speed_mps",
                          "current_east_mps", "current_north_mps"});
  MissionSpec mission;
  reader.optional_number(fields, "x0_m", mission.x0_m);
  reader.optional_number(fields, "y0_m", mission.y0_m);
  reader.optional_number(fields, "x1_m", mission.x1_m);
  reader.optional_number(fields, "y1_m", mission.y1_m);
  reader.optional_number(fields, "lane_spacing_m", mission.lane_spacing_m);
  reader.optional_number(fields, "speed_mps", mission.speed_mps);
  reader.optional_number(fields, "depth_m", mission.depth_m);
  reader.optional_number(fields, "ping_interval_s", mission.ping_interval_s);
  reader.optional_number(fields, "max_turn_rate_dps", mission.max_turn_rate_dps);
  reader.optional_number(fields, "max_speed_mps", mission.max_speed_mps);
  reader.optional_number(fields, "current_east_mps", mission.current_east_mps);
  reader.optional_number(fields, "current_north_mps", mission.current_north_mps);
  return mission;
}

EstimatorSpec read_estimator(YamlReader& reader, const LocatedNode& at) {
  const auto fields = reader.mapping(at, {"spec", "options"});
  EstimatorSpec estimator;
  reader.optional_text(fields, "spec", estimator.spec);
  if (const LocatedNode* options = YamlReader::find(fields, "options")) {
    if (!options->node.IsMap()) {
      reader.fail(*options, "expected a mapping of 'key: value' options, got " +
                                describe_node(options->node));
    }
    for (auto it = options->node.begin(); it != options->node.end(); ++it) {
      const YAML::Mark mark = it->first.Mark();
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
      const LocatedNode key_at{it->first, options->path + "." + key, mark.line, mark.column};
      if (key.empty()) {
        reader.fail(key_at, "an option name must be plain text, got " + describe_node(it->first));
      }
      if (estimator.options.count(key) != 0) {
        reader.fail(key_at, "option '" + key + "' appears twice; keep one of them");
      }
      estimator.options[key] =
          reader.text(LocatedNode{it->second, key_at.path, mark.line, mark.column});
    }
  }
  return estimator;
}

std::vector<PingRecord> read_pings(YamlReader& reader, const LocatedNode& at) {
  std::vector<PingRecord> pings;
  for (const auto& element : reader.sequence(at)) {
    const auto fields =
        reader.mapping(element, {"t_s", "twtt_s", "depth_m", "prior_m", "true_m", "note"});
    PingRecord ping;
    reader.optional_number(fields, "t_s", ping.t_s);
    const LocatedNode& twtt = reader.require(fields, element, "twtt_s", "twtt_s: [0.1, null]");
    for (const auto& reply : reader.sequence(twtt)) {
      ping.twtt_s.push_back(reader.reply_time(reply));
    }
    if (const LocatedNode* depth = YamlReader::find(fields, "depth_m")) {
      ping.depth_m = reader.number(*depth);
    }
    if (const LocatedNode* prior = YamlReader::find(fields, "prior_m")) {
      ping.prior_pos_end_m = reader.vec3(*prior);
    }
    if (const LocatedNode* truth = YamlReader::find(fields, "true_m")) {
      ping.true_pos_end_m = reader.vec3(*truth);
    }
    reader.optional_text(fields, "note", ping.note);
    pings.push_back(std::move(ping));
  }
  return pings;
}

}  // namespace lblcheck::scenario_reader
