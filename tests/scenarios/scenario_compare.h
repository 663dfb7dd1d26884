// Field-by-field comparison of two scenarios, for round-trip tests. Returns
// one line per differing field ("beacons[1].z_m: 10 vs 11"), empty when all
// match, so both GoogleTest (EXPECT_EQ(diff, "")) and RapidCheck
// (RC_ASSERT(diff.empty())) can use it. NaN reply times compare equal: NaN
// means "no reply" and must survive a round trip as such.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "scenarios/scenario.h"
#include "scenarios/yaml_numbers.h"

namespace lblcheck::testing {

class ScenarioDiff {
 public:
  void num(const std::string& field, double a, double b) {
    const bool same = (std::isnan(a) && std::isnan(b)) || a == b;
    if (!same) {
      out_ << field << ": " << format_yaml_double(a) << " vs " << format_yaml_double(b) << "\n";
    }
  }
  template <class T>
  void eq(const std::string& field, const T& a, const T& b) {
    if (!(a == b)) {
      out_ << field << ": differs\n";
    }
  }
  void nums(const std::string& field, const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) {
      out_ << field << ": " << a.size() << " vs " << b.size() << " values\n";
      return;
    }
    for (size_t i = 0; i < a.size(); ++i) {
      num(field + "[" + std::to_string(i) + "]", a[i], b[i]);
    }
  }
  void vec(const std::string& field, const Vec3& a, const Vec3& b) {
    num(field + ".x", a.x(), b.x());
    num(field + ".y", a.y(), b.y());
    num(field + ".z", a.z(), b.z());
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

inline void diff_mission(ScenarioDiff& d, const MissionSpec& a, const MissionSpec& b) {
  d.num("mission.x0_m", a.x0_m, b.x0_m);
  d.num("mission.y0_m", a.y0_m, b.y0_m);
  d.num("mission.x1_m", a.x1_m, b.x1_m);
  d.num("mission.y1_m", a.y1_m, b.y1_m);
  d.num("mission.lane_spacing_m", a.lane_spacing_m, b.lane_spacing_m);
  d.num("mission.speed_mps", a.speed_mps, b.speed_mps);
  d.num("mission.depth_m", a.depth_m, b.depth_m);
  d.num("mission.ping_interval_s", a.ping_interval_s, b.ping_interval_s);
  d.num("mission.max_turn_rate_dps", a.max_turn_rate_dps, b.max_turn_rate_dps);
  d.num("mission.max_speed_mps", a.max_speed_mps, b.max_speed_mps);
}

inline void diff_ping(ScenarioDiff& d, const std::string& at, const PingRecord& a,
                      const PingRecord& b) {
  d.num(at + ".t_s", a.t_s, b.t_s);
  d.nums(at + ".twtt_s", a.twtt_s, b.twtt_s);
  d.eq(at + ".depth_m", a.depth_m, b.depth_m);
  d.eq(at + ".prior_m (present)", a.prior_pos_end_m.has_value(), b.prior_pos_end_m.has_value());
  if (a.prior_pos_end_m && b.prior_pos_end_m) {
    d.vec(at + ".prior_m", *a.prior_pos_end_m, *b.prior_pos_end_m);
  }
  d.eq(at + ".true_m (present)", a.true_pos_end_m.has_value(), b.true_pos_end_m.has_value());
  if (a.true_pos_end_m && b.true_pos_end_m) {
    d.vec(at + ".true_m", *a.true_pos_end_m, *b.true_pos_end_m);
  }
  d.eq(at + ".note", a.note, b.note);
}

// Every field except `source` (where the scenario was read from).
inline std::string scenario_differences(const Scenario& a, const Scenario& b) {
  ScenarioDiff d;
  d.eq("name", a.name, b.name);
  d.num("water.depth_m", a.water.depth_m, b.water.depth_m);
  d.nums("water.sound_speed.depth_m", a.water.sound_speed.depth_m, b.water.sound_speed.depth_m);
  d.nums("water.sound_speed.speed_mps", a.water.sound_speed.speed_mps,
         b.water.sound_speed.speed_mps);
  d.num("surface_reflection", a.water.surface_reflection, b.water.surface_reflection);
  d.num("bottom_reflection", a.water.bottom_reflection, b.water.bottom_reflection);
  d.eq("beacons (count)", a.beacons.size(), b.beacons.size());
  for (size_t i = 0; i < std::min(a.beacons.size(), b.beacons.size()); ++i) {
    const std::string at = "beacons[" + std::to_string(i) + "]";
    d.eq(at + ".id", a.beacons[i].id, b.beacons[i].id);
    d.vec(at, a.beacons[i].pos_end_m, b.beacons[i].pos_end_m);
    d.eq(at + ".turnaround_s (set)", a.beacons[i].turnaround_s.has_value(),
         b.beacons[i].turnaround_s.has_value());
    d.eq(at + ".turnaround_s", a.beacons[i].turnaround_s.value_or(0.0),
         b.beacons[i].turnaround_s.value_or(0.0));
    d.eq(at + ".reply_channel", a.beacons[i].reply_channel, b.beacons[i].reply_channel);
  }
  d.eq("ranging.one_way", a.ranging.one_way, b.ranging.one_way);
  d.eq("ranging.beacon_clocks (count)", a.ranging.beacon_clocks.size(),
       b.ranging.beacon_clocks.size());
  std::vector<std::pair<std::string, std::pair<ClockError, ClockError>>> clocks = {
      {"ranging.vehicle_clock", {a.ranging.vehicle_clock, b.ranging.vehicle_clock}}};
  for (size_t i = 0; i < std::min(a.ranging.beacon_clocks.size(), b.ranging.beacon_clocks.size());
       ++i)
    clocks.push_back({"beacons[" + std::to_string(i) + "].clock",
                      {a.ranging.beacon_clocks[i], b.ranging.beacon_clocks[i]}});
  for (const auto& [at, pair] : clocks) {
    d.eq(at + ".offset_s", pair.first.offset_s, pair.second.offset_s);
    d.eq(at + ".drift_ppm", pair.first.drift_ppm, pair.second.drift_ppm);
    d.eq(at + ".synchronised_at_s", pair.first.synchronised_at_s, pair.second.synchronised_at_s);
  }
  d.num("turnaround_s", a.turnaround_s, b.turnaround_s);
  d.num("signal.frequency_hz", a.signal.frequency_hz, b.signal.frequency_hz);
  d.num("signal.duration_s", a.signal.duration_s, b.signal.duration_s);
  d.eq("signal.ramp_cycles", a.signal.ramp_cycles, b.signal.ramp_cycles);
  d.num("signal.sample_rate_hz", a.signal.sample_rate_hz, b.signal.sample_rate_hz);
  d.num("signal.source_level", a.signal.source_level, b.signal.source_level);
  d.num("signal.receiver_sensitivity", a.signal.receiver_sensitivity,
        b.signal.receiver_sensitivity);
  d.num("receiver_grid.x0_m", a.grid.x0_m, b.grid.x0_m);
  d.num("receiver_grid.y0_m", a.grid.y0_m, b.grid.y0_m);
  d.num("receiver_grid.x1_m", a.grid.x1_m, b.grid.x1_m);
  d.num("receiver_grid.y1_m", a.grid.y1_m, b.grid.y1_m);
  d.eq("receiver_grid.nx", a.grid.nx, b.grid.nx);
  d.eq("receiver_grid.ny", a.grid.ny, b.grid.ny);
  d.num("receiver_grid.depth_m", a.grid.depth_m, b.grid.depth_m);
  d.eq("receiver_grid.cell_centred", a.grid.cell_centred, b.grid.cell_centred);
  d.nums("trigger_levels", a.trigger_levels, b.trigger_levels);
  d.eq("max_bounces", a.max_bounces, b.max_bounces);
  d.num("grt.c", a.grt.c_weight, b.grt.c_weight);
  d.num("grt.a", a.grt.a_per_rad2, b.grt.a_per_rad2);
  d.num("grt.ray_spacing_deg", a.grt.ray_spacing_deg, b.grt.ray_spacing_deg);
  d.eq("grt.fan", a.grt.fan, b.grt.fan);
  d.num("grt.min_amplitude_fraction", a.grt.min_amplitude_fraction, b.grt.min_amplitude_fraction);
  d.eq("mission (present)", a.mission.has_value(), b.mission.has_value());
  if (a.mission && b.mission) {
    diff_mission(d, *a.mission, *b.mission);
  }
  d.eq("estimator.spec", a.estimator.spec, b.estimator.spec);
  d.eq("estimator.options", a.estimator.options, b.estimator.options);
  d.eq("pings (count)", a.pings.size(), b.pings.size());
  for (size_t i = 0; i < std::min(a.pings.size(), b.pings.size()); ++i) {
    diff_ping(d, "pings[" + std::to_string(i) + "]", a.pings[i], b.pings[i]);
  }
  return d.str();
}

}  // namespace lblcheck::testing
