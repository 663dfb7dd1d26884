// scenario_to_yaml: every field written, defaults included, so the output is
// a complete, self-describing scenario. Numbers use the shortest text that
// reads back to the same double; all text fields are double-quoted so that an
// id such as "null", "true" or "10" stays text when read back.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>

#include "scenarios/scenario.h"
#include "scenarios/yaml_numbers.h"

namespace lblcheck {
namespace {

struct Num {
  double value;
};
YAML::Emitter& operator<<(YAML::Emitter& out, Num n) {
  return out << format_yaml_double(n.value);
}
struct Text {
  const std::string& value;
};
YAML::Emitter& operator<<(YAML::Emitter& out, Text t) {
  return out << YAML::DoubleQuoted << t.value;
}

void emit_vec3(YAML::Emitter& out, const Vec3& v) {
  out << YAML::Flow << YAML::BeginSeq << Num{v.x()} << Num{v.y()} << Num{v.z()} << YAML::EndSeq;
}

void emit_water(YAML::Emitter& out, const Waveguide& water) {
  out << YAML::Key << "water" << YAML::Value << YAML::BeginMap;
  if (water.bathymetry) {
    out << YAML::Key << "bathymetry" << YAML::Value << YAML::BeginSeq;
    for (const BathymetryPoint& p : water.bathymetry->points) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "x_m" << YAML::Value << Num{p.x_m}
          << YAML::Key << "y_m" << YAML::Value << Num{p.y_m} << YAML::Key << "depth_m"
          << YAML::Value << Num{p.depth_m} << YAML::EndMap;
    }
    out << YAML::EndSeq;
  } else {
    out << YAML::Key << "depth_m" << YAML::Value << Num{water.depth_m};
  }
  const SoundSpeedProfile& profile = water.sound_speed;
  if (profile.is_constant()) {
    out << YAML::Key << "sound_speed_mps" << YAML::Value << Num{profile.speed_mps.front()};
  } else {
    out << YAML::Key << "sound_speed_profile" << YAML::Value << YAML::BeginSeq;
    for (size_t i = 0; i < profile.speed_mps.size(); ++i) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "depth_m" << YAML::Value
          << Num{profile.depth_m[i]} << YAML::Key << "speed_mps" << YAML::Value
          << Num{profile.speed_mps[i]} << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  out << YAML::Key << "surface_reflection" << YAML::Value << Num{water.surface_reflection};
  out << YAML::Key << "bottom_reflection" << YAML::Value << Num{water.bottom_reflection};
}

// With an origin, each beacon's other frame follows as a comment, so the
// file shows both: "# x_m 120.5, y_m -33.2" after a surveyed beacon.
// Millimetres and 1e-9 degrees (0.1 mm): the comment is for reading.
std::string other_frame_comment(const Scenario& s, size_t i) {
  const Vec3& p = s.beacons[i].pos_end_m;
  char text[96];
  if (i < s.beacons_lat_lon.size() && s.beacons_lat_lon[i]) {
    std::snprintf(text, sizeof text, "x_m %.3f, y_m %.3f", std::round(p.x() * 1e3) / 1e3 + 0.0,
                  std::round(p.y() * 1e3) / 1e3 + 0.0);
  } else {
    const LatLon ll = GeoFrame(*s.origin).to_lat_lon(p.head<2>());
    std::snprintf(text, sizeof text, "lat_deg %.9f, lon_deg %.9f", ll.lat_deg, ll.lon_deg);
  }
  return text;
}

void emit_clock(YAML::Emitter& out, const ClockError& clock) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "offset_s" << YAML::Value
      << Num{clock.offset_s} << YAML::Key << "drift_ppm" << YAML::Value << Num{clock.drift_ppm};
  if (clock.synchronised_at_s != 0.0) {
    out << YAML::Key << "synchronised_at_s" << YAML::Value << Num{clock.synchronised_at_s};
  }
  out << YAML::EndMap;
}

void emit_ranging(YAML::Emitter& out, const RangingSpec& r) {
  const std::string mode = r.one_way ? "one_way" : "two_way";
  out << YAML::Key << "ranging" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mode" << YAML::Value << Text{mode};
  out << YAML::Key << "vehicle_clock" << YAML::Value;
  emit_clock(out, r.vehicle_clock);
  out << YAML::EndMap;
}

void emit_beacons(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "beacons" << YAML::Value << YAML::BeginSeq;
  for (size_t i = 0; i < s.beacons.size(); ++i) {
    const Beacon& b = s.beacons[i];
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << Text{b.id};
    if (i < s.beacons_lat_lon.size() && s.beacons_lat_lon[i]) {
      out << YAML::Key << "lat_deg" << YAML::Value << Num{s.beacons_lat_lon[i]->lat_deg}
          << YAML::Key << "lon_deg" << YAML::Value << Num{s.beacons_lat_lon[i]->lon_deg};
    } else {
      out << YAML::Key << "x_m" << YAML::Value << Num{b.pos_end_m.x()} << YAML::Key << "y_m"
          << YAML::Value << Num{b.pos_end_m.y()};
    }
    out << YAML::Key << "z_m" << YAML::Value << Num{b.pos_end_m.z()};
    if (b.turnaround_s) {
      out << YAML::Key << "turnaround_s" << YAML::Value << Num{*b.turnaround_s};
    }
    if (b.reply_channel != 0) {
      out << YAML::Key << "reply_channel" << YAML::Value << b.reply_channel;
    }
    if (i < s.ranging.beacon_clocks.size()) {
      out << YAML::Key << "clock" << YAML::Value;
      emit_clock(out, s.ranging.beacon_clocks[i]);
    }
    out << YAML::EndMap;
    if (s.origin) {
      out << YAML::Comment(other_frame_comment(s, i));
    }
  }
  out << YAML::EndSeq;
}

void emit_origin(YAML::Emitter& out, const LatLon& origin) {
  out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "lat_deg" << YAML::Value << Num{origin.lat_deg} << YAML::Key << "lon_deg" << YAML::Value
      << Num{origin.lon_deg} << YAML::EndMap;
}

void emit_signal(YAML::Emitter& out, const ToneBurst& t) {
  out << YAML::Key << "signal" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "frequency_hz" << YAML::Value << Num{t.frequency_hz};
  out << YAML::Key << "duration_s" << YAML::Value << Num{t.duration_s};
  out << YAML::Key << "ramp_cycles" << YAML::Value << t.ramp_cycles;
  out << YAML::Key << "sample_rate_hz" << YAML::Value << Num{t.sample_rate_hz};
  out << YAML::Key << "source_level" << YAML::Value << Num{t.source_level};
  out << YAML::Key << "receiver_sensitivity" << YAML::Value << Num{t.receiver_sensitivity};
  out << YAML::EndMap;
}

void emit_model(YAML::Emitter& out, const Scenario& s) {
  const ReceiverGrid& g = s.grid;
  out << YAML::Key << "receiver_grid" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "x0_m" << YAML::Value << Num{g.x0_m};
  out << YAML::Key << "y0_m" << YAML::Value << Num{g.y0_m};
  out << YAML::Key << "x1_m" << YAML::Value << Num{g.x1_m};
  out << YAML::Key << "y1_m" << YAML::Value << Num{g.y1_m};
  out << YAML::Key << "nx" << YAML::Value << g.nx;
  out << YAML::Key << "ny" << YAML::Value << g.ny;
  out << YAML::Key << "depth_m" << YAML::Value << Num{g.depth_m};
  out << YAML::Key << "cell_centred" << YAML::Value << g.cell_centred;
  out << YAML::EndMap;

  out << YAML::Key << "trigger_levels" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double level : s.trigger_levels) {
    out << Num{level};
  }
  out << YAML::EndSeq;
  out << YAML::Key << "max_bounces" << YAML::Value << s.max_bounces;

  out << YAML::Key << "grt" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "c" << YAML::Value << Num{s.grt.c_weight};
  out << YAML::Key << "a" << YAML::Value << Num{s.grt.a_per_rad2};
  out << YAML::Key << "ray_spacing_deg" << YAML::Value << Num{s.grt.ray_spacing_deg};
  out << YAML::Key << "fan" << YAML::Value << Text{s.grt.fan};
  out << YAML::Key << "min_amplitude_fraction" << YAML::Value << Num{s.grt.min_amplitude_fraction};
  out << YAML::EndMap;
}

void emit_corner(YAML::Emitter& out, const char* lat_key, const char* lon_key, const char* x_key,
                 const char* y_key, const std::optional<LatLon>& surveyed, double x_m, double y_m) {
  if (surveyed) {
    out << YAML::Key << lat_key << YAML::Value << Num{surveyed->lat_deg};
    out << YAML::Key << lon_key << YAML::Value << Num{surveyed->lon_deg};
  } else {
    out << YAML::Key << x_key << YAML::Value << Num{x_m};
    out << YAML::Key << y_key << YAML::Value << Num{y_m};
  }
}

void emit_mission(YAML::Emitter& out, const MissionSpec& m) {
  out << YAML::Key << "mission" << YAML::Value << YAML::BeginMap;
  emit_corner(out, "lat0_deg", "lon0_deg", "x0_m", "y0_m", m.corner0_lat_lon, m.x0_m, m.y0_m);
  emit_corner(out, "lat1_deg", "lon1_deg", "x1_m", "y1_m", m.corner1_lat_lon, m.x1_m, m.y1_m);
  out << YAML::Key << "lane_spacing_m" << YAML::Value << Num{m.lane_spacing_m};
  out << YAML::Key << "speed_mps" << YAML::Value << Num{m.speed_mps};
  out << YAML::Key << "depth_m" << YAML::Value << Num{m.depth_m};
  out << YAML::Key << "ping_interval_s" << YAML::Value << Num{m.ping_interval_s};
  out << YAML::Key << "max_turn_rate_dps" << YAML::Value << Num{m.max_turn_rate_dps};
  out << YAML::Key << "max_speed_mps" << YAML::Value << Num{m.max_speed_mps};
  out << YAML::Key << "current_east_mps" << YAML::Value << Num{m.current_east_mps};
  out << YAML::Key << "current_north_mps" << YAML::Value << Num{m.current_north_mps};
  if (!m.lever_arm_frd_m.isZero(0.0)) {  // a scenario without one reads back as it was
    out << YAML::Key << "lever_arm_m" << YAML::Value;
    emit_vec3(out, m.lever_arm_frd_m);
  }
  out << YAML::EndMap;
}

void emit_estimator(YAML::Emitter& out, const EstimatorSpec& e) {
  out << YAML::Key << "estimator" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "spec" << YAML::Value << Text{e.spec};
  out << YAML::Key << "options" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, value] : e.options) {
    out << YAML::Key << Text{key} << YAML::Value << Text{value};
  }
  out << YAML::EndMap << YAML::EndMap;
}

void emit_pings(YAML::Emitter& out, const std::vector<PingRecord>& pings) {
  out << YAML::Key << "pings" << YAML::Value << YAML::BeginSeq;
  for (const PingRecord& p : pings) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "t_s" << YAML::Value << Num{p.t_s};
    out << YAML::Key << "twtt_s" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double twtt : p.twtt_s) {
      if (std::isnan(twtt)) {
        out << YAML::Null;  // no reply
      } else {
        out << Num{twtt};
      }
    }
    out << YAML::EndSeq;
    if (p.depth_m) {
      out << YAML::Key << "depth_m" << YAML::Value << Num{*p.depth_m};
    }
    if (p.prior_pos_end_m) {
      out << YAML::Key << "prior_m" << YAML::Value;
      emit_vec3(out, *p.prior_pos_end_m);
    }
    if (p.true_pos_end_m) {
      out << YAML::Key << "true_m" << YAML::Value;
      emit_vec3(out, *p.true_pos_end_m);
    }
    if (p.velocity_end_mps) {
      out << YAML::Key << "velocity_mps" << YAML::Value;
      emit_vec3(out, *p.velocity_end_mps);
    }
    if (!p.note.empty()) {
      out << YAML::Key << "note" << YAML::Value << Text{p.note};
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace

std::string scenario_to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::Comment("lblcheck scenario (format: docs/scenario-format.md)");
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << Text{s.name};
  emit_water(out, s.water);
  if (s.origin) {
    emit_origin(out, *s.origin);
  }
  emit_beacons(out, s);
  out << YAML::Key << "turnaround_s" << YAML::Value << Num{s.turnaround_s};
  // Only when it is not the default, so that two-way scenarios (and their
  // fingerprints) read as they always did.
  if (s.ranging.one_way || !s.ranging.vehicle_clock.perfect()) emit_ranging(out, s.ranging);
  emit_signal(out, s.signal);
  emit_model(out, s);
  if (s.mission) {
    emit_mission(out, *s.mission);
  }
  if (!s.estimator.spec.empty() || !s.estimator.options.empty()) {
    emit_estimator(out, s.estimator);
  }
  if (!s.pings.empty()) {
    emit_pings(out, s.pings);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace lblcheck
