// The physical world of a scenario: water column, beacons, emitted signal.
#include <algorithm>

#include "scenarios/scenario_reader.h"

namespace lblcheck::scenario_reader {

Waveguide read_water(YamlReader& reader, const LocatedNode& at) {
  const auto fields = reader.mapping(at, {"depth_m", "sound_speed_mps", "sound_speed_profile"});
  Waveguide water;
  water.depth_m = reader.number(reader.require(fields, at, "depth_m", "depth_m: 20"));
  const LocatedNode* constant = YamlReader::find(fields, "sound_speed_mps");
  const LocatedNode* profile = YamlReader::find(fields, "sound_speed_profile");
  if (constant != nullptr && profile != nullptr) {
    reader.fail(*profile,
                "give either sound_speed_mps (constant) or sound_speed_profile, not both");
  }
  if (constant != nullptr) {
    water.sound_speed.depth_m = {0.0};
    water.sound_speed.speed_mps = {reader.number(*constant)};
    return water;
  }
  if (profile == nullptr) {
    LocatedNode missing = at;
    missing.path = at.path + ".sound_speed_mps";
    reader.fail(missing,
                "missing the sound speed in 'water'; add 'sound_speed_mps: 1535' or a "
                "'sound_speed_profile' list of {depth_m, speed_mps}");
  }
  const auto samples = reader.sequence(*profile);
  if (samples.size() < 2) {
    reader.fail(*profile,
                "a profile needs at least 2 samples (surface and bottom); for a constant speed "
                "write sound_speed_mps instead");
  }
  water.sound_speed.depth_m.clear();
  water.sound_speed.speed_mps.clear();
  for (const auto& sample : samples) {
    const auto entry = reader.mapping(sample, {"depth_m", "speed_mps"});
    water.sound_speed.depth_m.push_back(
        reader.number(reader.require(entry, sample, "depth_m", "depth_m: 0")));
    water.sound_speed.speed_mps.push_back(
        reader.number(reader.require(entry, sample, "speed_mps", "speed_mps: 1500")));
  }
  return water;
}

std::optional<LatLon> read_lat_lon(YamlReader& reader, const YamlReader::Fields& fields,
                                   const LocatedNode& parent, std::string_view lat_key,
                                   std::string_view lon_key) {
  const LocatedNode* lat = YamlReader::find(fields, lat_key);
  const LocatedNode* lon = YamlReader::find(fields, lon_key);
  if (lat == nullptr && lon == nullptr) {
    return std::nullopt;
  }
  LatLon p;
  p.lat_deg = reader.number(
      lat != nullptr ? *lat
                     : reader.require(fields, parent, lat_key, std::string(lat_key) + ": 43.25"));
  p.lon_deg = reader.number(
      lon != nullptr ? *lon
                     : reader.require(fields, parent, lon_key, std::string(lon_key) + ": 5.37"));
  return p;
}

std::optional<LatLon> read_origin(YamlReader& reader, const LocatedNode& at) {
  const auto fields = reader.mapping(at, {"lat_deg", "lon_deg"});
  reader.require(fields, at, "lat_deg", "lat_deg: 43.25");
  return read_lat_lon(reader, fields, at, "lat_deg", "lon_deg");
}

BeaconList read_beacons(YamlReader& reader, const LocatedNode& at, bool has_origin) {
  BeaconList list;
  for (const auto& element : reader.sequence(at)) {
    const auto fields = reader.mapping(element, {"id", "x_m", "y_m", "lat_deg", "lon_deg", "z_m"});
    Beacon beacon;
    beacon.id = reader.text(reader.require(fields, element, "id", "id: B1"));
    const LocatedNode* x = YamlReader::find(fields, "x_m");
    const LocatedNode* y = YamlReader::find(fields, "y_m");
    std::optional<LatLon> surveyed = read_lat_lon(reader, fields, element, "lat_deg", "lon_deg");
    if (surveyed && (x != nullptr || y != nullptr)) {
      reader.fail(x != nullptr ? *x : *y,
                  "give the beacon either x_m/y_m (local frame) or lat_deg/lon_deg (WGS-84), "
                  "not both");
    }
    if (surveyed && !has_origin) {
      reader.fail(*YamlReader::find(fields, "lat_deg"),
                  "a beacon in latitude/longitude needs the local frame's origin: add "
                  "'origin: {lat_deg: ..., lon_deg: ...}' at the top level");
    }
    if (!surveyed) {
      beacon.pos_end_m.x() = reader.number(reader.require(
          fields, element, "x_m", "x_m: 0 (or lat_deg and lon_deg, with an origin)"));
      beacon.pos_end_m.y() = reader.number(reader.require(fields, element, "y_m", "y_m: 0"));
    }
    beacon.pos_end_m.z() = reader.number(reader.require(fields, element, "z_m", "z_m: 10"));
    list.beacons.push_back(std::move(beacon));
    list.lat_lon.push_back(surveyed);
  }
  if (std::none_of(list.lat_lon.begin(), list.lat_lon.end(),
                   [](const std::optional<LatLon>& p) { return p.has_value(); })) {
    list.lat_lon.clear();  // all local: nothing surveyed to remember
  }
  return list;
}

ToneBurst read_signal(YamlReader& reader, const LocatedNode& at) {
  const auto fields =
      reader.mapping(at, {"frequency_hz", "duration_s", "ramp_cycles", "sample_rate_hz",
                          "source_level", "receiver_sensitivity"});
  ToneBurst signal;
  reader.optional_number(fields, "frequency_hz", signal.frequency_hz);
  reader.optional_number(fields, "duration_s", signal.duration_s);
  reader.optional_integer(fields, "ramp_cycles", signal.ramp_cycles);
  reader.optional_number(fields, "sample_rate_hz", signal.sample_rate_hz);
  reader.optional_number(fields, "source_level", signal.source_level);
  reader.optional_number(fields, "receiver_sensitivity", signal.receiver_sensitivity);
  return signal;
}

}  // namespace lblcheck::scenario_reader
