// parse_scenario: YAML text -> validated Scenario. The document's structure
// is read section by section (scenario_reader.h), then checked as a whole
// (scenario_validate.h) with the field positions recorded while reading.
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "core/errors.h"
#include "scenarios/ctd_file.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_reader.h"
#include "scenarios/scenario_validate.h"
#include "scenarios/yaml_document.h"

namespace lblcheck {
namespace {

Scenario read_document(YamlReader& reader, const LocatedNode& root,
                       const std::string& source_name) {
  using namespace scenario_reader;
  const auto fields =
      reader.mapping(root, {"name", "water", "surface_reflection", "bottom_reflection", "origin",
                            "beacons", "turnaround_s", "signal", "receiver_grid", "trigger_levels",
                            "max_bounces", "grt", "mission", "estimator", "pings", "ranging"});
  Scenario s;
  reader.optional_text(fields, "name", s.name);
  CtdCast cast;
  s.water = read_water(
      reader, reader.require(fields, root, "water", "water: {depth_m: 20, sound_speed_mps: 1535}"),
      cast);
  reader.optional_number(fields, "surface_reflection", s.water.surface_reflection);
  reader.optional_number(fields, "bottom_reflection", s.water.bottom_reflection);
  if (const LocatedNode* at = YamlReader::find(fields, "origin")) {
    s.origin = read_origin(reader, *at);
  }
  if (!cast.file.empty()) {
    // Relative to the scenario file's folder (the working folder for text
    // that came from no file).
    std::filesystem::path file = cast.file;
    if (file.is_relative()) file = std::filesystem::path(source_name).parent_path() / file;
    cast.samples = read_ctd_file(file, cast.equation);
  }
  if (!cast.samples.empty()) {
    // Pressure at depth depends on the latitude: the origin's, else 45 deg.
    s.water.sound_speed = profile_from_ctd(cast.samples, cast.equation,
                                           s.origin ? s.origin->lat_deg : 45.0, s.water.depth_m);
  }
  BeaconList beacons = read_beacons(
      reader,
      reader.require(fields, root, "beacons", "beacons: [{id: B1, x_m: 0, y_m: 0, z_m: 10}, ...]"),
      s.origin.has_value());
  s.beacons = std::move(beacons.beacons);
  s.beacons_lat_lon = std::move(beacons.lat_lon);
  reader.optional_number(fields, "turnaround_s", s.turnaround_s);
  if (const LocatedNode* at = YamlReader::find(fields, "ranging")) {
    s.ranging = read_ranging(reader, *at);
  }
  s.ranging.beacon_clocks = std::move(beacons.clocks);
  if (const LocatedNode* at = YamlReader::find(fields, "signal")) {
    s.signal = read_signal(reader, *at);
  }
  if (const LocatedNode* at = YamlReader::find(fields, "receiver_grid")) {
    s.grid = read_receiver_grid(reader, *at);
  }
  if (const LocatedNode* at = YamlReader::find(fields, "trigger_levels")) {
    s.trigger_levels = read_number_list(reader, *at);
  }
  reader.optional_integer(fields, "max_bounces", s.max_bounces);
  if (const LocatedNode* at = YamlReader::find(fields, "grt")) {
    s.grt = read_grt(reader, *at);
  }
  if (const LocatedNode* at = YamlReader::find(fields, "mission")) {
    s.mission = read_mission(reader, *at, s.origin.has_value());
  }
  if (const LocatedNode* at = YamlReader::find(fields, "estimator")) {
    s.estimator = read_estimator(reader, *at);
  }
  if (const LocatedNode* at = YamlReader::find(fields, "pings")) {
    s.pings = read_pings(reader, *at);
  }
  place_surveyed_positions(s);
  return s;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node document = load_single_yaml_document(yaml_text, source_name);
  if (document.IsNull()) {
    throw InputError(source_name, "",
                     "the scenario is empty; it needs at least 'water:' and 'beacons:' (see "
                     "docs/scenario-format.md, or 'lblcheck scenario show --scenario paper')");
  }
  FieldLocations locations(source_name);
  YamlReader reader(locations);
  const YAML::Mark mark = document.Mark();
  Scenario scenario;
  try {
    scenario =
        read_document(reader, LocatedNode{document, "", mark.line, mark.column}, source_name);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own refusals while walking the tree (an alias it cannot
    // resolve, say) are still the input's fault.
    throw InputError(yaml_location(source_name, e.mark), "", "unreadable YAML: " + e.msg);
  }
  scenario.source = source_name;
  validate_scenario(scenario, locations);
  return scenario;
}

}  // namespace lblcheck
