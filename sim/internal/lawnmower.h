// The lawnmower survey plan of a MissionSpec: north-south lanes at x = x0,
// x0 + spacing, ... x1, flown alternately north and south (the paper's
// Figures 8 to 10), and the waypoint-following guidance that flies it.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "scenarios/scenario.h"

namespace lblcheck::sim {

// Waypoints in flying order (lane ends), at the mission depth. Throws
// InputError for an unusable spec (empty area, spacing <= 0).
std::vector<Vec3> lawnmower_waypoints(const MissionSpec& spec);

// Total planned path length (m) through the waypoints.
double path_length_m(const std::vector<Vec3>& waypoints);

// Line keeping: the horizontal distance (m) from `pos_end_m` to the nearest
// leg of the plan, when its foot on that leg is at least `end_margin_m` from
// both ends of the leg; nullopt near the turns (where every vehicle leaves
// the lines) and for a plan without legs.
std::optional<double> cross_track_m(const std::vector<Vec3>& waypoints, const Vec3& pos_end_m,
                                    double end_margin_m);

// Line-of-sight guidance along the plan: steers toward a point `lookahead_m`
// ahead of the (possibly estimated) position's projection on the current
// leg, and moves to the next leg once the projection passes the leg's end.
// (Pure pursuit of a waypoint can orbit it forever when the waypoint lies
// inside the turning circle; this cannot.)
class WaypointGuide {
 public:
  WaypointGuide(std::vector<Vec3> waypoints, double lookahead_m);
  // Advances past reached waypoints; returns the heading set-point (compass deg).
  double heading_setpoint_deg(const Vec3& nav_pos_end_m);
  bool finished() const { return next_ >= waypoints_.size(); }
  std::size_t next_index() const { return next_; }
  const std::vector<Vec3>& waypoints() const { return waypoints_; }

 private:
  std::vector<Vec3> waypoints_;
  double lookahead_m_;
  std::size_t next_ = 1;  // waypoint 0 is the start position
  double last_heading_deg_ = 0.0;
};

}  // namespace lblcheck::sim
