#include "scenarios/scenario_validate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <tuple>

#include "core/config_limits.h"
#include "core/errors.h"
#include "core/vehicle_motion.h"
#include "scenarios/mission_lanes.h"
#include "scenarios/yaml_numbers.h"

namespace lblcheck {
namespace {

std::string num(double value) {
  return format_yaml_double(value);
}

std::string indexed(const std::string& list, size_t i, const std::string& field = "") {
  return list + "[" + std::to_string(i) + "]" + (field.empty() ? "" : "." + field);
}

class Checker {
 public:
  explicit Checker(const FieldLocations& locations) : locations_(locations) {}

  void require(bool ok, const std::string& path, const std::string& message) const {
    if (!ok) {
      throw InputError(locations_.where(path), path, message);
    }
  }
  void finite(double value, const std::string& path) const {
    if (!std::isfinite(value)) {
      std::string message = "'";  // appended, not "'" + ...: GCC 12 warns falsely (-Wrestrict)
      message += num(value);
      message += "' is not allowed here: the value must be a finite number";
      require(false, path, message);
    }
  }
  void positive(double value, const std::string& path, const std::string& unit) const {
    finite(value, path);
    require(value > 0.0, path, "must be greater than 0 " + unit + ", got " + num(value));
  }
  void non_negative(double value, const std::string& path, const std::string& unit) const {
    finite(value, path);
    require(value >= 0.0, path, "must be 0 " + unit + " or more, got " + num(value));
  }
  // A depth inside the water column [0, water depth].
  void in_water(double z_m, double water_depth_m, const std::string& path,
                const std::string& what) const {
    finite(z_m, path);
    require(z_m >= 0.0, path,
            what + " at depth " + num(z_m) +
                " m is above the surface; depths are metres below "
                "the surface, between 0 and the water depth " +
                num(water_depth_m) + " m");
    require(z_m <= water_depth_m, path,
            what + " at depth " + num(z_m) + " m is below the bottom (water depth " +
                num(water_depth_m) + " m); use a depth between 0 and " + num(water_depth_m));
  }

 private:
  const FieldLocations& locations_;
};

// The shallowest bottom under a horizontal rectangle: at one of its corners,
// the bottom being a plane.
double shallowest_bottom_m(const Waveguide& water, double x0_m, double y0_m, double x1_m,
                           double y1_m) {
  const BottomPlane plane = water.bottom_plane();
  return std::min({plane.depth_at(x0_m, y0_m), plane.depth_at(x0_m, y1_m),
                   plane.depth_at(x1_m, y0_m), plane.depth_at(x1_m, y1_m)});
}

// The horizontal box holding everything the models place in the water:
// beacons, receiver grid, mission area and the soundings themselves.
std::array<double, 4> site_box(const Scenario& s) {
  std::array<double, 4> box{s.grid.x0_m, s.grid.y0_m, s.grid.x1_m, s.grid.y1_m};
  const auto add = [&box](double x, double y) {
    box[0] = std::min(box[0], x), box[1] = std::min(box[1], y);
    box[2] = std::max(box[2], x), box[3] = std::max(box[3], y);
  };
  for (const Beacon& b : s.beacons) add(b.pos_end_m.x(), b.pos_end_m.y());
  if (s.mission) add(s.mission->x0_m, s.mission->y0_m), add(s.mission->x1_m, s.mission->y1_m);
  for (const BathymetryPoint& p : s.water.bathymetry->points) add(p.x_m, p.y_m);
  return box;
}

void check_bathymetry(const Checker& check, const Scenario& s) {
  const Bathymetry& bathymetry = *s.water.bathymetry;
  if (const auto problem = bathymetry_problem(bathymetry.points))
    check.require(false, "water." + problem->field, problem->message);
  check.require(s.water.depth_m == bathymetry.deepest_m(), "water.depth_m",
                "with a bathymetry, depth_m must be its deepest point (" +
                    num(bathymetry.deepest_m()) + " m), got " + num(s.water.depth_m));
  const BottomPlane& plane = bathymetry.plane;
  check.require(plane.slope_deg() <= kMaxBottomSlopeDeg, "water.bathymetry",
                "the bottom fitted through the points slopes " + num(plane.slope_deg()) +
                    " deg, steeper than the " + num(kMaxBottomSlopeDeg) +
                    " deg the models accept; check the points' depths and positions");
  const auto box = site_box(s);
  const double shallowest_m = shallowest_bottom_m(s.water, box[0], box[1], box[2], box[3]);
  check.require(shallowest_m > 0.0, "water.bathymetry",
                "the bottom fitted through the points reaches the surface inside the site (x " +
                    num(box[0]) + ".." + num(box[2]) + " m, y " + num(box[1]) + ".." + num(box[3]) +
                    " m: depth " + num(shallowest_m) +
                    " m at a corner); the models need water everywhere between beacons and "
                    "vehicle");
}

void check_water(const Checker& check, const Scenario& s) {
  check.positive(s.water.depth_m, "water.depth_m", "m");
  if (s.water.bathymetry) check_bathymetry(check, s);
  const SoundSpeedProfile& profile = s.water.sound_speed;
  check.require(!profile.speed_mps.empty() && profile.speed_mps.size() == profile.depth_m.size(),
                "water.sound_speed_profile",
                "the profile needs one depth_m per speed_mps and at least one sample");
  if (profile.is_constant()) {
    check.positive(profile.speed_mps[0], "water.sound_speed_mps", "m/s");
  } else {
    for (size_t i = 0; i < profile.speed_mps.size(); ++i) {
      const std::string item = indexed("water.sound_speed_profile", i);
      check.positive(profile.speed_mps[i], item + ".speed_mps", "m/s");
      check.finite(profile.depth_m[i], item + ".depth_m");
      if (i > 0) {  // (the message reads depth_m[i - 1]: only built when there is one)
        check.require(profile.depth_m[i] > profile.depth_m[i - 1], item + ".depth_m",
                      "profile depths must increase strictly from one sample to the next; " +
                          num(profile.depth_m[i]) + " m follows " + num(profile.depth_m[i - 1]) +
                          " m");
      }
    }
    check.require(profile.depth_m.front() == 0.0,
                  indexed("water.sound_speed_profile", 0, "depth_m"),
                  "the profile must start at the surface: make the first depth_m 0, got " +
                      num(profile.depth_m.front()));
    check.require(profile.depth_m.back() >= s.water.depth_m,
                  indexed("water.sound_speed_profile", profile.depth_m.size() - 1, "depth_m"),
                  "the profile must reach the bottom: the last depth_m is " +
                      num(profile.depth_m.back()) + " m but the water is " + num(s.water.depth_m) +
                      " m deep; add a sample at depth_m: " + num(s.water.depth_m));
  }
  for (const auto& [path, value] : {std::pair{"surface_reflection", s.water.surface_reflection},
                                    std::pair{"bottom_reflection", s.water.bottom_reflection}}) {
    check.finite(value, path);
    check.require(value >= -1.0 && value <= 1.0, path,
                  "a reflection coefficient must lie between -1 and 1, got " + num(value));
  }
}

// A surveyed position: usable, near the origin, and placed where its
// latitude and longitude say (a scenario built in code may forget to call
// place_surveyed_positions, or move a beacon without its survey).
void check_surveyed(const Checker& check, const Scenario& s, const LatLon& p,
                    const Eigen::Vector2d& local_m, const std::string& path,
                    const std::string& lat_key, const std::string& what) {
  check.require(s.origin.has_value(), path + "." + lat_key,
                what +
                    " is given in latitude/longitude but the scenario has no origin; add "
                    "'origin: {lat_deg: ..., lon_deg: ...}' at the top level");
  const std::string problem = lat_lon_problem(p);
  check.require(problem.empty(), path + "." + lat_key,
                what + ": " + problem + ", got " + num(p.lat_deg) + ", " + num(p.lon_deg));
  const Eigen::Vector2d placed_m = GeoFrame(*s.origin).to_local_m(p);
  check.require(placed_m.norm() <= kMaxGeoDistanceM, path + "." + lat_key,
                what + " lies " + num(std::round(placed_m.norm())) +
                    " m from the origin, more than the " + num(kMaxGeoDistanceM) +
                    " m the flat local frame allows; choose an origin near the beacons");
  check.require((placed_m - local_m).norm() <= 1e-6, path,
                what +
                    ": its x/y do not match its latitude/longitude (call "
                    "place_surveyed_positions after changing either)");
}

void check_geo(const Checker& check, const Scenario& s) {
  if (s.origin) {
    const std::string problem = lat_lon_problem(*s.origin, /*origin=*/true);
    check.require(problem.empty(), "origin.lat_deg",
                  "the origin: " + problem + ", got " + num(s.origin->lat_deg) + ", " +
                      num(s.origin->lon_deg));
  }
  check.require(s.beacons_lat_lon.empty() || s.beacons_lat_lon.size() == s.beacons.size(),
                "beacons", "beacons_lat_lon must be empty or hold one entry per beacon");
  for (size_t i = 0; i < s.beacons_lat_lon.size(); ++i) {
    if (const auto& p = s.beacons_lat_lon[i]) {
      check_surveyed(check, s, *p, s.beacons[i].pos_end_m.head<2>(), indexed("beacons", i),
                     "lat_deg", "beacon '" + s.beacons[i].id + "'");
    }
  }
  if (s.mission) {
    for (const auto& [p, x, y, lat_key, what] :
         {std::tuple{s.mission->corner0_lat_lon, s.mission->x0_m, s.mission->y0_m, "lat0_deg",
                     "mission corner 0"},
          std::tuple{s.mission->corner1_lat_lon, s.mission->x1_m, s.mission->y1_m, "lat1_deg",
                     "mission corner 1"}}) {
      if (p) {
        check_surveyed(check, s, *p, Eigen::Vector2d(x, y), "mission", lat_key, what);
      }
    }
  }
}

void check_beacons(const Checker& check, const Scenario& s) {
  check.require(!s.beacons.empty(), "beacons",
                "a scenario needs at least one beacon; add '- {id: B1, x_m: 0, y_m: 0, z_m: 10}'");
  check.require(s.beacons.size() <= kMaxConfigBeacons, "beacons",
                "has " + std::to_string(s.beacons.size()) + " beacons, more than the " +
                    std::to_string(kMaxConfigBeacons) +
                    " an estimator can be configured with; remove some");
  std::set<std::string> ids;
  for (size_t i = 0; i < s.beacons.size(); ++i) {
    const Beacon& b = s.beacons[i];
    check.require(!b.id.empty(), indexed("beacons", i, "id"), "a beacon id must not be empty");
    check.require(ids.insert(b.id).second, indexed("beacons", i, "id"),
                  "beacon id '" + b.id + "' is used twice; give each beacon its own id");
    check.finite(b.pos_end_m.x(), indexed("beacons", i, "x_m"));
    check.finite(b.pos_end_m.y(), indexed("beacons", i, "y_m"));
    check.in_water(b.pos_end_m.z(),
                   s.water.bottom_plane().depth_at(b.pos_end_m.x(), b.pos_end_m.y()),
                   indexed("beacons", i, "z_m"), "beacon '" + b.id + "'");
    if (b.turnaround_s) {
      check.non_negative(*b.turnaround_s, indexed("beacons", i, "turnaround_s"), "s");
    }
    check.require(
        b.reply_channel >= 0, indexed("beacons", i, "reply_channel"),
        "channels are numbered from 1 (0: not stated), got " + std::to_string(b.reply_channel));
  }
  check.non_negative(s.turnaround_s, "turnaround_s", "s");
}

void check_ranging(const Checker& check, const Scenario& s) {
  const RangingSpec& r = s.ranging;
  check.require(r.beacon_clocks.empty() || r.beacon_clocks.size() == s.beacons.size(), "beacons",
                "beacon_clocks must be empty or hold one clock per beacon");
  // The first clock that errs, where the ranging is two-way: clocks then do
  // not enter the reply times, and a file that gives them means one-way.
  std::string erring_clock;
  if (!r.vehicle_clock.perfect()) erring_clock = "ranging.vehicle_clock";
  for (size_t i = 0; i < r.beacon_clocks.size() && erring_clock.empty(); ++i)
    if (!r.beacon_clocks[i].perfect()) erring_clock = indexed("beacons", i, "clock");
  check.require(r.one_way || erring_clock.empty(), erring_clock,
                "a clock error is given but the ranging is two-way, where clocks do not enter "
                "the reply times; add 'ranging: {mode: one_way}' or remove the clock error");
  const std::string vehicle = r.vehicle_clock.problem();
  check.require(vehicle.empty(), "ranging.vehicle_clock", vehicle);
  for (size_t i = 0; i < r.beacon_clocks.size(); ++i) {
    const std::string problem = r.beacon_clocks[i].problem();
    check.require(problem.empty(), indexed("beacons", i, "clock"), problem);
  }
}

void check_signal(const Checker& check, const ToneBurst& t) {
  check.positive(t.frequency_hz, "signal.frequency_hz", "Hz");
  check.positive(t.duration_s, "signal.duration_s", "s");
  check.require(t.ramp_cycles >= 0, "signal.ramp_cycles",
                "must be 0 cycles or more, got " + std::to_string(t.ramp_cycles));
  check.require(2.0 * t.ramp_cycles / t.frequency_hz <= t.duration_s, "signal.ramp_cycles",
                "two ramps of " + std::to_string(t.ramp_cycles) + " cycles at " +
                    num(t.frequency_hz) + " Hz last longer than duration_s " + num(t.duration_s) +
                    "; use fewer ramp cycles or a longer burst");
  check.positive(t.sample_rate_hz, "signal.sample_rate_hz", "Hz");
  check.require(t.sample_rate_hz > 2.0 * t.frequency_hz, "signal.sample_rate_hz",
                "must exceed twice frequency_hz (" + num(2.0 * t.frequency_hz) +
                    " Hz) to sample the tone, got " + num(t.sample_rate_hz));
  check.positive(t.source_level, "signal.source_level", "(Q)");
  check.positive(t.receiver_sensitivity, "signal.receiver_sensitivity", "(R)");
}

void check_model(const Checker& check, const Scenario& s) {
  const ReceiverGrid& g = s.grid;
  check.require(g.nx >= 1, "receiver_grid.nx", "must be 1 or more, got " + std::to_string(g.nx));
  check.require(g.ny >= 1, "receiver_grid.ny", "must be 1 or more, got " + std::to_string(g.ny));
  check.require(static_cast<long long>(g.nx) * g.ny <= kMaxGridPoints, "receiver_grid",
                "nx * ny must be at most " + std::to_string(kMaxGridPoints) + " points");
  for (const auto& [path, value] :
       {std::pair{"receiver_grid.x0_m", g.x0_m}, std::pair{"receiver_grid.y0_m", g.y0_m},
        std::pair{"receiver_grid.x1_m", g.x1_m}, std::pair{"receiver_grid.y1_m", g.y1_m}}) {
    check.finite(value, path);
  }
  check.require(g.x1_m >= g.x0_m, "receiver_grid.x1_m",
                "x1_m (" + num(g.x1_m) + ") must not be less than x0_m (" + num(g.x0_m) + ")");
  check.require(g.y1_m >= g.y0_m, "receiver_grid.y1_m",
                "y1_m (" + num(g.y1_m) + ") must not be less than y0_m (" + num(g.y0_m) + ")");
  check.in_water(g.depth_m, shallowest_bottom_m(s.water, g.x0_m, g.y0_m, g.x1_m, g.y1_m),
                 "receiver_grid.depth_m", "the receiver grid");

  check.require(!s.trigger_levels.empty(), "trigger_levels",
                "give at least one trigger level, e.g. [0.005, 0.01, 0.013]");
  for (size_t i = 0; i < s.trigger_levels.size(); ++i) {
    check.positive(s.trigger_levels[i], indexed("trigger_levels", i), "(volts)");
  }
  check.require(s.max_bounces >= 0 && s.max_bounces <= kMaxBounces, "max_bounces",
                "must be between 0 (direct path only) and " + std::to_string(kMaxBounces) +
                    ", got " + std::to_string(s.max_bounces));

  check.positive(s.grt.c_weight, "grt.c", "");
  check.positive(s.grt.a_per_rad2, "grt.a", "per rad^2");
  check.non_negative(s.grt.ray_spacing_deg, "grt.ray_spacing_deg", "degrees");
  check.require(
      s.grt.ray_spacing_deg < 90.0, "grt.ray_spacing_deg",
      "must be below 90 degrees (0 = derived from c and a), got " + num(s.grt.ray_spacing_deg));
  check.require(s.grt.fan == "uniform" || s.grt.fan == "equal-solid-angle", "grt.fan",
                "must be 'uniform' or 'equal-solid-angle', got '" + s.grt.fan + "'");
  check.non_negative(s.grt.min_amplitude_fraction, "grt.min_amplitude_fraction", "");
  check.require(s.grt.min_amplitude_fraction < 1.0, "grt.min_amplitude_fraction",
                "must be below 1 (a fraction of the strongest ray), got " +
                    num(s.grt.min_amplitude_fraction));
}

void check_mission(const Checker& check, const Scenario& s) {
  if (!s.mission) {
    return;
  }
  const MissionSpec& m = *s.mission;
  for (const auto& [path, value] :
       {std::pair{"mission.x0_m", m.x0_m}, std::pair{"mission.y0_m", m.y0_m},
        std::pair{"mission.x1_m", m.x1_m}, std::pair{"mission.y1_m", m.y1_m}}) {
    check.finite(value, path);
  }
  check.require(m.x1_m >= m.x0_m, "mission.x1_m",
                "x1_m (" + num(m.x1_m) + ") must not be less than x0_m (" + num(m.x0_m) + ")");
  check.require(m.y1_m >= m.y0_m, "mission.y1_m",
                "y1_m (" + num(m.y1_m) + ") must not be less than y0_m (" + num(m.y0_m) + ")");
  check.positive(m.lane_spacing_m, "mission.lane_spacing_m", "m");
  const double lanes = mission_lane_count(m);
  check.require(lanes <= kMaxMissionLanes, "mission.lane_spacing_m",
                "lane_spacing_m " + num(m.lane_spacing_m) + " m over x0_m..x1_m gives " +
                    num(lanes) + " lanes, more than the " + num(kMaxMissionLanes) +
                    " a mission may sweep; use a wider spacing or a smaller area");
  check.positive(m.speed_mps, "mission.speed_mps", "m/s");
  check.positive(m.max_speed_mps, "mission.max_speed_mps", "m/s");
  check.require(m.speed_mps <= m.max_speed_mps, "mission.speed_mps",
                "speed_mps " + num(m.speed_mps) + " exceeds max_speed_mps " + num(m.max_speed_mps));
  check.in_water(m.depth_m, shallowest_bottom_m(s.water, m.x0_m, m.y0_m, m.x1_m, m.y1_m),
                 "mission.depth_m", "the mission");
  check.positive(m.ping_interval_s, "mission.ping_interval_s", "s");
  check.positive(m.max_turn_rate_dps, "mission.max_turn_rate_dps", "deg/s");
  check.finite(m.current_east_mps, "mission.current_east_mps");
  check.finite(m.current_north_mps, "mission.current_north_mps");
  check.require(m.lever_arm_frd_m.allFinite() && m.lever_arm_frd_m.norm() <= kMaxLeverArmM,
                "mission.lever_arm_m",
                "the lever arm must be three finite numbers [forward_m, starboard_m, down_m], at "
                "most " +
                    num(kMaxLeverArmM) + " m long");
  const double current_mps = std::hypot(m.current_east_mps, m.current_north_mps);
  check.require(!(current_mps >= m.speed_mps), "mission.current_east_mps",
                "a current of " + num(current_mps) + " m/s is not slower than the survey speed " +
                    num(m.speed_mps) +
                    " m/s: the vehicle could not make headway; use a current "
                    "slower than speed_mps");
}

void check_pings(const Checker& check, const Scenario& s) {
  for (const auto& [key, value] : s.estimator.options) {
    check.require(!key.empty(), "estimator.options", "an option name must not be empty");
  }
  for (size_t i = 0; i < s.pings.size(); ++i) {
    const PingRecord& p = s.pings[i];
    check.finite(p.t_s, indexed("pings", i, "t_s"));
    check.require(p.twtt_s.size() == s.beacons.size(), indexed("pings", i, "twtt_s"),
                  "has " + std::to_string(p.twtt_s.size()) + " reply times but the scenario has " +
                      std::to_string(s.beacons.size()) +
                      " beacons; give one per beacon, in beacon order (null for no reply)");
    if (p.depth_m) {
      check.finite(*p.depth_m, indexed("pings", i, "depth_m"));
    }
    for (const auto& [field, pos] :
         {std::pair{"prior_m", p.prior_pos_end_m}, std::pair{"true_m", p.true_pos_end_m}}) {
      if (pos) {
        check.require(pos->allFinite(), indexed("pings", i, field),
                      "the position must be three finite numbers [x_m, y_m, z_m]");
      }
    }
    if (p.velocity_end_mps) {
      check.require(
          p.velocity_end_mps->allFinite() && p.velocity_end_mps->norm() <= kMaxVehicleSpeedMps,
          indexed("pings", i, "velocity_mps"),
          "the velocity must be three finite numbers [east, north, down] in m/s, at most " +
              std::to_string(static_cast<int>(kMaxVehicleSpeedMps)) + " m/s");
    }
  }
}

}  // namespace

void validate_scenario(const Scenario& scenario, const FieldLocations& locations) {
  const Checker check(locations);
  check_water(check, scenario);
  check_geo(check, scenario);
  check_beacons(check, scenario);
  check_ranging(check, scenario);
  check_signal(check, scenario.signal);
  check_model(check, scenario);
  check_mission(check, scenario);
  check_pings(check, scenario);
}

void validate_scenario(const Scenario& scenario) {
  validate_scenario(scenario,
                    FieldLocations(scenario.source.empty() ? scenario.name : scenario.source));
}

}  // namespace lblcheck
