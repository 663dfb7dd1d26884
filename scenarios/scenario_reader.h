// Readers for each section of a scenario file: structure and types only
// (unknown keys, missing fields, wrong types, NaN). Cross-field checks (a
// beacon below the bottom) are in scenario_validate.h, so that scenarios built
// in code get them too. Internal to scenarios/.
#pragma once

#include "core/seawater_sound_speed.h"
#include "scenarios/scenario.h"
#include "scenarios/yaml_reader.h"

namespace lblcheck::scenario_reader {

// A CTD cast given instead of a profile; its speeds need the site's latitude
// (the pressure at depth), known once the origin is read.
struct CtdCast {
  std::vector<CtdSample> samples;  // empty: no cast (or one still in `file`)
  SoundSpeedEquation equation = SoundSpeedEquation::kUnesco;
  std::string file;  // ctd_file, as written (relative to the scenario file's folder)
};

// water: {depth_m, sound_speed_mps | sound_speed_profile | ctd | ctd_file
// (with an optional sound_speed_equation: unesco | mackenzie)}, plus the top-level
// surface_reflection and bottom_reflection, read by the caller. A cast goes
// to `cast`, checked sample by sample against the equation's range.
Waveguide read_water(YamlReader& reader, const LocatedNode& at, CtdCast& cast);
// origin: {lat_deg, lon_deg}
std::optional<LatLon> read_origin(YamlReader& reader, const LocatedNode& at);
// `lat_key` and `lon_key` of a mapping, both or neither (nullopt).
std::optional<LatLon> read_lat_lon(YamlReader& reader, const YamlReader::Fields& fields,
                                   const LocatedNode& parent, std::string_view lat_key,
                                   std::string_view lon_key);
struct BeaconList {
  std::vector<Beacon> beacons;                 // x, y of surveyed beacons still unset
  std::vector<std::optional<LatLon>> lat_lon;  // Scenario::beacons_lat_lon
  std::vector<ClockError> clocks;              // RangingSpec::beacon_clocks
};
// `{offset_s, drift_ppm, synchronised_at_s}`, each optional.
ClockError read_clock(YamlReader& reader, const LocatedNode& at);
// `{mode: two_way | one_way, vehicle_clock: {...}}`; the beacons' clocks are theirs.
RangingSpec read_ranging(YamlReader& reader, const LocatedNode& at);
// Each beacon in x_m/y_m or lat_deg/lon_deg (the latter only `has_origin`).
BeaconList read_beacons(YamlReader& reader, const LocatedNode& at, bool has_origin);
ToneBurst read_signal(YamlReader& reader, const LocatedNode& at);
ReceiverGrid read_receiver_grid(YamlReader& reader, const LocatedNode& at);
std::vector<double> read_number_list(YamlReader& reader, const LocatedNode& at);
GrtParams read_grt(YamlReader& reader, const LocatedNode& at);
// Each corner in x/y or lat/lon (the latter only `has_origin`).
MissionSpec read_mission(YamlReader& reader, const LocatedNode& at, bool has_origin);
EstimatorSpec read_estimator(YamlReader& reader, const LocatedNode& at);
std::vector<PingRecord> read_pings(YamlReader& reader, const LocatedNode& at);

}  // namespace lblcheck::scenario_reader
