// The physical world of a scenario: water column, beacons, emitted signal.
#include <algorithm>

#include "scenarios/scenario_reader.h"

namespace lblcheck::scenario_reader {

namespace {

// The latitude the cast's range check assumes before the origin is known:
// the pressure at a depth changes by under 0.3 % between the equator and 45.
constexpr double kCheckLatitudeDeg = 45.0;

SoundSpeedEquation read_equation(YamlReader& reader, const YamlReader::Fields& fields) {
  const LocatedNode* at = YamlReader::find(fields, "sound_speed_equation");
  if (at == nullptr) return SoundSpeedEquation::kUnesco;
  const std::string name = reader.text(*at);
  if (name == "unesco") return SoundSpeedEquation::kUnesco;
  if (name == "mackenzie") return SoundSpeedEquation::kMackenzie;
  reader.fail(*at, "unknown sound_speed_equation '" + name +
                       "'; use unesco (Chen-Millero, Wong-Zhu ITS-90) or mackenzie");
}

void read_ctd(YamlReader& reader, const LocatedNode& at, CtdCast& cast) {
  const auto samples = reader.sequence(at);
  if (samples.empty())
    reader.fail(at, "a CTD cast needs at least one sample {depth_m, temperature_c, salinity_psu}");
  for (const auto& node : samples) {
    const auto entry = reader.mapping(node, {"depth_m", "temperature_c", "salinity_psu"});
    CtdSample x;
    x.depth_m = reader.number(reader.require(entry, node, "depth_m", "depth_m: 0"));
    x.temperature_c =
        reader.number(reader.require(entry, node, "temperature_c", "temperature_c: 12"));
    x.salinity_psu = reader.number(reader.require(entry, node, "salinity_psu", "salinity_psu: 35"));
    if (!cast.samples.empty() && !(x.depth_m > cast.samples.back().depth_m))
      reader.fail(node, "CTD depths must increase strictly from one sample to the next");
    if (const auto why = ctd_sample_problem(x, cast.equation, kCheckLatitudeDeg))
      reader.fail(node, *why);
    cast.samples.push_back(x);
  }
}

// Soundings of a sloping bottom, fitted to its plane; a problem names the
// point's own node (file and line) and field.
Bathymetry read_bathymetry(YamlReader& reader, const LocatedNode& at) {
  const auto nodes = reader.sequence(at);
  std::vector<BathymetryPoint> points;
  for (const auto& node : nodes) {
    const auto entry = reader.mapping(node, {"x_m", "y_m", "depth_m"});
    BathymetryPoint p;
    p.x_m = reader.number(reader.require(entry, node, "x_m", "x_m: 0"));
    p.y_m = reader.number(reader.require(entry, node, "y_m", "y_m: 0"));
    p.depth_m = reader.number(reader.require(entry, node, "depth_m", "depth_m: 20"));
    points.push_back(p);
  }
  if (const auto problem = bathymetry_problem(points)) {
    // "bathymetry[2].depth_m": point 2's node, the field below it.
    const size_t open = problem->field.find('['), close = problem->field.find(']');
    if (open == std::string::npos) reader.fail(at, problem->message);
    const size_t i = std::stoul(problem->field.substr(open + 1, close - open - 1));
    LocatedNode field = nodes[i];
    field.path = at.path + problem->field.substr(open);
    reader.fail(field, problem->message);
  }
  return fit_bathymetry(std::move(points));
}

}  // namespace

Waveguide read_water(YamlReader& reader, const LocatedNode& at, CtdCast& cast) {
  const auto fields =
      reader.mapping(at, {"depth_m", "bathymetry", "sound_speed_mps", "sound_speed_profile", "ctd",
                          "ctd_file", "sound_speed_equation"});
  Waveguide water;
  const LocatedNode* depth = YamlReader::find(fields, "depth_m");
  const LocatedNode* bathymetry = YamlReader::find(fields, "bathymetry");
  if (depth != nullptr && bathymetry != nullptr)
    reader.fail(*bathymetry,
                "give depth_m (a flat bottom) or bathymetry (a sloping one), not both");
  if (bathymetry != nullptr) {
    water.bathymetry = read_bathymetry(reader, *bathymetry);
    water.depth_m = water.bathymetry->deepest_m();
  } else {
    water.depth_m = reader.number(reader.require(fields, at, "depth_m", "depth_m: 20"));
  }
  const LocatedNode* constant = YamlReader::find(fields, "sound_speed_mps");
  const LocatedNode* profile = YamlReader::find(fields, "sound_speed_profile");
  const LocatedNode* ctd = YamlReader::find(fields, "ctd");
  const LocatedNode* ctd_file = YamlReader::find(fields, "ctd_file");
  const int given =
      (constant != nullptr) + (profile != nullptr) + (ctd != nullptr) + (ctd_file != nullptr);
  if (given > 1) {
    reader.fail(ctd_file != nullptr ? *ctd_file
                : ctd != nullptr    ? *ctd
                                    : *profile,
                "give one of sound_speed_mps (constant), sound_speed_profile, ctd or ctd_file, "
                "not several");
  }
  const LocatedNode* equation = YamlReader::find(fields, "sound_speed_equation");
  if (equation != nullptr && ctd == nullptr && ctd_file == nullptr)
    reader.fail(*equation, "sound_speed_equation applies to a ctd cast; give 'ctd' too");
  if (ctd_file != nullptr) {
    cast.equation = read_equation(reader, fields);
    cast.file = reader.text(*ctd_file);
    if (cast.file.empty()) reader.fail(*ctd_file, "ctd_file needs the name of a CSV file");
    return water;
  }
  if (ctd != nullptr) {
    cast.equation = read_equation(reader, fields);
    read_ctd(reader, *ctd, cast);
    // The profile is made from the cast once the site's latitude is known.
    return water;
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
                "missing the sound speed in 'water'; add 'sound_speed_mps: 1535', a "
                "'sound_speed_profile' list of {depth_m, speed_mps} or a 'ctd' cast of "
                "{depth_m, temperature_c, salinity_psu}");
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
    const auto fields = reader.mapping(element, {"id", "x_m", "y_m", "lat_deg", "lon_deg", "z_m",
                                                 "turnaround_s", "reply_channel", "clock"});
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
    if (const LocatedNode* turnaround = YamlReader::find(fields, "turnaround_s")) {
      beacon.turnaround_s = reader.number(*turnaround);
    }
    reader.optional_integer(fields, "reply_channel", beacon.reply_channel);
    const LocatedNode* clock = YamlReader::find(fields, "clock");
    list.clocks.push_back(clock != nullptr ? read_clock(reader, *clock) : ClockError{});
    list.beacons.push_back(std::move(beacon));
    list.lat_lon.push_back(surveyed);
  }
  if (std::none_of(list.lat_lon.begin(), list.lat_lon.end(),
                   [](const std::optional<LatLon>& p) { return p.has_value(); })) {
    list.lat_lon.clear();  // all local: nothing surveyed to remember
  }
  if (std::all_of(list.clocks.begin(), list.clocks.end(),
                  [](const ClockError& c) { return c.perfect() && c.synchronised_at_s == 0.0; })) {
    list.clocks.clear();  // no beacon's clock is off: nothing to remember
  }
  return list;
}

ClockError read_clock(YamlReader& reader, const LocatedNode& at) {
  const auto fields = reader.mapping(at, {"offset_s", "drift_ppm", "synchronised_at_s"});
  ClockError clock;
  reader.optional_number(fields, "offset_s", clock.offset_s);
  reader.optional_number(fields, "drift_ppm", clock.drift_ppm);
  reader.optional_number(fields, "synchronised_at_s", clock.synchronised_at_s);
  return clock;
}

RangingSpec read_ranging(YamlReader& reader, const LocatedNode& at) {
  const auto fields = reader.mapping(at, {"mode", "vehicle_clock"});
  RangingSpec ranging;
  if (const LocatedNode* mode = YamlReader::find(fields, "mode")) {
    const std::string text = reader.text(*mode);
    if (text != "two_way" && text != "one_way") {
      reader.fail(*mode, "mode '" + text +
                             "' is not one of two_way (interrogation and reply, the default) or "
                             "one_way (beacons transmit on synchronised clocks)");
    }
    ranging.one_way = text == "one_way";
  }
  if (const LocatedNode* clock = YamlReader::find(fields, "vehicle_clock")) {
    ranging.vehicle_clock = read_clock(reader, *clock);
  }
  return ranging;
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
