// A scenario: everything a run needs to know about the world, loaded from a
// YAML file (see docs/scenario-format.md) or the built-in `paper` scenario.
// The physics parts (Waveguide, ToneBurst) are core types so that the
// acoustic oracles need not know about files.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/clock_model.h"
#include "core/geometry.h"
#include "core/waveguide.h"
#include "scenarios/geo_frame.h"

namespace lblcheck {

// A rectangular grid of receiver (vehicle) positions, numbered column-wise
// from the lower-left (index = ix * ny + iy), as in the paper's Figure 5.
// Points are cell-centred when `cell_centred` is set (x = x0 + (ix + 0.5) dx),
// otherwise they include both edges (x = x0 + ix (x1 - x0) / (nx - 1)).
struct ReceiverGrid {
  double x0_m = 0.0, y0_m = 0.0, x1_m = 100.0, y1_m = 100.0;
  int nx = 10, ny = 8;
  double depth_m = 10.0;
  bool cell_centred = true;

  int size() const { return nx * ny; }
  Vec3 point(int index) const;  // index in [0, size())
};

// Gaussian Ray Tracing constants: W(q) = C exp(-a q^2).
struct GrtParams {
  double c_weight = 0.2841;
  double a_per_rad2 = 2930.0;
  double ray_spacing_deg = 0.0;  // 0 = derived from C and a (see acoustics/grt_options.h)
  std::string fan = "uniform";   // "uniform" (declination-azimuth grid) or "equal-solid-angle"
  double min_amplitude_fraction = 1e-6;
};

// How reply times are taken. Two-way (the paper's): the vehicle interrogates,
// each beacon waits its turnaround and replies. One-way, with synchronised
// clocks: each beacon transmits on its own clock at the ping time plus its
// delay (its slot; `turnaround_s` names it in files), and the vehicle times
// the arrival by its clock. Estimators are given one-way times as the round
// trip they equal, 2 x measured one-way + the beacon's delay (core/ping.h),
// and told that the ranging is one-way.
struct RangingSpec {
  bool one_way = false;
  ClockError vehicle_clock;
  std::vector<ClockError> beacon_clocks;  // empty, or one per beacon
};

// Lawnmower mission for the HIL simulation (sim/).
struct MissionSpec {
  double x0_m = 10.0, y0_m = 10.0, x1_m = 90.0, y1_m = 90.0;  // area swept
  double lane_spacing_m = 10.0;
  double speed_mps = 1.5;
  double depth_m = 10.0;
  double ping_interval_s = 2.0;
  double max_turn_rate_dps = 10.0;
  double max_speed_mps = 2.5;
  // Water current (m/s toward east and north): it carries the vehicle but is
  // invisible to its heading and speed sensors, so dead reckoning drifts
  // between fixes, as at sea.
  double current_east_mps = 0.0;
  double current_north_mps = 0.0;
  // Where the LBL transducer sits from the vehicle's reference point (the
  // point whose position is the truth and the fix): forward, starboard, down
  // in the body frame (m), turned by the heading (core/vehicle_motion.h).
  Vec3 lever_arm_frd_m = Vec3::Zero();
  // The area's corners (x0_m, y0_m) and (x1_m, y1_m) as surveyed, when the
  // file gives them in latitude and longitude: x/y above are their place in
  // the local frame, and the area is the local rectangle between them.
  std::optional<LatLon> corner0_lat_lon, corner1_lat_lon;
};

// One recorded ping: the reply times an estimator is given. A replay
// scenario (a reproducer) holds one or more of these.
struct PingRecord {
  double t_s = 0.0;
  std::vector<double> twtt_s;           // per beacon, NaN = no reply
  std::optional<double> depth_m;        // depth-sensor reading, when the estimator gets one
  std::optional<Vec3> prior_pos_end_m;  // dead-reckoning prior, when given
  std::optional<Vec3> true_pos_end_m;   // where the vehicle really was
  // The vehicle's velocity (END, m/s) while the replies were timed, heading
  // where it moves: the oracle solves with it (core/vehicle_motion.h).
  std::optional<Vec3> velocity_end_mps;
  std::string note;  // why this ping is here (verdict, signature)
};

// Estimator named in the scenario, with its key=value options.
struct EstimatorSpec {
  std::string spec;  // builtin:NAME | path.so | exec:COMMAND | tcp://HOST:PORT ; empty = unset
  std::map<std::string, std::string> options;
};

struct Scenario {
  std::string name = "unnamed";
  std::string source;  // file path or "builtin:paper", for messages
  Waveguide water;
  std::vector<Beacon> beacons;
  // The local frame's origin (x = y = 0), when positions are surveyed in
  // WGS-84 latitude and longitude (scenarios/geo_frame.h).
  std::optional<LatLon> origin;
  // How each beacon was surveyed, when in latitude and longitude: empty, or
  // one per beacon (nullopt: given in x_m/y_m). A surveyed beacon's x and y
  // are its place in the origin's local frame.
  std::vector<std::optional<LatLon>> beacons_lat_lon;
  double turnaround_s = 0.0;
  RangingSpec ranging;
  ToneBurst signal;
  ReceiverGrid grid;
  std::vector<double> trigger_levels{0.005, 0.01, 0.013};
  int max_bounces = 10;
  GrtParams grt;
  std::optional<MissionSpec> mission;
  EstimatorSpec estimator;
  std::vector<PingRecord> pings;
};

// Loads and validates a scenario. `spec` is a file path, or `paper` (also
// `builtin:paper`) for the built-in paper scenario, `builtin:sloping_thermocline`
// for the demo's sloping site. Throws InputError naming
// file, line and field.
Scenario load_scenario(const std::string& spec);
// Parses YAML text; `source_name` is used in error messages.
Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name);
// Runs every range and consistency check of load_scenario on a scenario built
// in code (a reproducer about to be written, say). Throws InputError naming
// the source and field path.
void validate_scenario(const Scenario& scenario);
// Sets the x and y of every surveyed beacon and mission corner from its
// latitude and longitude about scenario.origin (left as they are when there
// is no origin or the position is unusable: validate_scenario says why).
void place_surveyed_positions(Scenario& scenario);
// Serialises a scenario back to YAML (round-trips through parse_scenario).
std::string scenario_to_yaml(const Scenario& scenario);
// The built-in paper scenario's YAML text (scenarios/paper.yaml, compiled in).
const std::string& builtin_paper_yaml();
// The sloping site with a thermocline (scenarios/examples/sloping_thermocline.yaml).
const std::string& builtin_sloping_thermocline_yaml();

}  // namespace lblcheck
