// Readers for each section of a scenario file: structure and types only
// (unknown keys, missing fields, wrong types, NaN). Cross-field checks (a
// beacon below the bottom) are in scenario_validate.h, so that scenarios built
// in code get them too. Internal to scenarios/.
#pragma once

#include "scenarios/scenario.h"
#include "scenarios/yaml_reader.h"

namespace lblcheck::scenario_reader {

// water: {depth_m, sound_speed_mps | sound_speed_profile}, plus the top-level
// surface_reflection and bottom_reflection, read by the caller.
Waveguide read_water(YamlReader& reader, const LocatedNode& at);
std::vector<Beacon> read_beacons(YamlReader& reader, const LocatedNode& at);
ToneBurst read_signal(YamlReader& reader, const LocatedNode& at);
ReceiverGrid read_receiver_grid(YamlReader& reader, const LocatedNode& at);
std::vector<double> read_number_list(YamlReader& reader, const LocatedNode& at);
GrtParams read_grt(YamlReader& reader, const LocatedNode& at);
MissionSpec read_mission(YamlReader& reader, const LocatedNode& at);
EstimatorSpec read_estimator(YamlReader& reader, const LocatedNode& at);
std::vector<PingRecord> read_pings(YamlReader& reader, const LocatedNode& at);

}  // namespace lblcheck::scenario_reader
