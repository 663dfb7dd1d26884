// What a scenario runs: the mission, the estimator under test, recorded pings.
#include "scenarios/scenario_reader.h"

namespace lblcheck::scenario_reader {

namespace {

// "x0_m": appended piecewise, as `"x" + n + "_m"` trips a false GCC 12
// -Wrestrict warning.
std::string corner_key(const char* head, int k, const char* tail) {
  std::string key = head;
  key += static_cast<char>('0' + k);
  key += tail;
  return key;
}

// Corner k of the mission area: x{k}_m/y{k}_m or lat{k}_deg/lon{k}_deg.
void read_corner(YamlReader& reader, const YamlReader::Fields& fields, const LocatedNode& at, int k,
                 bool has_origin, double& x_m, double& y_m, std::optional<LatLon>& surveyed) {
  const std::string lat_key = corner_key("lat", k, "_deg");
  const std::string x_key = corner_key("x", k, "_m"), y_key = corner_key("y", k, "_m");
  surveyed = read_lat_lon(reader, fields, at, lat_key, corner_key("lon", k, "_deg"));
  if (!surveyed) {
    reader.optional_number(fields, x_key, x_m);
    reader.optional_number(fields, y_key, y_m);
    return;
  }
  for (const std::string* key : {&x_key, &y_key}) {
    if (const LocatedNode* local = YamlReader::find(fields, *key)) {
      reader.fail(*local, "give a mission corner either x_m/y_m or lat_deg/lon_deg, not both");
    }
  }
  if (!has_origin) {
    reader.fail(*YamlReader::find(fields, lat_key),
                "a mission corner in latitude/longitude needs the local frame's origin: add "
                "'origin: {lat_deg: ..., lon_deg: ...}' at the top level");
  }
}

}  // namespace

MissionSpec read_mission(YamlReader& reader, const LocatedNode& at, bool has_origin) {
  const auto fields = reader.mapping(
      at, {"x0_m", "y0_m", "x1_m", "y1_m", "lat0_deg", "lon0_deg", "lat1_deg", "lon1_deg",
           "lane_spacing_m", "speed_mps", "depth_m", "ping_interval_s", "max_turn_rate_dps",
           "max_speed_mps", "current_east_mps", "current_north_mps", "lever_arm_m"});
  MissionSpec mission;
  read_corner(reader, fields, at, 0, has_origin, mission.x0_m, mission.y0_m,
              mission.corner0_lat_lon);
  read_corner(reader, fields, at, 1, has_origin, mission.x1_m, mission.y1_m,
              mission.corner1_lat_lon);
  reader.optional_number(fields, "lane_spacing_m", mission.lane_spacing_m);
  reader.optional_number(fields, "speed_mps", mission.speed_mps);
  reader.optional_number(fields, "depth_m", mission.depth_m);
  reader.optional_number(fields, "ping_interval_s", mission.ping_interval_s);
  reader.optional_number(fields, "max_turn_rate_dps", mission.max_turn_rate_dps);
  reader.optional_number(fields, "max_speed_mps", mission.max_speed_mps);
  reader.optional_number(fields, "current_east_mps", mission.current_east_mps);
  reader.optional_number(fields, "current_north_mps", mission.current_north_mps);
  if (const LocatedNode* arm = YamlReader::find(fields, "lever_arm_m")) {
    mission.lever_arm_frd_m = reader.vec3(*arm);
  }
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
    const auto fields = reader.mapping(
        element, {"t_s", "twtt_s", "depth_m", "prior_m", "true_m", "velocity_mps", "note"});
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
    if (const LocatedNode* velocity = YamlReader::find(fields, "velocity_mps")) {
      ping.velocity_end_mps = reader.vec3(*velocity);
    }
    reader.optional_text(fields, "note", ping.note);
    pings.push_back(std::move(ping));
  }
  return pings;
}

}  // namespace lblcheck::scenario_reader
