// The physical world of a scenario: water column, beacons, emitted signal.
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

std::vector<Beacon> read_beacons(YamlReader& reader, const LocatedNode& at) {
  std::vector<Beacon> beacons;
  for (const auto& element : reader.sequence(at)) {
    const auto fields = reader.mapping(element, {"id", "x_m", "y_m", "z_m"});
    Beacon beacon;
    beacon.id = reader.text(reader.require(fields, element, "id", "id: B1"));
    beacon.pos_end_m.x() = reader.number(reader.require(fields, element, "x_m", "x_m: 0"));
    beacon.pos_end_m.y() = reader.number(reader.require(fields, element, "y_m", "y_m: 0"));
    beacon.pos_end_m.z() = reader.number(reader.require(fields, element, "z_m", "z_m: 10"));
    beacons.push_back(std::move(beacon));
  }
  return beacons;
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
